// The measured-input log (scenes/measured_log.h): units to SI, linear
// interpolation on uneven timestamps, and every bad input reported at its
// file:line:col.
#include <gtest/gtest.h>

#include <cmath>

#include "scenes/measured_log.h"

namespace vine::scenes {
namespace {

std::string firstError(const std::string& text) {
  const LoadResult<MeasuredLog> r = parseMeasuredLog("log.csv", text);
  EXPECT_FALSE(r.ok()) << text;
  return r.diagnostics.empty() ? std::string() : formatDiagnostic(r.diagnostics.front());
}

TEST(MeasuredLog, ReadsUnitsIntoSi) {
  const auto r = parseMeasuredLog("log.csv",
                                  "# comment\n"
                                  "t_ms, p_body_psi, p_act2_kpa, motor_omega_rpm, length_mm, flow_slpm\n"
                                  "0, 1, 2, 60, 100, 3\n"
                                  "25, 2, 3, -60, 150, 3\n");
  ASSERT_TRUE(r.ok()) << formatDiagnostic(r.diagnostics.front());
  const MeasuredLog& m = *r.value;
  EXPECT_DOUBLE_EQ(m.t_s[1], 0.025);
  EXPECT_NEAR(m.p_body_pa.values[0], 6894.757, 1e-3);  // 1 psi
  EXPECT_DOUBLE_EQ(m.p_act_pa[1]->values[1], 3000.0);
  EXPECT_FALSE(m.p_act_pa[0]);
  EXPECT_NEAR(m.spool_omega_radps->values[0], 2.0 * M_PI, 1e-12);  // 60 rpm
  EXPECT_FALSE(m.motor_u_v);
  EXPECT_DOUBLE_EQ(m.length_m->values[1], 0.15);
  EXPECT_EQ(m.line, (std::vector<int>{3, 4}));
}

TEST(MeasuredLog, InterpolatesLinearlyOnTheLogsOwnTimes) {
  // Uneven (jittered) sampling of p = 1000 t + 50 t^2: linear between rows, held outside.
  std::string text = "t_s,p_body_pa\n";
  const double times[] = {0.0, 0.013, 0.019, 0.041, 0.05};
  for (double t : times) text += std::to_string(t) + "," + std::to_string(1000 * t + 50 * t * t) + "\n";
  const auto r = parseMeasuredLog("log.csv", text);
  ASSERT_TRUE(r.ok());
  const auto p = [](double t) { return 1000 * t + 50 * t * t; };
  const double t = 0.03;  // between 0.019 and 0.041
  const double w = (t - 0.019) / (0.041 - 0.019);
  EXPECT_NEAR(valueAt(*r.value, r.value->p_body_pa, t), p(0.019) + w * (p(0.041) - p(0.019)), 1e-9);
  EXPECT_NEAR(valueAt(*r.value, r.value->p_body_pa, -1.0), 0.0, 1e-12);
  EXPECT_NEAR(valueAt(*r.value, r.value->p_body_pa, 9.0), p(0.05), 1e-6);
}

TEST(MeasuredLog, BadCellsAreReportedWhereTheyAre) {
  EXPECT_EQ(firstError("t_s,p_body_kpa\n0,1\n0.1,nan\n"), "log.csv:3:5: error: expected a finite number, got 'nan'");
  EXPECT_EQ(firstError("t_s,p_body_kpa\n0,1\n0.1, \n"), "log.csv:3:6: error: empty cell (every row gives every column)");
  EXPECT_EQ(firstError("t_s,p_body_kpa\n0,1\n0,2\n"),
            "log.csv:3:1: error: time 0 s must be later than the previous row's 0 s");
  EXPECT_EQ(firstError("t_s,p_body_kpa\n0,1,2\n"), "log.csv:2:1: error: row has 3 fields, the header 2");
}

TEST(MeasuredLog, BadHeadersAreReportedWhereTheyAre) {
  EXPECT_EQ(firstError("t_s,p_body\n0,1\n"),
            "log.csv:1:5: error: column 'p_body' has no unit: write it with a suffix (_pa, _kpa, _mpa, _gpa, _psi)");
  EXPECT_EQ(firstError("t_s,p_body_m\n0,1\n"),
            "log.csv:1:5: error: column 'p_body_m': 'm' is not a unit of p_body (Pa): use _pa, _kpa, _mpa, _gpa, _psi");
  EXPECT_NE(firstError("t_s,p_body_kpa,humidity_pct\n0,1,2\n").find("log.csv:1:16: error: unknown column 'humidity_pct'"),
            std::string::npos);
  EXPECT_EQ(firstError("t_s,length_m\n0,1\n"),
            "log.csv:1:1: error: missing column p_body_<pressure> (e.g. p_body_kpa): the body pressure");
  EXPECT_EQ(firstError("p_body_kpa\n1\n"), "log.csv:1:1: error: missing column t_<time> (t_s or t_ms): the time of each row");
  EXPECT_EQ(firstError("t_s,p_body_kpa,p_body_psi\n0,1,1\n"),
            "log.csv:1:16: error: column 'p_body_psi': p_body is given twice");
  EXPECT_EQ(firstError("t_s,p_body_kpa,motor_u_v,motor_omega_radps\n0,1,1,1\n"),
            "log.csv:1:26: error: give the motor voltage (motor_u_v) or the spool speed (motor_omega_radps), not both");
  EXPECT_EQ(firstError("t_s,p_body_kpa\n"), "log.csv:1:1: error: log has no data rows");
}

}  // namespace
}  // namespace vine::scenes
