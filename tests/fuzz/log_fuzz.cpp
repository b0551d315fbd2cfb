// Fuzz harness: recorded teleop logs, the CSV parser of
// scenes/teleop_loader.h; a log that parses is sampled across its rows and
// written back, and the written text must parse to the same samples.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_check.h"
#include "scenes/teleop_loader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const vine::scenes::LoadResult<vine::scenes::RecordedLog> log = vine::scenes::parseRecordedLog("log.csv", text);
  vine::fuzz::checkResult(log);
  if (!log.ok()) return 0;
  const vine::scenes::LoadResult<vine::scenes::RecordedLog> again =
      vine::scenes::parseRecordedLog("again.csv", vine::scenes::formatRecordedLog(*log.value));
  if (!again.ok() || again.value->samples.size() != log.value->samples.size()) {
    vine::fuzz::fail("a parsed log does not read back after formatRecordedLog");
  }
  for (std::size_t i = 0; i < log.value->samples.size(); ++i) {
    const vine::scenes::LogSample& a = log.value->samples[i];
    const vine::scenes::LogSample& b = again.value->samples[i];
    if (a.t_s != b.t_s || a.r_p != b.r_p || a.r_m != b.r_m || a.d != b.d || a.q_w != b.q_w || a.q_x != b.q_x ||
        a.q_y != b.q_y || a.q_z != b.q_z || a.estop != b.estop) {
      vine::fuzz::fail("row " + std::to_string(i) + " changes on a write and read back");
    }
    const vine::controller::ControllerInput in = vine::scenes::sample(*log.value, a.t_s);
    if (in.r_p != a.r_p || in.r_m != a.r_m) vine::fuzz::fail("sampling at a row's time does not give that row");
  }
  return 0;
}
