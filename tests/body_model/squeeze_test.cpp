// The squeeze law (model/squeeze.h) against hand-worked values, its geometric limits and a brute-force cross-check.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "model/squeeze.h"

namespace vine::model {
namespace {

constexpr double kR = 0.025;     // competition body radius [m] (Table 2: 5 cm)
constexpr double kP = 14e3;      // growth pressure [Pa]
constexpr double kL = 0.025;     // link length [m]

TEST(Squeeze, FoldLimitIsQuarterPerimeter) {
  // a_min = L / 4 = 2 pi R / 4 = pi 0.025 / 2 = 0.0392699 m; delta_max = R - a_min / 2 = 0.025 (1 - pi/4)
  // = 0.00536505 m. Tolerance: rounding of the hand values.
  EXPECT_NEAR(minimumSquareSide(kR), 0.0392699, 1e-7);
  EXPECT_NEAR(maximumIndentation(kR), 0.00536505, 1e-8);
  EXPECT_TRUE(squareSection(kR, 0.040).fits_without_folds);   // the paper's 4 cm passes
  EXPECT_FALSE(squareSection(kR, 0.030).fits_without_folds);  // 3 cm needs folds
}

TEST(Squeeze, RoundedSquareSectionHandWorked) {
  // a = 4 cm: r = (4a - 2 pi R) / (8 - 2 pi) = (0.16 - 0.1570796) / 1.7168147 = 0.0017010 m,
  // w = a - 2 r = 0.0365979 m, area = a^2 - (4 - pi) r^2 = 0.0016 - 0.8584073 * 2.8935e-6 = 0.00159752 m^2,
  // side force P w = 14e3 * 0.0365979 = 512.37 N/m. Tolerances: rounding of the hand values.
  const SquareSection s = squareSection(kR, 0.04);
  EXPECT_NEAR(s.corner_radius_m, 0.0017010, 1e-7);
  EXPECT_NEAR(s.contact_width_m, 0.0365979, 1e-7);
  EXPECT_NEAR(s.area_m2, 0.00159752, 1e-8);
  EXPECT_NEAR(sideForcePerLength(kP, kR, kR - 0.02), 512.37, 0.01);
  // Perimeter is conserved: 4 (a - 2 r) + 2 pi r = 2 pi R.
  EXPECT_NEAR(4.0 * s.contact_width_m + 2.0 * std::numbers::pi * s.corner_radius_m, 2.0 * std::numbers::pi * kR,
              1e-12);
  // a = 4.5 cm: r = (0.18 - 0.1570796) / 1.7168147 = 0.0133505 m, w = 0.045 - 0.026701 = 0.018299 m.
  EXPECT_NEAR(squareSection(kR, 0.045).contact_width_m, 0.018299, 1e-6);
  // A hole wider than the tube does not touch it; the round section keeps pi R^2.
  const SquareSection wide = squareSection(kR, 0.06);
  EXPECT_EQ(wide.contact_width_m, 0.0);
  EXPECT_NEAR(wide.area_m2, std::numbers::pi * kR * kR, 1e-15);
  // Beyond the fold limit the flat side cannot exceed the side: force P a_min.
  EXPECT_NEAR(sideForcePerLength(kP, kR, 0.01), kP * minimumSquareSide(kR), 1e-9);
}

TEST(Squeeze, LinkStiffnessIsSecantAtFoldLimit) {
  // k = P a_min l / delta_max = 14e3 * 0.0392699 * 0.025 / 0.00536505 = 2561.85 N/m, i.e. P l pi / (2 - pi/2),
  // independent of R. Tolerance: rounding.
  EXPECT_NEAR(linkContactStiffness(kP, kR, kL), 2561.85, 0.01);
  EXPECT_NEAR(linkContactStiffness(kP, 0.0375, kL), linkContactStiffness(kP, kR, kL), 1e-9);
  EXPECT_NEAR(linkContactStiffness(kP, kR, kL) * maximumIndentation(kR),
              sideForcePerLength(kP, kR, maximumIndentation(kR)) * kL, 1e-9);
}

TEST(Squeeze, TipEntryResistanceMatchesBruteForceAndSmallIndentationLimit) {
  const double k = 1000.0;
  // Brute force: the maximum of 4 k (R - d) u / d on a 1e5-point grid (grid error ~1e-9 relative at the peak).
  for (double side : {0.030, 0.040, 0.045, 0.049}) {
    const double c = 0.5 * side;
    const double umax = std::sqrt(kR * kR - c * c);
    double best = 0.0;
    for (int i = 0; i <= 100000; ++i) {
      const double u = umax * i / 100000.0;
      const double d = std::hypot(u, c);
      best = std::max(best, 4.0 * k * (kR - d) * u / d);
    }
    EXPECT_NEAR(tipEntryResistance(k, kR, side), best, 1e-6 * best) << side;
  }
  // Small indentation delta << R: d ~ c + u^2 / (2c), peak at u^2 = 2 c delta / 3, F = 4 k (2 delta / 3)
  // sqrt(2 c delta / 3) / c. delta = 1e-4 m: F = 4000 * 6.6667e-5 * sqrt(0.0249 * 2e-4 / 3) / 0.0249 = 0.013799 N.
  // Tolerance 1 %: the expansion's relative error is O(delta / R) = 0.4 %.
  EXPECT_NEAR(tipEntryResistance(k, kR, 2.0 * (kR - 1e-4)), 0.013799, 0.01 * 0.013799);
  EXPECT_EQ(tipEntryResistance(k, kR, 0.05), 0.0);
}

TEST(Squeeze, EndStiffnessIsThePerLengthStiffnessOverTheEndsAxialExtent) {
  // k' = P pi / (2 - pi/2) = 14e3 * 7.31837 = 102457 N/m per m of tube, whatever R; a link carries k' l, the
  // hemispherical end k' R (its sections over its axial extent R), neither depending on the other's length.
  const double per_length = kP * std::numbers::pi / (2.0 - 0.5 * std::numbers::pi);
  EXPECT_NEAR(squeezeStiffnessPerLength(kP, kR), per_length, 1e-9 * per_length);
  EXPECT_NEAR(squeezeStiffnessPerLength(kP, 0.0375), per_length, 1e-9 * per_length);
  for (double l : {0.0125, 0.025, 0.05}) {
    EXPECT_NEAR(linkContactStiffness(kP, kR, l), per_length * l, 1e-9 * per_length);
  }
  EXPECT_NEAR(tipEndContactStiffness(kP, kR), per_length * kR, 1e-9 * per_length);
  EXPECT_NEAR(tipEndContactStiffness(kP, 2.0 * kR), 2.0 * tipEndContactStiffness(kP, kR), 1e-9 * per_length);
}

TEST(Squeeze, CompetitionThresholdBetweenThreeAndFourCentimetres) {
  // Thrust p pi R^2 = 14e3 * pi * 0.025^2 = 27.489 N against the entry resistance with the end's stiffness: the
  // paper's 4 cm passes, 3 cm does not (issue 5); the resistance at the threshold equals the thrust.
  const double k = tipEndContactStiffness(kP, kR);
  const double thrust = kP * std::numbers::pi * kR * kR;
  const double a = smallestPassableSide(k, kR, thrust);
  EXPECT_GT(a, 0.030);
  EXPECT_LT(a, 0.040);
  EXPECT_NEAR(tipEntryResistance(k, kR, a), thrust, 1e-6 * thrust);
  EXPECT_LT(tipEntryResistance(k, kR, 0.040), thrust);
  EXPECT_GT(tipEntryResistance(k, kR, 0.030), thrust);
  // Both the stiffness and the thrust scale with p: the threshold side is pressure independent, as the perimeter
  // argument (a_min = pi R / 2) is.
  EXPECT_NEAR(smallestPassableSide(tipEndContactStiffness(4e3, kR), kR, 4e3 * std::numbers::pi * kR * kR), a,
              1e-9);
}

}  // namespace
}  // namespace vine::model
