/// Tests of scan.smoothing_beams: an edge-preserving mean along each surface. Expected
/// values by hand (means of the listed ranges) or by the statistics of seeded noise.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "dynamic_gap/errors.hpp"
#include "dynamic_gap/scan.hpp"

using namespace dynamic_gap;

namespace {

const double kInf = std::numeric_limits<double>::infinity();

LaserScan make(std::vector<double> ranges) {
  LaserScan s;
  s.angle_min = -1.0;
  s.angle_increment = 0.001;  // a partial scan
  s.range_min = 0.1;
  s.range_max = 5.0;
  s.ranges = std::move(ranges);
  return s;
}

ScanConfig smoothing(int beams) {
  ScanConfig c;
  c.smoothing_beams = beams;
  c.smoothing_jump = 0.15;
  return c;
}

}  // namespace

TEST(ScanSmoothing, OffByDefaultAndWhenZero) {
  const std::vector<double> r{2.0, 2.1, 1.9, 2.05, 2.0};
  EXPECT_EQ(ScanConfig{}.smoothing_beams, 0);
  const PolarScan s(make(r));
  for (std::size_t i = 0; i < r.size(); ++i) EXPECT_EQ(s.range(i), r[i]);
}

TEST(ScanSmoothing, MeanOfTheSurfaceWithinTheWindow) {
  // One beam each side: beam 2 = (2.06 + 1.96 + 2.04) / 3; the partial scan's first beam
  // has one neighbour: (2.0 + 2.06) / 2. A neighbour 0.2 m off is another surface:
  // beam 1 of the second scan averages 2.0 and 2.05 only.
  const PolarScan s(make({2.0, 2.06, 1.96, 2.04, 2.0}), smoothing(1));
  EXPECT_NEAR(s.range(0), 2.03, 1e-12);
  EXPECT_NEAR(s.range(2), (2.06 + 1.96 + 2.04) / 3.0, 1e-12);
  EXPECT_NEAR(s.range(4), 2.02, 1e-12);
  const PolarScan apart(make({2.0, 2.05, 2.25, 2.25, 2.25}), smoothing(1));
  EXPECT_NEAR(apart.range(1), 2.025, 1e-12);
}

TEST(ScanSmoothing, EdgesAndThinObjectsKeepTheirRanges) {
  // A person (1.0-1.02 m) in front of a wall at 3 m, and a gap (no return) beside it: no
  // return farther than 0.15 m is mixed in, so the person's edge stays at 1.0 and the wall
  // beside it at 3.0; no-return beams stay no return.
  const PolarScan s(make({3.0, 3.0, 1.0, 1.02, 1.0, 3.0, kInf, kInf, 3.0}), smoothing(2));
  EXPECT_NEAR(s.range(0), 3.0, 1e-12);
  EXPECT_NEAR(s.range(1), 3.0, 1e-12);
  EXPECT_NEAR(s.range(2), (1.0 + 1.02 + 1.0) / 3.0, 1e-12);
  EXPECT_NEAR(s.range(5), 3.0, 1e-12);
  EXPECT_EQ(s.kind(6), BeamKind::NoReturn);
  EXPECT_EQ(s.range(6), 5.0);
  EXPECT_NEAR(s.range(8), 3.0, 1e-12);
}

TEST(ScanSmoothing, NoiseOnAWallShrinksBySqrtOfTheWindow) {
  // 2000 beams on a wall at 2 m with 5 cm Gaussian noise: 2 beams either side average 5
  // returns (almost none beyond 0.15 m = 3 sigma), the noise falls to about 5 / sqrt(5) =
  // 2.2 cm (neighbouring means share returns, so the spread is that of one mean).
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, 0.05);
  std::vector<double> r(2000);
  for (double& x : r) x = 2.0 + noise(rng);
  const PolarScan raw(make(r)), smooth(make(r), smoothing(2));
  double raw_ss = 0.0, smooth_ss = 0.0;
  for (std::size_t i = 2; i + 2 < r.size(); ++i) {
    raw_ss += std::pow(raw.range(i) - 2.0, 2);
    smooth_ss += std::pow(smooth.range(i) - 2.0, 2);
  }
  const double n = static_cast<double>(r.size() - 4);
  EXPECT_NEAR(std::sqrt(raw_ss / n), 0.05, 0.003);
  EXPECT_NEAR(std::sqrt(smooth_ss / n), 0.05 / std::sqrt(5.0), 0.003);
}

TEST(ScanSmoothing, ParametersAreValidated) {
  ScanConfig c;
  c.smoothing_beams = -1;
  try {
    c.validate();
    FAIL() << "no throw";
  } catch (const InvalidConfig& e) {
    EXPECT_STREQ(e.what(), "scan.smoothing_beams must be >= 0 (got -1)");
  }
  c = ScanConfig{};
  c.smoothing_jump = 0.0;
  EXPECT_THROW(c.validate(), InvalidConfig);
}
