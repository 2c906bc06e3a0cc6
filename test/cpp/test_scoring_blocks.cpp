// Scoring with whole blocks of beams skipped (BlockRanges, issue 14): the same costs bit for
// bit as pose by pose scan_distance, and no heap allocation per cycle once warm.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "dynamic_gap/scan.hpp"
#include "dynamic_gap/scan_propagation.hpp"
#include "dynamic_gap/scoring.hpp"
#include "gap_factories.hpp"
#include "swept_reference.hpp"
#include "synthetic_scene.hpp"
// Last: it declares the C allocators, which the headers above declare first (mm_malloc.h).
#include "allocation_counter.hpp"

using namespace dynamic_gap;
using dynamic_gap::testing::at_beam;
using dynamic_gap::testing::CountedAllocations;
using dynamic_gap::testing::kAllocationCounterAvailable;
using dynamic_gap::testing::Scene;

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

/// Walls and discs around the robot; every disc's edge beams are tracked points moving with
/// a random velocity, some unconverged (the scans carry a reach).
PropagatedScans random_scans(std::mt19937& rng, int beams) {
  std::uniform_real_distribution<double> u(-1.0, 1.0), r01(0.0, 1.0);
  Scene scene;
  for (int w = 0; w < 4; ++w) {
    const Vec2 a(3.0 * u(rng), 3.0 * u(rng)), d(3.0 * u(rng), 3.0 * u(rng));
    if (a.norm() > 0.5) scene.segments.push_back({a, a + d});
  }
  for (int k = 0; k < 4; ++k) {
    const Vec2 c(2.5 * u(rng), 2.5 * u(rng));
    if (c.norm() > 0.7) scene.discs.push_back({c, 0.1 + 0.2 * r01(rng)});
  }
  const PolarScan scan(scene.full_scan(beams));
  std::vector<GapPoint> points;
  const std::size_t n = scan.size();
  for (std::size_t i = 0; i < n; ++i) {
    if (scan.is_free(i)) continue;
    if (std::abs(scan.range(i) - scan.range((i + 1) % n)) < 0.3 &&
        std::abs(scan.range(i) - scan.range((i + n - 1) % n)) < 0.3) {
      continue;
    }
    GapPoint p = at_beam(scan, i, {0.8 * u(rng), 0.8 * u(rng)});
    p.velocity_std = Vec2::Constant(0.5 * r01(rng));
    points.push_back(p);
  }
  return propagate_scan(scan, points, ScanPropagationConfig{});
}

/// A trajectory of poses every 0.5 s over 5 s, along a random arc from the origin.
Trajectory random_trajectory(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Vec2 v(0.6 * u(rng), 0.6 * u(rng));
  const double turn = 0.4 * u(rng);
  Trajectory t;
  Vec2 p = Vec2::Zero();
  double heading = std::atan2(v.y(), v.x());
  for (int k = 0; k <= 10; ++k) {
    TrajectoryPoint q;
    q.time = 0.5 * k;
    q.position = p;
    q.heading = heading;
    q.velocity = v.norm() * Vec2(std::cos(heading), std::sin(heading));
    t.points.push_back(q);
    p += 0.5 * q.velocity;
    heading += 0.5 * turn;
  }
  return t;
}

/// eq. traj_cost's obstacle term pose by pose with scan_distance (no blocks skipped), and
/// the collisions between poses over every point.
TrajectoryCost reference_cost(const PropagatedScans& s, const Trajectory& t,
                              const ScoringConfig& config) {
  TrajectoryCost cost;
  const std::size_t n = t.points.size() - 1;
  double sum = 0.0;
  for (std::size_t k = 1; k <= n; ++k) {
    const double d = scan_distance(s, s.index_at(t.points[k].time), t.points[k].position,
                                   config.max_distance);
    cost.min_distance = std::min(cost.min_distance, d);
    const double c = obstacle_cost(d, config);
    if (c == kInf || dynamic_gap::testing::step_enters_any(s, s.index_at(t.points[k].time), t, k,
                                                           config.inflated_radius)) {
      cost.first_collision = static_cast<long>(k);
      cost.obstacle = kInf;
      return cost;
    }
    sum += c;
  }
  cost.obstacle = sum / static_cast<double>(n);
  return cost;
}

}  // namespace

TEST(ScoringBlocks, SameCostsAsPoseByPoseScanDistance) {
  // Seeded property over scenes, beam counts (a partial last block: 360 = 22.5 blocks) and
  // trajectories, many of them passing walls and discs within r_max.
  std::mt19937 rng(2024);
  const ScoringConfig config;
  TrajectoryScorer scorer(config);
  long near_misses = 0;
  for (int scene = 0; scene < 40; ++scene) {
    const PropagatedScans s = random_scans(rng, scene % 3 == 0 ? 360 : 512);
    scorer.prepare(s, {2.0, 0.0});
    for (int trial = 0; trial < 40; ++trial) {
      const Trajectory t = random_trajectory(rng);
      const TrajectoryCost got = scorer.score(t);
      const TrajectoryCost want = reference_cost(s, t, config);
      ASSERT_EQ(got.obstacle, want.obstacle) << "scene " << scene << " trial " << trial;
      ASSERT_EQ(got.min_distance, want.min_distance) << "scene " << scene << " trial " << trial;
      ASSERT_EQ(got.first_collision, want.first_collision);
      near_misses += std::isfinite(want.min_distance) ? 1 : 0;
    }
  }
  EXPECT_GT(near_misses, 200);  // the property is exercised, not vacuous
}

TEST(ScoringBlocks, WarmScorerAllocatesNothing) {
  if (!kAllocationCounterAvailable) GTEST_SKIP() << "AddressSanitizer owns malloc";
  std::mt19937 rng(5);
  const PropagatedScans first = random_scans(rng, 512), second = random_scans(rng, 512);
  std::vector<Trajectory> candidates;
  for (int i = 0; i < 20; ++i) candidates.push_back(random_trajectory(rng));
  TrajectoryScorer scorer;
  std::vector<TrajectoryCost> costs;
  for (const PropagatedScans* s : {&first, &second}) {  // warm-up: every scan's lists grow
    scorer.prepare(*s, {2.0, 0.0});
    scorer.score(candidates, costs);
  }
  const std::vector<TrajectoryCost> expected = scorer.score(candidates);
  long count = 0;
  {
    CountedAllocations counted;
    scorer.prepare(first, {2.0, 0.0});
    scorer.score(candidates, costs);
    scorer.prepare(second, {2.0, 0.0});
    scorer.score(candidates, costs);
    count = counted.count();
  }
  EXPECT_EQ(count, 0);
  ASSERT_EQ(costs.size(), expected.size());
  for (std::size_t i = 0; i < costs.size(); ++i) EXPECT_EQ(costs[i].total, expected[i].total);
}
