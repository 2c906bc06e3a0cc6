// Gap-point estimation with a sensor noisier than configured: the filters must assume the
// range noise the scans show (SurfaceTracker's measurement), the configured value a floor.
//
// Why it matters (bench faults, 5 cm range noise, 3 cm configured): gap-point filters told too
// little noise follow it, and static corners get speeds above v_min = 0.1 m/s: false ungaps,
// and wall beams beside them moving in the predicted scans. Told the true 5 cm, the row's
// failures went from 6 to 2 of 40 (timeouts only).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "dynamic_gap/perception.hpp"
#include "synthetic_scene.hpp"

using namespace dynamic_gap;
using dynamic_gap::testing::Scene;
using dynamic_gap::testing::Segment;

namespace {

/// The planner's cycle in the benchmarks (bench faults, bench envs): one scan per 0.1 s.
constexpr double kRate = 10.0;

struct Errors {
  std::vector<double> speeds;  ///< |world velocity| of every gap point estimate (m/s)
  double nees = 0.0;           ///< mean of sum_axis (v / sigma_v)^2: 2 for a consistent filter
  std::size_t false_ungaps = 0;  ///< receding ungaps between the (static) wall ends
  std::size_t scans = 0;
  double assumed = 0.0;        ///< the range noise the gap-point filters assumed, last scan (m)
  /// Share of the estimates at or above `speed` (m/s).
  double share_at_least(double speed) const {
    const auto n =
        std::count_if(speeds.begin(), speeds.end(), [&](double s) { return s >= speed; });
    return static_cast<double>(n) / static_cast<double>(speeds.size());
  }
};

/// The room scanned from a robot holding the body velocity `v` for `duration` s, 512 beams,
/// Gaussian range noise of `noise` m (seeded); the first 2 s (the filters' convergence from
/// their 1 m/s prior) are not counted.
Errors run(const PerceptionConfig& config, double noise, const Vec2& v, unsigned seed,
           double duration = 8.0) {
  GapPerception perception(config);
  std::mt19937 rng(seed);
  std::normal_distribution<double> gauss(0.0, 1.0);
  Scene scene;
  scene.segments = dynamic_gap::testing::doorway_room();
  Vec2 pos(-0.8, -0.3);
  Errors e;
  std::size_t counted = 0;
  const int frames = static_cast<int>(std::lround(duration * kRate)) + 1;
  for (int k = 0; k < frames; ++k) {
    PerceptionInput in;
    in.scan = scene.seen_from(pos, 0.0).full_scan(512, 5.0);
    for (double& r : in.scan.ranges) {
      if (std::isfinite(r)) r += noise * gauss(rng);
    }
    in.ego.linear_velocity = v;
    in.time = k / kRate;
    const PerceptionOutput out = perception.update(in);
    EXPECT_EQ(out.status, Status::Ok) << out.reason;
    pos += v / kRate;
    if (in.time < 2.0) continue;
    ++e.scans;
    for (const Gap& g : out.gaps) {
      for (Side s : kSides) {
        const GapPoint& p = g.point(s);
        e.speeds.push_back(p.velocity.norm());
        e.nees += p.velocity.cwiseQuotient(p.velocity_std).squaredNorm();
        ++counted;
      }
    }
    for (const Ungap& u : out.ungaps) e.false_ungaps += u.receding;
    e.assumed = perception.range_noise();
  }
  e.nees /= static_cast<double>(counted);
  return e;
}

PerceptionConfig told(double range_noise) {
  PerceptionConfig c;
  c.estimation.range_noise = range_noise;
  c.surfaces.range_noise = range_noise;
  return c;
}

}  // namespace

TEST(PerceptionRangeNoise, ANoisierSensorThanConfiguredLeavesWallEndsStatic) {
  // 5 cm sensor, 3 cm configured (the defaults), robot standing and driving at 0.3 m/s, three
  // seeds each. The reference is the same filters told the truth (5 cm): 21-33 % of their
  // estimates reach v_min = 0.1 m/s (the bearing, known to a beam, jitters too), 1-9 false
  // receding ungaps in 61 scans. Told 3 cm and not measuring, 42-50 % and 5-14.
  std::size_t truth_ungaps = 0, default_ungaps = 0;
  for (const Vec2& v : {Vec2(0.0, 0.0), Vec2(0.3, 0.0)}) {
    for (unsigned seed = 0; seed < 3; ++seed) {
      const Errors truth = run(told(0.05), 0.05, v, seed);
      const Errors defaults = run(PerceptionConfig{}, 0.05, v, seed);
      ASSERT_GE(defaults.speeds.size(), 7 * defaults.scans)
          << "the eight wall ends, nearly every scan";
      EXPECT_LE(defaults.share_at_least(0.1), truth.share_at_least(0.1) + 0.05)
          << "v " << v.x() << " seed " << seed << ": share of estimates >= 0.1 m/s, told the truth "
          << truth.share_at_least(0.1);
      truth_ungaps += truth.false_ungaps;
      default_ungaps += defaults.false_ungaps;
    }
  }
  EXPECT_LE(default_ungaps, truth_ungaps + truth_ungaps / 4 + 2)
      << "false receding ungaps, told the truth: " << truth_ungaps;
}

TEST(PerceptionRangeNoise, GapPointFiltersAssumeTheMeasuredNoiseWithTheConfiguredFloor) {
  struct Case {
    double sensor, configured, expected, tolerance;
  };
  // A noisier sensor: its noise, as SurfaceTracker measures it (within 15 %, as there). A quieter
  // one, or the same: the configured value exactly (a floor, not a sum of the two).
  for (const Case& c : {Case{0.05, 0.03, 0.05, 0.0075}, Case{0.08, 0.03, 0.08, 0.012},
                        Case{0.01, 0.03, 0.03, 0.0}, Case{0.0, 0.03, 0.03, 0.0},
                        Case{0.05, 0.08, 0.08, 0.0}}) {
    PerceptionConfig config;
    config.estimation.range_noise = c.configured;
    const Errors e = run(config, c.sensor, Vec2(0.3, 0.0), 0, 4.0);
    EXPECT_NEAR(e.assumed, c.expected, c.tolerance)
        << "sensor " << c.sensor << " m, estimation.range_noise " << c.configured;
  }
}
