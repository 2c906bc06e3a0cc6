// accurate_atan2 (gap propagation's bearings) against std::atan2, the formula it replaces, on
// seeded random points over many scales and directions, and at the cases where it hands over
// to the library or folds an octant.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "dynamic_gap/accurate_atan2.hpp"

using dynamic_gap::accurate_atan2;

namespace {
/// The stated bound (accurate_atan2.hpp): two units in the last place of pi, about 9e-16 rad,
/// rounded up.
constexpr double kTolerance = 1e-15;

double error_at(double y, double x) { return std::abs(accurate_atan2(y, x) - std::atan2(y, x)); }
}  // namespace

TEST(AccurateAtan2, WithinToleranceOfStdAtan2OnRandomPoints) {
  std::mt19937_64 rng(14);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI), exponent(-12.0, 12.0);
  double worst = 0.0;
  for (int i = 0; i < 200000; ++i) {
    const double a = angle(rng), r = std::pow(10.0, exponent(rng));
    worst = std::max(worst, error_at(r * std::sin(a), r * std::cos(a)));
  }
  EXPECT_LT(worst, kTolerance);
}

TEST(AccurateAtan2, WithinToleranceWhereTheOctantFolds) {
  // Directions within a few ulp of the fold at tan(pi/8), of the diagonals and of the axes,
  // in all eight octants: the three branches meet there.
  std::mt19937_64 rng(8);
  std::uniform_real_distribution<double> jitter(-1e-9, 1e-9);
  double worst = 0.0;
  for (int octant = 0; octant < 8; ++octant) {
    for (double base : {0.0, M_PI / 8.0, M_PI / 4.0}) {
      for (int i = 0; i < 2000; ++i) {
        const double a = octant * M_PI / 4.0 + (octant % 2 ? -base : base) + jitter(rng);
        worst = std::max(worst, error_at(3.0 * std::sin(a), 3.0 * std::cos(a)));
      }
    }
  }
  EXPECT_LT(worst, kTolerance);
}

TEST(AccurateAtan2, AxesExactlyAsStdAtan2) {
  // On the axes the result is a constant: 0, +-pi/2, +-pi, with std::atan2's signs.
  for (double v : {1e-300, 0.5, 7.0, 1e300}) {
    EXPECT_EQ(accurate_atan2(0.0, v), std::atan2(0.0, v));
    EXPECT_EQ(accurate_atan2(-0.0, v), std::atan2(-0.0, v));
    EXPECT_TRUE(std::signbit(accurate_atan2(-0.0, v)));
    EXPECT_NEAR(accurate_atan2(0.0, -v), std::atan2(0.0, -v), kTolerance);
    EXPECT_NEAR(accurate_atan2(-0.0, -v), std::atan2(-0.0, -v), kTolerance);
    EXPECT_LT(accurate_atan2(-0.0, -v), 0.0);  // -pi, as atan2(-0, -1)
    EXPECT_NEAR(accurate_atan2(v, 0.0), M_PI / 2.0, kTolerance);
    EXPECT_NEAR(accurate_atan2(-v, -0.0), -M_PI / 2.0, kTolerance);
  }
}

TEST(AccurateAtan2, ZerosInfinitiesAndNanAsStdAtan2) {
  const double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (double y : {0.0, -0.0, inf, -inf, 1.0}) {
    for (double x : {0.0, -0.0, inf, -inf}) {
      if (y == 1.0 && std::isfinite(x) && x == 0.0) continue;  // an axis, above
      const double expected = std::atan2(y, x);
      EXPECT_EQ(accurate_atan2(y, x), expected) << y << ", " << x;
      EXPECT_EQ(std::signbit(accurate_atan2(y, x)), std::signbit(expected)) << y << ", " << x;
    }
  }
  EXPECT_TRUE(std::isnan(accurate_atan2(nan, 1.0)));
  EXPECT_TRUE(std::isnan(accurate_atan2(1.0, nan)));
}
