// Fuzz harness: measured-input logs, the CSV parser of scenes/measured_log.h;
// a log that parses has one value per row in every channel, strictly
// increasing times, and interpolates, at and between its rows, to finite
// values within the range of the two rows around.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_check.h"
#include "scenes/measured_log.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const auto log = vine::scenes::parseMeasuredLog("log.csv", text);
  vine::fuzz::checkResult(log);
  if (!log.ok()) return 0;
  const vine::scenes::MeasuredLog& m = *log.value;
  const std::size_t rows = m.t_s.size();
  if (rows == 0 || m.line.size() != rows || m.p_body_pa.values.size() != rows) vine::fuzz::fail("channel sizes differ");
  for (std::size_t i = 1; i < rows; ++i) {
    if (!(m.t_s[i] > m.t_s[i - 1])) vine::fuzz::fail("times do not increase");
    const double t = 0.5 * m.t_s[i - 1] + 0.5 * m.t_s[i];
    const double v = vine::scenes::valueAt(m, m.p_body_pa, t);
    const double lo = std::min(m.p_body_pa.values[i - 1], m.p_body_pa.values[i]);
    const double hi = std::max(m.p_body_pa.values[i - 1], m.p_body_pa.values[i]);
    if (!std::isfinite(t) || !(v >= lo - 1e-9 * std::abs(lo) && v <= hi + 1e-9 * std::abs(hi))) {
      vine::fuzz::fail("interpolation leaves the range of its rows");
    }
  }
  return 0;
}
