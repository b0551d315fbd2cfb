// Teleop scripts (hold and linear interpolation against hand-worked
// values, quaternion vs bend/plane keyframes) and recorded CSV logs
// (parsing, errors with line:col, bit-exact round trip, hold sampling).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "controller/joystick.h"
#include "scenes/teleop_loader.h"
#include "scenes/validate.h"
#include "test_util.h"

namespace vine::scenes {
namespace {

using test::formatAll;
using test::TempDir;

// kf0 t=0: knob 0.2, slider 0, grow, straight, no e-stop
// kf1 t=10: knob 0.8, bend 90 deg in plane 0
// kf2 t=20: slider 1, retract, e-stop
std::string script(const char* interpolation) {
  return std::string("kind: teleop\nname: hand\ninterpolation: ") + interpolation +
         "\n"
         "keyframes:\n"
         "  - {t_s: 0, pressure: 0.2, speed: 0.0, direction: grow, bend: {angle_deg: 0, plane_deg: 0}, estop: false}\n"
         "  - {t_s: 10, pressure: 0.8, bend: {angle_deg: 90, plane_deg: 0}}\n"
         "  - {t_s: 20, speed: 1.0, direction: retract, estop: true}\n";
}

TeleopScript loadScript(const TempDir& dir, const std::string& text) {
  const std::string path = dir.write("t.yaml", text);
  LoadResult<Teleop> t = loadTeleop(path);
  EXPECT_TRUE(t.ok()) << formatAll(t.diagnostics);
  return t.ok() ? std::get<TeleopScript>(t.value->input) : TeleopScript{};
}

void expectQuatNear(const controller::Quaternion& a, const controller::Quaternion& b, double tol) {
  // q and -q are the same rotation; compare up to sign.
  const double dot = a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z;
  const double s = dot < 0 ? -1.0 : 1.0;
  EXPECT_NEAR(a.w, s * b.w, tol);
  EXPECT_NEAR(a.x, s * b.x, tol);
  EXPECT_NEAR(a.y, s * b.y, tol);
  EXPECT_NEAR(a.z, s * b.z, tol);
}

TEST(TeleopScript, LinearInterpolationByHand) {
  TempDir dir;
  const TeleopScript s = loadScript(dir, script("linear"));
  ASSERT_EQ(s.keyframes.size(), 3u);
  // t=5: knob 0.2 + (0.8-0.2)*5/10 = 0.5; slider set at t=0 (0) and t=20 (1): 5/20 = 0.25.
  OperatorState at5 = sample(s, 5.0);
  EXPECT_DOUBLE_EQ(at5.pressure_knob, 0.5);
  EXPECT_DOUBLE_EQ(at5.speed_slider, 0.25);
  // Bend: half-way slerp from straight to 90 deg in one plane = 45 deg, same plane.
  expectQuatNear(at5.joystick, controller::bendQuaternion(std::numbers::pi / 4.0, 0.0), 1e-12);
  // t=15: knob holds 0.8 (no later keyframe sets it); slider 15/20; bend holds 90 deg.
  OperatorState at15 = sample(s, 15.0);
  EXPECT_DOUBLE_EQ(at15.pressure_knob, 0.8);
  EXPECT_DOUBLE_EQ(at15.speed_slider, 0.75);
  expectQuatNear(at15.joystick, controller::bendQuaternion(std::numbers::pi / 2.0, 0.0), 1e-12);
  // Direction and e-stop are switches: they hold even in a linear script.
  EXPECT_EQ(at15.direction, Direction::Grow);
  EXPECT_FALSE(sample(s, 19.999).estop);
  EXPECT_TRUE(sample(s, 20.0).estop);
  EXPECT_EQ(sample(s, 20.0).direction, Direction::Retract);
  // After the last keyframe everything holds.
  EXPECT_DOUBLE_EQ(sample(s, 100.0).speed_slider, 1.0);
  // Raw readings: 0.5 * 1023 = 511.5 -> 512 (nearest); 0.25 * 1023 = 255.75 -> 256; d = -1 grow.
  const controller::ControllerInput in = toControllerInput(at5, 1023, OperatorView{});
  EXPECT_EQ(in.r_p, 512);
  EXPECT_EQ(in.r_m, 256);
  EXPECT_EQ(in.direction, -1);
}

TEST(TeleopScript, HoldKeepsLastValue) {
  TempDir dir;
  const TeleopScript s = loadScript(dir, script("hold"));
  EXPECT_DOUBLE_EQ(sample(s, 9.999).pressure_knob, 0.2);
  EXPECT_DOUBLE_EQ(sample(s, 10.0).pressure_knob, 0.8);
  EXPECT_DOUBLE_EQ(sample(s, 19.0).speed_slider, 0.0);
  EXPECT_DOUBLE_EQ(sample(s, 20.0).speed_slider, 1.0);
  expectQuatNear(sample(s, 9.0).joystick, {1, 0, 0, 0}, 0.0);
}

TEST(TeleopScript, QuaternionAndBendKeyframesAreEquivalent) {
  // Bend 60 deg in plane 30 deg. controller/joystick.h: rotation by the bend
  // about (sin phi, -cos phi, 0), so q = (cos 30, sin30 sin30, -cos30 sin30, 0)
  //   = (0.8660254037844386, 0.25, -0.4330127018922193, 0).
  TempDir dir;
  const TeleopScript a = loadScript(dir,
                                    "interpolation: linear\nkeyframes:\n"
                                    "  - {t_s: 0, pressure: 0, speed: 0, direction: grow, estop: false,"
                                    " bend: {angle_deg: 0, plane_deg: 0}}\n"
                                    "  - {t_s: 4, bend: {angle_deg: 60, plane_deg: 30}}\n");
  const TeleopScript b = loadScript(dir,
                                    "interpolation: linear\nkeyframes:\n"
                                    "  - {t_s: 0, pressure: 0, speed: 0, direction: grow, estop: false,"
                                    " quaternion: [1, 0, 0, 0]}\n"
                                    "  - {t_s: 4, quaternion: [0.8660254037844386, 0.25, -0.4330127018922193, 0]}\n");
  for (double t : {0.0, 1.0, 2.0, 3.3, 4.0, 9.0}) {
    SCOPED_TRACE(t);
    expectQuatNear(sample(a, t).joystick, sample(b, t).joystick, 1e-12);  // 16-digit literals: rounding only
  }
  // Cross-check with the controller's own reading of the quaternion: bend
  // angle kappa*s = 60 deg and phi = 30 deg at the keyframe, half the bend
  // (same plane) half-way.
  const double s_m = 0.2;
  const controller::JoystickBend end = controller::joystickBend(sample(b, 4.0).joystick, s_m);
  EXPECT_NEAR(end.kappa_per_m * s_m, std::numbers::pi / 3.0, 1e-12);
  EXPECT_NEAR(end.phi_rad, std::numbers::pi / 6.0, 1e-12);
  const controller::JoystickBend mid = controller::joystickBend(sample(b, 2.0).joystick, s_m);
  EXPECT_NEAR(mid.kappa_per_m * s_m, std::numbers::pi / 6.0, 1e-12);
  EXPECT_NEAR(mid.phi_rad, std::numbers::pi / 6.0, 1e-12);
}

TEST(TeleopScript, Errors) {
  struct Case {
    std::string text;
    std::string expected;  // after "<file>:"
  };
  const std::vector<Case> cases{
      {"interpolation: cubic\nkeyframes: []\n",
       "1:16: error: teleop script: 'interpolation' must be one of hold, linear, got 'cubic'\n"
       "2:12: error: teleop script: 'keyframes' must be a non-empty list\n"},
      {"interpolation: hold\nkeyframes:\n  - {t_s: 1, pressure: 0.5}\n",
       "3:5: error: teleop script: the first keyframe must be at t_s: 0\n"
       "3:5: error: teleop script: the first keyframe must set pressure, speed, direction, bend (or quaternion or "
       "aim) and estop\n"},
      {"interpolation: hold\nkeyframes:\n"
       "  - {t_s: 0, pressure: 0, speed: 0, direction: grow, estop: false, bend: {angle_deg: 0, plane_deg: 0},\n"
       "     aim: {point_m: [1, 0, 0], max_bend_deg: 5}}\n"
       "  - {t_s: 1, aim: {point_m: [1, 0], max_bend_deg: 0}}\n",
       "4:11: error: keyframe 1: give the joystick as one of 'bend', 'quaternion' or 'aim'\n"
       "5:29: error: keyframe 2 aim: 'point_m' must be a list of 3 numbers\n"
       "5:19: error: keyframe 2 aim: 'max_bend' must be > 0\n"},
      {"interpolation: hold\nkeyframes:\n"
       "  - {t_s: 0, pressure: 0, speed: 0, direction: grow, estop: false, quaternion: [1, 0, 0, 0]}\n"
       "  - {t_s: 0, quaternion: [0.5, 0, 0, 0], direction: sideways}\n",
       "4:53: error: keyframe 2: 'direction' must be one of grow, retract, got 'sideways'\n"
       "4:26: error: keyframe 2: 'quaternion' [w, x, y, z] must have unit norm, got 0.5\n"},
  };
  for (const Case& c : cases) {
    TempDir dir;
    const std::string path = dir.write("bad.yaml", c.text);
    std::string want;
    std::size_t start = 0;
    while (start < c.expected.size()) {
      const std::size_t nl = c.expected.find('\n', start);
      want += path + ":" + c.expected.substr(start, nl - start + 1);
      start = nl + 1;
    }
    EXPECT_EQ(formatAll(loadTeleop(path).diagnostics), want);
  }
}

// The aiming operator, by hand: tip at the origin heading +x.
TEST(TeleopAim, BendsTowardThePointInTheLearnedPlanes) {
  const OperatorView view{};  // tip (0, 0, 0) heading +x, base = world
  const double q = std::numbers::pi / 4.0;
  // Point 45 deg to the left: heading error pi/4, gain 1 -> bend pi/4 in plane 0 (left).
  expectQuatNear(aimJoystick(Aim{{1, 1, 0}, 1.0, 1.0}, view), controller::bendQuaternion(q, 0.0), 1e-12);
  // Up: plane 270 deg; down: 90 deg; right: 180 deg.
  expectQuatNear(aimJoystick(Aim{{1, 0, 1}, 1.0, 1.0}, view), controller::bendQuaternion(q, 1.5 * std::numbers::pi),
                 1e-12);
  expectQuatNear(aimJoystick(Aim{{1, 0, -1}, 1.0, 1.0}, view), controller::bendQuaternion(q, 0.5 * std::numbers::pi),
                 1e-12);
  expectQuatNear(aimJoystick(Aim{{1, -1, 0}, 1.0, 1.0}, view), controller::bendQuaternion(q, std::numbers::pi), 1e-12);
  // Gain 0.5 halves the bend; a point behind the tip (error ~pi) is limited to max_bend.
  expectQuatNear(aimJoystick(Aim{{1, 1, 0}, 0.5, 1.0}, view), controller::bendQuaternion(q / 2.0, 0.0), 1e-12);
  expectQuatNear(aimJoystick(Aim{{-1, 1e-3, 0}, 1.0, 0.2}, view), controller::bendQuaternion(0.2, 0.0), 1e-12);
  // On the line ahead: no bend.
  expectQuatNear(aimJoystick(Aim{{2, 0, 0}, 1.0, 1.0}, view), controller::Quaternion{1, 0, 0, 0}, 1e-12);
  // Base yawed 90 deg (grows along world +y): its left is world -x.
  const OperatorView yawed{Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitY(),
                           Eigen::Quaterniond(Eigen::AngleAxisd(std::numbers::pi / 2.0, Eigen::Vector3d::UnitZ()))};
  expectQuatNear(aimJoystick(Aim{{-1, 1, 0}, 1.0, 1.0}, yawed), controller::bendQuaternion(q, 0.0), 1e-12);
}

TEST(TeleopAim, HoldsUntilABendAndResolvesWithTheView) {
  TempDir dir;
  const TeleopScript s = loadScript(dir,
                                    "kind: teleop\ninterpolation: linear\nkeyframes:\n"
                                    "  - {t_s: 0, pressure: 1, speed: 0.5, direction: grow, bend: {angle_deg: 0, plane_deg: 0}, estop: false}\n"
                                    "  - {t_s: 10, aim: {point_cm: [100, 100, 0], max_bend_deg: 30, gain: 2}}\n"
                                    "  - {t_s: 20, bend: {angle_deg: 10, plane_deg: 90}}\n");
  EXPECT_FALSE(sample(s, 5.0).aim.has_value());  // no slerp into an aim: the straight stick holds
  expectQuatNear(sample(s, 5.0).joystick, controller::Quaternion{1, 0, 0, 0}, 1e-12);
  const OperatorState aiming = sample(s, 15.0);
  ASSERT_TRUE(aiming.aim.has_value());
  EXPECT_DOUBLE_EQ(aiming.aim->point_m.x(), 1.0);  // cm converted
  // Heading error pi/4 x gain 2 = pi/2 > 30 deg: the operator's limit.
  const controller::ControllerInput in = toControllerInput(aiming, 1023, OperatorView{});
  expectQuatNear(controller::Quaternion{in.q_w, in.q_x, in.q_y, in.q_z},
                 controller::bendQuaternion(std::numbers::pi / 6.0, 0.0), 1e-12);
  EXPECT_FALSE(sample(s, 20.0).aim.has_value());
  expectQuatNear(sample(s, 20.0).joystick, controller::bendQuaternion(10.0 * std::numbers::pi / 180.0, 0.5 * std::numbers::pi),
                 1e-12);
}

const char* kLog =
    "t_s,r_p,r_m,d,q_w,q_x,q_y,q_z,estop\n"
    "# hand-made\n"
    "0,900,700,-1,1,0,0,0,0\n"
    "0.01, 910 ,700,-1,0.9990482215818578,0.04361938736533599,0,0,0\n"
    "0.02,920,0,1,1,0,0,0,1\n";

TEST(RecordedLog, ParsesAndHolds) {
  const LoadResult<RecordedLog> r = parseRecordedLog("log.csv", kLog);
  ASSERT_TRUE(r.ok()) << formatAll(r.diagnostics);
  ASSERT_EQ(r.value->samples.size(), 3u);
  // Between rows the last reading holds: t = 0.015 reads the 0.01 row.
  const controller::ControllerInput mid = sample(*r.value, 0.015);
  EXPECT_EQ(mid.r_p, 910);
  EXPECT_DOUBLE_EQ(mid.q_x, 0.04361938736533599);
  const controller::ControllerInput last = sample(*r.value, 5.0);
  EXPECT_EQ(last.direction, +1);
  EXPECT_TRUE(last.estop);
  EXPECT_EQ(sample(*r.value, 0.0).r_p, 900);
}

TEST(RecordedLog, RoundTripIsBitExact) {
  RecordedLog log;
  // Values with no short decimal form: 0.1 + 0.2, 1/3 and a unit quaternion.
  const double a = std::sin(0.3) / 3.0;
  log.samples.push_back(LogSample{0.0, 0, 1023, -1, std::sqrt(1.0 - a * a), a, 0.0, 0.0, false});
  log.samples.push_back(LogSample{0.1 + 0.2, 511, 3, 1, 1.0, 0.0, 0.0, 0.0, true});
  const LoadResult<RecordedLog> back = parseRecordedLog("x.csv", formatRecordedLog(log));
  ASSERT_TRUE(back.ok()) << formatAll(back.diagnostics);
  ASSERT_EQ(back.value->samples.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    const LogSample& x = log.samples[i];
    const LogSample& y = back.value->samples[i];
    EXPECT_EQ(x.t_s, y.t_s);
    EXPECT_EQ(x.q_w, y.q_w);
    EXPECT_EQ(x.q_x, y.q_x);
    EXPECT_EQ(x.r_p, y.r_p);
    EXPECT_EQ(x.estop, y.estop);
  }
}

TEST(RecordedLog, ErrorsWithLineAndColumn) {
  struct Case {
    std::string text;
    std::string expected;
  };
  const std::vector<Case> cases{
      {"t_s,r_p,r_m,d,q_w,q_x,q_y,q_z\n0,1,1,-1,1,0,0,0\n", "log.csv:1:1: error: missing column 'estop'\n"},
      {"t_s,r_p,r_m,d,q_w,q_x,q_y,q_z,estop,extra\n",
       "log.csv:1:37: error: unknown column 'extra' (a log has t_s, r_p, r_m, d, q_w, q_x, q_y, q_z, estop)\n"},
      {"t_s,r_p,r_m,d,q_w,q_x,q_y,q_z,estop\n0,1,1,-1,1,0,0,0,0\n0.1,2000,1,-1,1,0,0,0,0\n",
       "log.csv:3:5: error: r_p: must be in [0, 1023], got 2000\n"},
      {"t_s,r_p,r_m,d,q_w,q_x,q_y,q_z,estop\n0,1,1,0,1,0,0,0,0\n0,1,1,-1,x,0,0,0,0\n",
       "log.csv:2:7: error: d: must be -1 (growth) or +1 (retraction), got 0\n"
       "log.csv:3:10: error: q_w: expected a number, got 'x'\n"},
      {"t_s,r_p,r_m,d,q_w,q_x,q_y,q_z,estop\n0.5,1,1,-1,1,0,0,0,0\n0.5,1,1,-1,1,0,0,0,0\n",
       "log.csv:3:1: error: t_s: 0.5 must be later than the previous row's 0.5\n"},
      {"t_s,r_p,r_m,d,q_w,q_x,q_y,q_z,estop\n0,1,1,-1,1,0,0,0\n", "log.csv:2:1: error: row has 8 fields, the header 9\n"},
      {"t_s,r_p,r_m,d,q_w,q_x,q_y,q_z,estop\n0,1,1,-1,0.5,0,0,0,0\n",
       "log.csv:2:10: error: q_w..q_z: quaternion norm must be 1, got 0.5\n"},
      {"t_s,r_p,r_m,d,q_w,q_x,q_y,q_z,estop\n", "log.csv:1:1: error: log has no data rows\n"},
      {"", "log.csv:1:1: error: file is empty\n"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.text);
    EXPECT_EQ(formatAll(parseRecordedLog("log.csv", c.text).diagnostics), c.expected);
  }
}

TEST(Teleop, FormatDetectionAndUnifiedSampling) {
  EXPECT_EQ(detectTeleopFormat("a.csv", ""), TeleopFormat::Log);
  EXPECT_EQ(detectTeleopFormat("a.yml", "t_s,r_p"), TeleopFormat::Script);
  EXPECT_EQ(detectTeleopFormat("a.txt", "# log\n\nt_s,r_p,r_m\n"), TeleopFormat::Log);
  EXPECT_EQ(detectTeleopFormat("a.txt", "keyframes: []\n"), TeleopFormat::Script);
  TempDir dir;
  const std::string path = dir.write("run.log", kLog);
  const LoadResult<Teleop> t = loadTeleop(path);
  ASSERT_TRUE(t.ok()) << formatAll(t.diagnostics);
  EXPECT_EQ(t.value->sample(0.01, 1023, OperatorView{}).r_p, 910);
  EXPECT_DOUBLE_EQ(t.value->endTime(), 0.02);
  EXPECT_EQ(validateFile(dir.write("x.csv", kLog)).kind, FileKind::TeleopLog);
}

}  // namespace
}  // namespace vine::scenes
