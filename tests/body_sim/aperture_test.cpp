// Aperture sweep (issue 5, from the paper's RoboSoft observation): the competition body (5 cm, Table 2) at 14 kPa
// grown straight into a wall with a centred square hole passes 4.0 and 4.5 cm and stalls at 3.0 cm, with the same
// parameters for every side. Nothing here knows the threshold: it emerges from the squeeze contact law
// (model/squeeze.h, applied by RigidChain as pressure-dependent contact stiffness) against the tip's
// pressure-limited thrust.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "model/robot_description.h"
#include "sim/body/vine_sim.h"

namespace vine::sim {
namespace {

constexpr double kH = 1e-3;             // physics step [s], as the body tests
constexpr double kPressure = 14e3;      // competition growth pressure [Pa] (notes 1)
constexpr double kSpeed = 0.05;         // commanded growth speed [m/s]
constexpr double kInitial = 0.15;       // pre-grown body [m]
constexpr double kWallNear = 0.25;      // near face of the wall [m] along the growth axis
constexpr double kThickness = 0.02;     // wall thickness [m] (the RoboSoft panel of scenes/robosoft2018.yaml)
constexpr double kWallHalf = 0.2;       // half width and height of the panel [m]
constexpr double kDuration = 4.0;       // [s]: 0.2 m of commanded growth, the tip needs 0.12 m to clear the wall

struct Outcome {
  double tip_x_m;
  double tip_thrust_n;
};

Outcome grow(const model::RobotDescription& robot, double pressure_pa, double side_m, double friction) {
  VineSimConfig c;
  c.robot = robot;
  c.gravity_mps2 = Eigen::Vector3d::Zero();
  c.initial_length_m = kInitial;
  // VineSim's default 30 solver iterations: the tip's contacts are solved together with the chain and the growth
  // motor (WarmStartSolver), so the stalled tip delivers its whole 27.5 N thrust cap at 3.0 cm. (Left to PGS they
  // had built ~6-9 N at 30 iterations, and 4.0 cm, which needs 13 N, stalled on solver error; this test then ran at
  // 100 iterations.)
  VineSim sim(c);
  // Four static boxes frame the hole: top and bottom span the full width, left and right the hole's height.
  const double h = 0.5 * side_m;
  const double cx = kWallNear + 0.5 * kThickness;
  const double band = 0.5 * (kWallHalf - h);  // half extent of each frame box across the hole
  const Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
  const SurfaceProperties s{friction};
  sim.addBox({0.5 * kThickness, kWallHalf, band}, {cx, 0.0, h + band}, q, 0.0, s);
  sim.addBox({0.5 * kThickness, kWallHalf, band}, {cx, 0.0, -h - band}, q, 0.0, s);
  sim.addBox({0.5 * kThickness, band, h}, {cx, h + band, 0.0}, q, 0.0, s);
  sim.addBox({0.5 * kThickness, band, h}, {cx, -h - band, 0.0}, q, 0.0, s);
  BodyInputs in;
  in.growth_speed_mps = kSpeed;
  in.body_pressure_pa = pressure_pa;
  const int n = static_cast<int>(std::lround(kDuration / kH));
  for (int i = 0; i < n; ++i) sim.step(in, kH);
  const Outcome o{sim.body().tipPosition().x(), sim.body().tipThrust()};
  std::printf("%s%s, aperture %.1f cm, wall friction %.2f: tip x %.4f m (near face %.3f, far face %.3f), thrust %.2f N "
              "of %.2f N\n", robot.name.c_str(), robot.tip_cap.present ? " with cap" : "", side_m * 100.0, friction, o.tip_x_m, kWallNear, kWallNear + kThickness, o.tip_thrust_n,
              sim.body().thrustLimit());
  return o;
}

Outcome grow(double side_m, double friction) { return grow(model::competitionRobot(), kPressure, side_m, friction); }

TEST(Aperture, SweepPassesFourAndFourAndAHalfStallsAtThree) {
  for (double friction : {0.0, 0.5}) {
    EXPECT_GT(grow(0.045, friction).tip_x_m, kWallNear + kThickness) << "4.5 cm, friction " << friction;
    EXPECT_GT(grow(0.040, friction).tip_x_m, kWallNear + kThickness) << "4.0 cm, friction " << friction;
    EXPECT_LT(grow(0.030, friction).tip_x_m, kWallNear) << "3.0 cm, friction " << friction;
  }
}

// The rigid camera cap (paper: it "inhibited the vine robot's natural ability to grow along walls and squeeze
// through narrow apertures"). The archaeology body (7.5 cm, 21 kPa) squeezes through a 6.5 cm hole without its cap
// (the squeeze law's limit scales with R: 0.68 x 7.5 = 5.1 cm); with the cap (11 cm outside) the same hole stops
// it before the wall, and a 13 cm hole, wider than the cap, lets it through. Wall friction 0.5 (stone).
TEST(Aperture, RigidCapStopsTheSqueeze) {
  const double p = 21e3;  // archaeology growth pressure, Table 2
  model::RobotDescription bare = model::archaeologyRobot();
  bare.tip_cap.present = false;
  EXPECT_GT(grow(bare, p, 0.065, 0.5).tip_x_m, kWallNear + kThickness) << "6.5 cm without the cap";
  const model::RobotDescription capped = model::archaeologyRobot();
  ASSERT_TRUE(capped.tip_cap.present);
  // The cap's nose is 7 cm ahead of the body's tip: a stopped cap leaves the body's tip that far short of the wall.
  EXPECT_LT(grow(capped, p, 0.065, 0.5).tip_x_m, kWallNear - 0.5 * capped.tip_cap.nose_length_m) << "6.5 cm, cap";
  EXPECT_GT(grow(capped, p, 0.13, 0.5).tip_x_m, kWallNear + kThickness) << "13 cm, cap";
}

// The threshold is a property of the body, not of its discretisation: the smallest passable side, bisected to 0.5 mm
// between 2 and 5 cm (wall friction 0.5), at 1.25 and 5 cm links within 10 % of its value at 2.5 cm (issue 12).
// It holds with the squeeze stiffness per unit length (model/squeeze.h: the tip's end carries k' R, a side its k' l
// shared among its points) and the chain solved once more after the last PGS sweep (warm_start_solver.h); with a
// per-link stiffness it was 2.77 / 3.34 / 4.09 cm, and without that last solve the 5 cm body's squeezed links pushed
// its tip back out of holes it had entered (docs/design/steering.md).
TEST(Aperture, ThresholdIsLinkLengthIndependent) {
  const auto threshold = [](double link_m) {
    model::RobotDescription robot = model::competitionRobot();
    robot.link_length_m = link_m;
    double stalls = 0.02, passes = 0.05;
    while (passes - stalls > 5e-4) {
      const double side = 0.5 * (stalls + passes);
      (grow(robot, kPressure, side, 0.5).tip_x_m > kWallNear + kThickness ? passes : stalls) = side;
    }
    return 0.5 * (stalls + passes);
  };
  const double reference = threshold(0.025);
  for (double link : {0.0125, 0.05}) {
    const double t = threshold(link);
    std::printf("%.4f m links: smallest passable side %.2f cm (2.5 cm links: %.2f cm)\n", link, 100.0 * t,
                100.0 * reference);
    EXPECT_NEAR(t / reference, 1.0, 0.1) << link << " m links";
  }
}

}  // namespace
}  // namespace vine::sim
