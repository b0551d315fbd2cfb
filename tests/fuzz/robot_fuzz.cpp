// Fuzz harness: robot files (scenes/robot.h), the YAML parser then the robot
// compiler, as loadRobot does for a file.
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_check.h"
#include "scenes/robot.h"
#include "scenes/yaml_document.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const vine::scenes::LoadResult<vine::scenes::Node> doc = vine::scenes::parseYamlText("robot.yaml", text);
  vine::fuzz::checkResult(doc);
  if (!doc.ok()) return 0;
  vine::scenes::Diagnostics diags;
  vine::fuzz::checkCompiled(vine::scenes::compileRobot(*doc.value, "robot.yaml", diags), diags);
  return 0;
}
