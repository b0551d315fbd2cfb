// Fuzz harness: teleop scripts (scenes/teleop_loader.h), parsed and
// compiled; a script that compiles is then sampled across its timeline, so
// that interpolation and aiming see the fuzzed keyframes too.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_check.h"
#include "scenes/teleop_loader.h"
#include "scenes/yaml_document.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const vine::scenes::LoadResult<vine::scenes::Node> doc = vine::scenes::parseYamlText("teleop.yaml", text);
  vine::fuzz::checkResult(doc);
  if (!doc.ok()) return 0;
  vine::scenes::Diagnostics diags;
  const std::optional<vine::scenes::TeleopScript> script = vine::scenes::compileTeleopScript(*doc.value, diags);
  vine::fuzz::checkCompiled(script, diags);
  if (!script) return 0;
  const vine::scenes::Teleop teleop{"teleop.yaml", *script};
  const double end = teleop.endTime();
  for (int i = 0; i <= 8; ++i) {
    const vine::controller::ControllerInput in = teleop.sample(end * i / 8.0 + 0.5 * i, 1023, {});
    if (in.r_p < 0 || in.r_p > 1023 || in.r_m < 0 || in.r_m > 1023) vine::fuzz::fail("ADC reading out of range");
    if (!std::isfinite(in.q_w) || !std::isfinite(in.q_x) || !std::isfinite(in.q_y) || !std::isfinite(in.q_z)) {
      vine::fuzz::fail("non-finite joystick quaternion");
    }
  }
  return 0;
}
