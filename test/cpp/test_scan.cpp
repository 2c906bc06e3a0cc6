#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "dynamic_gap/errors.hpp"
#include "dynamic_gap/scan.hpp"

using namespace dynamic_gap;

namespace {
const double kInf = std::numeric_limits<double>::infinity();
const double kNaN = std::numeric_limits<double>::quiet_NaN();

LaserScan make(std::vector<double> ranges, double angle_min = -1.0, double inc = 0.1) {
  LaserScan s;
  s.angle_min = angle_min;
  s.angle_increment = inc;
  s.range_min = 0.1;
  s.range_max = 5.0;
  s.ranges = std::move(ranges);
  return s;
}
}  // namespace

TEST(Scan, GeometryFromMessageFields) {
  const PolarScan s(make({1.0, 2.0, 3.0}, -1.0, 0.25));
  EXPECT_EQ(s.size(), 3u);
  EXPECT_NEAR(s.bearing(0), -1.0, 1e-12);
  EXPECT_NEAR(s.bearing(2), -0.5, 1e-12);
  EXPECT_NEAR(s.point(1).x(), 2.0 * std::cos(-0.75), 1e-12);
  EXPECT_NEAR(s.point(1).y(), 2.0 * std::sin(-0.75), 1e-12);
  EXPECT_FALSE(s.full_circle());
}

TEST(Scan, FullCircleDetectedFromBeamCountAndIncrement) {
  std::vector<double> r(360, 1.0);
  EXPECT_TRUE(PolarScan(make(r, -kPi, kTwoPi / 360)).full_circle());
  // 270 degree scan (a typical Hokuyo) is not.
  std::vector<double> q(1081, 1.0);
  EXPECT_FALSE(PolarScan(make(q, -2.356, 4.712 / 1080)).full_circle());
  // Drivers that repeat the first beam at +pi are accepted as full.
  std::vector<double> d(361, 1.0);
  EXPECT_TRUE(PolarScan(make(d, -kPi, kTwoPi / 360)).full_circle());
}

TEST(Scan, BearingsWrapIntoMinusPiPi) {
  const PolarScan s(make({1, 1, 1, 1}, 3.0, 0.1));
  EXPECT_NEAR(s.bearing(2), 3.2 - kTwoPi, 1e-12);
}

TEST(Scan, RulesForSpecialRanges) {
  // +inf and >= range_max: free at range_max. -inf: obstacle at range_min.
  const PolarScan s(make({kInf, 7.0, 5.0, -kInf, 2.0}));
  EXPECT_EQ(s.kind(0), BeamKind::NoReturn);
  EXPECT_EQ(s.kind(1), BeamKind::NoReturn);
  EXPECT_EQ(s.kind(2), BeamKind::NoReturn);
  EXPECT_DOUBLE_EQ(s.range(1), 5.0);
  EXPECT_EQ(s.kind(3), BeamKind::TooClose);
  EXPECT_DOUBLE_EQ(s.range(3), 0.1);
  EXPECT_EQ(s.kind(4), BeamKind::Hit);
  EXPECT_DOUBLE_EQ(s.range(4), 2.0);
}

TEST(Scan, ShortInvalidRunTakesNearerNeighbour) {
  // NaN and a finite value below range_min are both invalid readings.
  const PolarScan s(make({3.0, kNaN, 0.05, 2.0}));
  EXPECT_EQ(s.kind(1), BeamKind::Filled);
  EXPECT_EQ(s.kind(2), BeamKind::Filled);
  EXPECT_DOUBLE_EQ(s.range(1), 2.0);
  EXPECT_DOUBLE_EQ(s.range(2), 2.0);
}

TEST(Scan, InvalidBetweenFreeBeamsStaysFree) {
  const PolarScan s(make({kInf, kNaN, kInf, 1.0}));
  EXPECT_EQ(s.kind(1), BeamKind::NoReturn);
  EXPECT_DOUBLE_EQ(s.range(1), 5.0);
}

TEST(Scan, LongInvalidRunIsBlockedAtRangeMin) {
  ScanConfig c;
  c.max_fill_beams = 2;
  const PolarScan s(make({3.0, kNaN, kNaN, kNaN, 3.0}), c);
  for (int i = 1; i <= 3; ++i) {
    EXPECT_EQ(s.kind(i), BeamKind::Blocked);
    EXPECT_DOUBLE_EQ(s.range(i), 0.1);
  }
}

TEST(Scan, InvalidRunAcrossTheSeamOfAFullScan) {
  std::vector<double> r(8, 2.0);
  r[7] = kNaN;
  r[0] = kNaN;
  r[1] = 1.5;
  const PolarScan s(make(r, -kPi, kTwoPi / 8));
  EXPECT_EQ(s.kind(7), BeamKind::Filled);
  EXPECT_EQ(s.kind(0), BeamKind::Filled);
  EXPECT_DOUBLE_EQ(s.range(0), 1.5);  // min(neighbour 6 = 2.0, neighbour 1 = 1.5)
  EXPECT_DOUBLE_EQ(s.range(7), 1.5);
}

TEST(Scan, AllNaNIsBlockedEverywhere) {
  const PolarScan s(make(std::vector<double>(10, kNaN)));
  EXPECT_EQ(s.count(BeamKind::Blocked), 10u);
}

TEST(Scan, BeamAtBearing) {
  const PolarScan s(make({1, 1, 1, 1}, -1.0, 0.1));
  EXPECT_EQ(s.beam_at(-0.79), 2);
  EXPECT_EQ(s.beam_at(0.5), -1);
  std::vector<double> r(8, 1.0);
  const PolarScan f(make(r, -kPi, kTwoPi / 8));
  EXPECT_EQ(f.beam_at(kPi - 0.01), 0);  // wraps to the first beam
}

TEST(Scan, MalformedGeometryNamesTheField) {
  auto expect_message = [](LaserScan s, const std::string& field) {
    try {
      PolarScan p(s);
      ADD_FAILURE() << "no throw for " << field;
    } catch (const InvalidInput& e) {
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
    }
  };
  expect_message(make({}), "scan.ranges.size()");
  expect_message(make({1.0, 1.0}, -1.0, 0.0), "scan.angle_increment");
  expect_message(make({1.0, 1.0}, -1.0, kNaN), "scan.angle_increment");
  expect_message(make({1.0, 1.0}, kInf, 0.1), "scan.angle_min");
  LaserScan bad_max = make({1.0, 1.0});
  bad_max.range_max = 0.05;
  expect_message(bad_max, "scan.range_max");
  LaserScan bad_min = make({1.0, 1.0});
  bad_min.range_min = -1.0;
  expect_message(bad_min, "scan.range_min");
  expect_message(make(std::vector<double>(100, 1.0), 0.0, 0.1), "field of view");
}

TEST(Scan, InvalidConfigNamesField) {
  ScanConfig c;
  c.max_fill_beams = -1;
  try {
    c.validate();
    FAIL();
  } catch (const InvalidConfig& e) {
    EXPECT_STREQ(e.what(), "scan.max_fill_beams must be >= 0 (got -1)");
  }
}

// ---- what "no return" and a long invalid run mean (scan.nan_means, no_return_margin,
// zero_means_no_return), and isolated returns; the planner-level cases are in
// test/python/test_scan_no_return.py and test_scan_isolated_returns.py.

TEST(Scan, LongInvalidRunMeansWhatNanMeansSays) {
  // returns at 1 m beside the run: nearer than unknown_range, which therefore holds
  const std::vector<double> r = {1.0, kNaN, kNaN, kNaN, kNaN, 1.0};
  ScanConfig c;
  c.nan_means = NanMeaning::Free;
  const PolarScan free_scan(make(r), c);
  c.nan_means = NanMeaning::Unknown;
  c.unknown_range = 1.5;
  const PolarScan unknown_scan(make(r), c);
  for (int i = 1; i <= 4; ++i) {
    EXPECT_EQ(free_scan.kind(i), BeamKind::NoReturn);
    EXPECT_DOUBLE_EQ(free_scan.range(i), 5.0);
    EXPECT_TRUE(free_scan.is_free(i));
    EXPECT_FALSE(free_scan.is_obstacle(i));
    EXPECT_EQ(unknown_scan.kind(i), BeamKind::Unknown);
    EXPECT_DOUBLE_EQ(unknown_scan.range(i), 1.5);
    EXPECT_TRUE(unknown_scan.is_free(i));     // for gap detection
    EXPECT_TRUE(unknown_scan.is_obstacle(i));  // for safety and scoring
  }
}

TEST(Scan, NoReturnMarginAndZero) {
  ScanConfig c;
  c.no_return_margin = 0.01;
  const PolarScan s(make({2.0, 5.0 - 1e-4, 5.0 - 0.02, 2.0}), c);
  EXPECT_EQ(s.kind(1), BeamKind::NoReturn);
  EXPECT_EQ(s.kind(2), BeamKind::Hit);
  EXPECT_EQ(PolarScan(make({2.0, 5.0 - 1e-4, 5.0 - 1e-4, 2.0})).kind(1), BeamKind::Hit);  // two: not a spike
  c = ScanConfig{};
  c.zero_means_no_return = true;
  EXPECT_EQ(PolarScan(make({2.0, 0.0, 2.0}), c).kind(1), BeamKind::NoReturn);
  EXPECT_EQ(PolarScan(make({2.0, 0.0, 2.0})).kind(1), BeamKind::Filled);
}

TEST(Scan, IsolatedReturnIsReplacedAndAPairIsKept) {
  const PolarScan wall(make({3.0, 3.0, 1.0, 3.2, 3.2}));
  EXPECT_EQ(wall.kind(2), BeamKind::Filled);
  EXPECT_DOUBLE_EQ(wall.range(2), 3.0);
  const PolarScan open(make({kInf, kInf, 2.5, kInf, kInf}));
  EXPECT_EQ(open.kind(2), BeamKind::NoReturn);
  const PolarScan pair(make({kInf, 1.0, 1.1, kInf, kInf}));
  EXPECT_EQ(pair.kind(1), BeamKind::Hit);
  EXPECT_EQ(pair.kind(2), BeamKind::Hit);
  const PolarScan grazing(make({1.0, 1.5, 2.0, 2.5, 3.0}));  // one neighbour nearer, one farther
  for (int i = 0; i < 5; ++i) EXPECT_EQ(grazing.kind(i), BeamKind::Hit);
  ScanConfig off;
  off.isolated_jump = 0.0;
  EXPECT_EQ(PolarScan(make({3.0, 3.0, 1.0, 3.2, 3.2}), off).kind(2), BeamKind::Hit);
}

TEST(Scan, NewScanParametersAreValidated) {
  ScanConfig c;
  c.unknown_range = 0.0;
  EXPECT_THROW(c.validate(), InvalidConfig);
  c = ScanConfig{};
  c.no_return_margin = kNaN;
  EXPECT_THROW(c.validate(), InvalidConfig);
  c = ScanConfig{};
  c.isolated_jump = -1.0;
  try {
    c.validate();
    FAIL() << "no throw";
  } catch (const InvalidConfig& e) {
    EXPECT_STREQ(e.what(), "scan.isolated_jump must be finite and >= 0 (got -1)");
  }
}
