/// Tests of scan.smoothing_beams: an edge-preserving mean along each surface of a noisy scan.
/// Expected values by hand (means of the listed ranges) or by the statistics of seeded noise.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "config_testing.hpp"
#include "dynamic_gap/scan.hpp"

using namespace dynamic_gap;

namespace {

const double kInf = std::numeric_limits<double>::infinity();

/// Smoothing measures each scan's own noise (its median second difference) and acts only on a
/// noisy one, where the roughness is the noise's. So every scan here carries, after its
/// listed beams, 60 returns of a wall at 3 m alternating by
/// `context` either side: each second difference there is 4 context, which makes the scan's
/// noise 1.4826 * 4 context / sqrt(6) (4.8 cm for 2 cm, above smoothing_min_noise) and the
/// gate 3 sqrt(6) of it: 3 * 1.4826 * 0.08 = 0.356 m. The listed beams keep their indices.
void append_noise_context(std::vector<double>& ranges, double context) {
  for (int i = 0; i < 60; ++i) ranges.push_back(3.0 + (i % 2 == 0 ? context : -context));
}

LaserScan make(std::vector<double> ranges, double context = 0.02) {
  append_noise_context(ranges, context);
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

TEST(ScanSmoothing, OneBeamByDefaultAndOffWhenZero) {
  const std::vector<double> r{2.0, 2.1, 1.9, 2.05, 2.0};
  EXPECT_EQ(ScanConfig{}.smoothing_beams, 1);
  const PolarScan by_default(make(r));
  EXPECT_NEAR(by_default.range(1), (2.0 + 2.1 + 1.9) / 3.0, 1e-12);
  EXPECT_EQ(by_default.unsmoothed_range(1), 2.1);
  const PolarScan off(make(r), smoothing(0));
  for (std::size_t i = 0; i < r.size(); ++i) {
    EXPECT_EQ(off.range(i), r[i]);
    EXPECT_EQ(off.unsmoothed_range(i), r[i]);
  }
}

TEST(ScanSmoothing, QuietScansKeepEveryReturn) {
  // A context of +-0.5 cm: the scan's noise is 1.4826 * 0.02 / sqrt(6) = 1.2 cm, below the
  // default smoothing_min_noise (2 cm): nothing is averaged. With it at 0, beam 1 is (its
  // second difference 0.05 is within that scan's gate, 3 * 1.4826 * 0.02 = 0.089).
  const std::vector<double> r{2.0, 2.02, 1.99, 2.01, 2.0};
  const PolarScan quiet(make(r, 0.005));
  for (std::size_t i = 0; i < r.size(); ++i) EXPECT_EQ(quiet.range(i), r[i]);
  ScanConfig always = smoothing(1);
  always.smoothing_min_noise = 0.0;
  const PolarScan smoothed(make(r, 0.005), always);
  EXPECT_NEAR(smoothed.range(1), (2.0 + 2.02 + 1.99) / 3.0, 1e-12);
  // A scan without any noise (exact ray casts): nothing either, whatever the setting.
  const PolarScan exact(make(r, 0.0), always);
  for (std::size_t i = 0; i < r.size(); ++i) EXPECT_EQ(exact.range(i), r[i]);
}

TEST(ScanSmoothing, RoughnessBeyondTheNoiseIsGeometry) {
  // A context of +-1 cm: noise 1.4826 * 0.04 / sqrt(6) = 2.4 cm, gate 3 * 1.4826 * 0.04 =
  // 0.178 m. A corner's apex 2.1 - 2 * 1.95 + 2.1 = 0.3 is beyond it and keeps its range,
  // although its neighbours are on its surface (0.15 from it); a shallower one, 2.05 - 2 *
  // 1.98 + 2.05 = 0.14, is the mean of its window's three.
  EXPECT_EQ(PolarScan(make({2.1, 2.1, 1.95, 2.1, 2.1}, 0.01), smoothing(1)).range(2), 1.95);
  EXPECT_NEAR(PolarScan(make({2.05, 2.05, 1.98, 2.05, 2.05}, 0.01), smoothing(1)).range(2),
              (2.05 + 1.98 + 2.05) / 3.0, 1e-12);
}

TEST(ScanSmoothing, SymmetricMeanOfTheSurfaceWithinTheWindow) {
  // One beam each side: beam 2 = (2.06 + 1.96 + 2.04) / 3. The partial scan's first and
  // last beams have a neighbour on one side only, so their window is themselves: 2.0. A
  // neighbour 0.2 m off is another surface: beam 1 of the second scan has one on its right,
  // so it keeps 2.05, while beam 3 averages the three 2.25s.
  const PolarScan s(make({2.0, 2.06, 1.96, 2.04, 2.0}), smoothing(1));
  EXPECT_EQ(s.range(0), 2.0);
  EXPECT_NEAR(s.range(2), (2.06 + 1.96 + 2.04) / 3.0, 1e-12);
  EXPECT_EQ(s.range(4), 2.0);
  const PolarScan apart(make({2.0, 2.05, 2.25, 2.25, 2.25}), smoothing(1));
  EXPECT_EQ(apart.range(1), 2.05);
  EXPECT_NEAR(apart.range(3), 2.25, 1e-12);
  // Two beams each side where both sides have them, one where only one more does.
  const PolarScan wide(make({2.0, 2.1, 1.98, 2.05, 2.0, 2.1}), smoothing(2));
  EXPECT_NEAR(wide.range(1), (2.0 + 2.1 + 1.98) / 3.0, 1e-12);
  EXPECT_NEAR(wide.range(2), (2.0 + 2.1 + 1.98 + 2.05 + 2.0) / 5.0, 1e-12);
}

TEST(ScanSmoothing, EdgesAndThinObjectsKeepTheirRanges) {
  // A person (1.0-1.02 m) in front of a wall at 3 m, and a gap (no return) beside it: no
  // return farther than 0.15 m is mixed in, so the person's edges stay at 1.0, its middle
  // beam averages its own three, and the wall beside it stays at 3.0; no-return beams stay
  // no return.
  const PolarScan s(make({3.0, 3.0, 1.0, 1.02, 1.0, 3.0, kInf, kInf, 3.0}), smoothing(2));
  EXPECT_NEAR(s.range(0), 3.0, 1e-12);
  EXPECT_NEAR(s.range(1), 3.0, 1e-12);
  EXPECT_EQ(s.range(2), 1.0);
  EXPECT_NEAR(s.range(3), (1.0 + 1.02 + 1.0) / 3.0, 1e-12);
  EXPECT_EQ(s.range(4), 1.0);
  EXPECT_NEAR(s.range(5), 3.0, 1e-12);
  EXPECT_EQ(s.kind(6), BeamKind::NoReturn);
  EXPECT_EQ(s.range(6), 5.0);
  EXPECT_NEAR(s.range(8), 3.0, 1e-12);
}

TEST(ScanSmoothing, AReturnInTheNoisesTailIsSmoothedToo) {
  // The surface is the window's median (k = 2: 1.95 here), not the beam itself: 1.84 is
  // within 0.15 of it, so all five are averaged, although 1.84 is 0.16 from 2.0.
  const PolarScan tail(make({2.0, 1.95, 1.84, 1.9, 2.0}), smoothing(2));
  EXPECT_NEAR(tail.range(2), (2.0 + 1.95 + 1.84 + 1.9 + 2.0) / 5.0, 1e-12);
  // Farther than 0.15 from the median (2.0): the neighbours within 0.15 of the beam itself,
  // 1.9 only.
  const PolarScan far(make({2.0, 2.0, 1.82, 1.9, 2.1}), smoothing(2));
  EXPECT_NEAR(far.range(2), (1.82 + 1.9) / 2.0, 1e-12);
  // A thin object 0.2 m in front of a wall has no neighbour within 0.15: it stays.
  const PolarScan leg(make({2.0, 2.0, 1.8, 2.0, 2.0}), smoothing(2));
  EXPECT_EQ(leg.range(2), 1.8);
}

TEST(ScanSmoothing, AGrazingEdgeOfAPersonKeepsItsRange) {
  // A person (a disc of 0.25 m) 1.9 m ahead, 512 beams over the full circle: ~21 beams on
  // it, and at its edges the range climbs steeply from beam to beam (grazing incidence).
  // A window cut off by the surface's end on one side only would average the edge beam
  // with nearer returns on the other and pull the gap point there 3-4 cm nearer (the
  // reason smoothing was off by default). The window is symmetric: it shrinks to the
  // beams both sides have, so an edge beam (whose outer neighbour is the wall behind)
  // keeps its range exactly, and an interior beam's symmetric mean departs from it only
  // by the range's curvature over the window (under 1 cm here).
  const int n = 512;
  const double d = 1.9, radius = 0.25, wall = 4.0;
  LaserScan s;
  s.angle_min = -M_PI;
  s.angle_increment = 2.0 * M_PI / n;
  s.range_min = 0.1;
  s.range_max = 5.0;
  std::vector<bool> on_person(n, false);
  for (int i = 0; i < n; ++i) {
    const double a = s.angle_min + i * s.angle_increment, lateral = d * std::sin(a);
    if (std::cos(a) > 0.0 && std::abs(lateral) < radius) {
      s.ranges.push_back(d * std::cos(a) - std::sqrt(radius * radius - lateral * lateral));
      on_person[static_cast<std::size_t>(i)] = true;
    } else {
      s.ranges.push_back(wall + (i % 2 == 0 ? 0.02 : -0.02));  // the noise context (make)
    }
  }
  const PolarScan smooth(s, smoothing(2));
  int first = -1, last = -1;
  for (int i = 0; i < n; ++i) {
    if (!on_person[static_cast<std::size_t>(i)]) continue;
    if (first < 0) first = i;
    last = i;
    EXPECT_NEAR(smooth.range(static_cast<std::size_t>(i)), s.ranges[static_cast<std::size_t>(i)], 0.01) << "beam " << i;
  }
  ASSERT_GT(last - first, 15);
  EXPECT_EQ(smooth.range(static_cast<std::size_t>(first)), s.ranges[static_cast<std::size_t>(first)]);
  EXPECT_EQ(smooth.range(static_cast<std::size_t>(last)), s.ranges[static_cast<std::size_t>(last)]);
}

TEST(ScanSmoothing, NoiseOnAWallShrinksBySqrtOfTheWindow) {
  // 2000 beams on a wall at 2 m with 5 cm Gaussian noise: 2 beams either side average 5
  // returns (almost none beyond 0.15 m = 3 sigma), the noise falls to about 5 / sqrt(5) =
  // 2.2 cm (neighbouring means share returns, so the spread is that of one mean).
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, 0.05);
  std::vector<double> r(2000);
  for (double& x : r) x = 2.0 + noise(rng);
  const PolarScan raw(make(r), smoothing(0)), smooth(make(r), smoothing(2));
  double raw_ss = 0.0, smooth_ss = 0.0;
  for (std::size_t i = 2; i + 2 < r.size(); ++i) {
    raw_ss += std::pow(raw.range(i) - 2.0, 2);
    smooth_ss += std::pow(smooth.range(i) - 2.0, 2);
  }
  const double n = static_cast<double>(r.size() - 4);
  EXPECT_NEAR(std::sqrt(raw_ss / n), 0.05, 0.003);
  EXPECT_NEAR(std::sqrt(smooth_ss / n), 0.05 / std::sqrt(5.0), 0.003);
  // The tail too, which is what the collision test sees: 2.3 % of raw returns are more than
  // 2 sigma (10 cm) nearer than the wall, about 46 of 2000; of the smoothed returns (a
  // spread of 2.2 cm) almost none, only those so deep in the tail that no neighbour lies
  // within 0.15 m of them (they look like a thin object and keep their range).
  int nearer_raw = 0, nearer_smooth = 0;
  for (std::size_t i = 2; i + 2 < r.size(); ++i) {
    nearer_raw += raw.range(i) < 2.0 - 0.10;
    nearer_smooth += smooth.range(i) < 2.0 - 0.10;
  }
  EXPECT_GT(nearer_raw, 30);
  EXPECT_LE(nearer_smooth, 5);
}

TEST(ScanSmoothing, ParametersAreValidated) {
  auto message = [](auto set) { return dynamic_gap::testing::validation_error_after<ScanConfig>(set); };
  EXPECT_EQ(message([](auto& c) { c.smoothing_beams = -1; }), "scan.smoothing_beams must be >= 0 (got -1)");
  EXPECT_EQ(message([](auto& c) { c.smoothing_jump = 0.0; }), "scan.smoothing_jump must be finite and > 0 (got 0)");
  EXPECT_EQ(message([](auto& c) { c.smoothing_min_noise = -0.01; }),
            "scan.smoothing_min_noise must be finite and >= 0 (got -0.01)");
}
