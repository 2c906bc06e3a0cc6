// The optimised routines of the performance work against straightforward reference
// implementations kept here, on seeded random inputs: scoring (windowed and near-robot beam
// lists vs every beam of every scan), the per-beam table of PolarScan (vs sin/cos per call)
// and the one-block storage of the propagated scans (vs the input scan at t = 0).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "gap_factories.hpp"
#include "dynamic_gap/scan.hpp"
#include "dynamic_gap/scan_propagation.hpp"
#include "dynamic_gap/scoring.hpp"
#include "swept_reference.hpp"

using namespace dynamic_gap;

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

/// A full or partial scan with clutter near the robot, far returns and free beams.
LaserScan random_scan(std::mt19937& rng, std::size_t beams, bool full) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  LaserScan s;
  s.angle_increment = (full ? kTwoPi : 4.0) / static_cast<double>(beams);
  s.angle_min = -kPi + 0.3 * u(rng);
  s.range_min = 0.05;
  s.range_max = 5.0;
  double r = 2.0;
  for (std::size_t i = 0; i < beams; ++i) {
    if (u(rng) < 0.05) r = 0.2 + 6.0 * u(rng) * u(rng);  // a new surface, often near
    r = std::clamp(r + 0.02 * (u(rng) - 0.5), 0.1, 7.0);
    s.ranges.push_back(r > s.range_max ? kInf : r);
  }
  return s;
}

/// Gap points on random beams, half of them moving up to 1 m/s; a third with an unconverged
/// velocity (sigma_v up to 1 m/s), so that points have a reach.
std::vector<GapPoint> random_points(std::mt19937& rng, const PolarScan& scan) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_int_distribution<std::size_t> beam(0, scan.size() - 1);
  std::vector<GapPoint> pts;
  for (int j = 0; j < 12; ++j) {
    const std::size_t b = beam(rng);
    const Vec2 v = j % 2 == 0 ? Vec2(u(rng), u(rng)) : Vec2::Zero();
    pts.push_back(dynamic_gap::testing::at_beam(scan, b, v));
    if (j % 3 == 0) pts.back().velocity_std = Vec2(std::abs(u(rng)), std::abs(u(rng)));
  }
  return pts;
}

/// A random walk from the robot, poses every 0.5 s: many poses near the robot, some far.
Trajectory random_trajectory(std::mt19937& rng, double horizon) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Trajectory t;
  Vec2 p = Vec2::Zero();
  const Vec2 drift(0.3 * u(rng), 0.3 * u(rng));
  for (double time = 0.0; time <= horizon + 1e-9; time += 0.5) {
    const Vec2 v = drift + Vec2(0.2 * u(rng), 0.2 * u(rng));
    t.points.push_back({time, p, bearing_of(v), v});
    p += 0.5 * v;
  }
  return t;
}

/// eq. traj_cost and the social term by brute force: every beam of the scan of each pose;
/// collisions between poses over every point too.
TrajectoryCost reference_cost(const PropagatedScans& scans, const Trajectory& t,
                              const Vec2& waypoint, const ScoringConfig& c) {
  TrajectoryCost cost;
  const auto& pts = t.points;
  cost.terminal = c.terminal_weight * (pts.back().position - waypoint).norm();
  const std::size_t n = pts.size() - 1;
  double sum = 0.0, social = 0.0;
  bool collided = false;
  for (std::size_t k = 1; k <= n && !collided; ++k) {
    const std::size_t at = scans.index_at(pts[k].time);
    double d = kInf;
    for (std::size_t b = 0; b < scans.beams(); ++b) {
      if (scans.occupied(at, b)) {
        d = std::min(d, (scans.point(at, b) - pts[k].position).norm() - scans.reach(at, b));
      }
    }
    for (std::size_t j = 0; j < scans.hidden_count(at); ++j) {
      d = std::min(d, (scans.hidden(at)[j] - pts[k].position).norm());
    }
    if (d >= c.max_distance) d = kInf;
    cost.min_distance = std::min(cost.min_distance, d);
    if (d <= c.inflated_radius ||
        dynamic_gap::testing::step_enters_any(scans, at, t, k, c.inflated_radius)) {
      cost.first_collision = static_cast<long>(k);
      cost.obstacle = kInf;
      collided = true;
    } else if (d < c.max_distance) {
      sum += c.obstacle_weight * std::exp(-c.obstacle_decay * (d - c.inflated_radius));
    }
  }
  if (!collided) cost.obstacle = sum / static_cast<double>(n);
  for (std::size_t k = 1; k <= n; ++k) {
    const std::size_t at = scans.index_at(pts[k].time);
    double worst = 0.0;
    for (std::size_t b = 0; b < scans.beams(); ++b) {
      const long src = scans.source(at, b);
      if (src < 0 || !scans.dynamics()[static_cast<std::size_t>(src)].dynamic) continue;
      const Vec2& q = scans.point(at, b);
      if ((q - pts[k].position).norm() > c.social_radius) continue;
      worst = std::max(worst, relative_velocity_cost(pts[k].position, pts[k].velocity, q,
                                                     scans.velocity(at, b)));
    }
    social += worst;
  }
  cost.social = c.social_weight * social / static_cast<double>(n);
  cost.total = cost.terminal + cost.obstacle + cost.social;
  return cost;
}

void expect_same(double a, double b) {
  if (std::isinf(a) || std::isinf(b)) {
    EXPECT_EQ(a, b);
  } else {
    EXPECT_NEAR(a, b, 1e-9);
  }
}
}  // namespace

TEST(SpeedupReference, ScorerMatchesBruteForceOverEveryBeam) {
  std::mt19937 rng(7);
  ScoringConfig c;
  c.social_weight = 0.7;
  long near_poses = 0, collisions = 0, finite = 0, reaching = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const PolarScan scan(random_scan(rng, trial % 3 == 0 ? 360 : 512, trial % 4 != 3));
    ScanPropagationConfig pc;
    const PropagatedScans scans = propagate_scan(scan, random_points(rng, scan), pc);
    reaching += scans.max_reach(scans.steps() - 1) > 0.0;
    TrajectoryScorer scorer(c);
    const Vec2 waypoint(2.0, 0.5);
    scorer.prepare(scans, waypoint);
    for (int j = 0; j < 25; ++j) {
      const Trajectory t = random_trajectory(rng, pc.horizon);
      for (const auto& p : t.points) {
        near_poses += p.time > 0.0 && p.position.norm() <= c.max_distance;
      }
      const TrajectoryCost got = scorer.score(t);
      const TrajectoryCost want = reference_cost(scans, t, waypoint, c);
      expect_same(got.terminal, want.terminal);
      expect_same(got.obstacle, want.obstacle);
      expect_same(got.social, want.social);
      expect_same(got.total, want.total);
      expect_same(got.min_distance, want.min_distance);
      EXPECT_EQ(got.first_collision, want.first_collision);
      collisions += want.first_collision >= 0;
      finite += std::isfinite(want.total) && want.obstacle > 0.0;
    }
  }
  // The inputs exercise every branch: poses near the robot (near-beam lists), collisions,
  // and finite non-zero obstacle costs; and points with a reach.
  EXPECT_GT(near_poses, 500);
  EXPECT_GT(collisions, 50);
  EXPECT_GT(finite, 10);  // 18 with the points' reach (more of the costs are collisions)
  EXPECT_GT(reaching, 10);
}

TEST(SpeedupReference, ScanPointsAndBearingsMatchSinCosPerBeam) {
  std::mt19937 rng(11);
  for (int trial = 0; trial < 30; ++trial) {
    // Alternating geometries: the shared table must follow the scan's own geometry.
    const LaserScan raw = random_scan(rng, trial % 2 == 0 ? 512 : 257, trial % 3 != 0);
    const PolarScan scan(raw);
    for (std::size_t i = 0; i < scan.size(); ++i) {
      const double bearing =
          wrap_angle(raw.angle_min + static_cast<double>(i) * raw.angle_increment);
      ASSERT_EQ(scan.bearing(i), bearing);
      const Vec2 p = polar_point(scan.range(i), bearing);
      ASSERT_EQ(scan.point(i).x(), p.x());
      ASSERT_EQ(scan.point(i).y(), p.y());
    }
  }
}

TEST(SpeedupReference, PropagatedScansKeepTheInputScanAtTimeZeroAndOneLayoutPerStep) {
  std::mt19937 rng(13);
  for (int trial = 0; trial < 10; ++trial) {
    const PolarScan scan(random_scan(rng, 512, true));
    const PropagatedScans scans = propagate_scan(scan, random_points(rng, scan), {});
    ASSERT_EQ(scans.steps(), 11u);
    for (std::size_t b = 0; b < scan.size(); ++b) {
      const bool obstacle = !scan.is_free(b);
      EXPECT_EQ(scans.occupied(0, b), obstacle);
      EXPECT_EQ(scans.range(0, b), scan.range(b));
      if (obstacle) EXPECT_EQ(scans.point(0, b), scan.point(b));
    }
    for (std::size_t k = 0; k < scans.steps(); ++k) {
      for (std::size_t b = 0; b < scans.beams(); ++b) {
        ASSERT_EQ(scans.ranges(k)[b], scans.range(k, b));
        // Static beams are in every step, where they were.
        const long src = scans.source(0, b);
        if (src >= 0 && !scans.dynamics()[static_cast<std::size_t>(src)].dynamic) {
          EXPECT_LE(scans.range(k, b), scan.range(b));
          EXPECT_TRUE(scans.occupied(k, b));
        }
        if (!scans.occupied(k, b)) {
          EXPECT_EQ(scans.range(k, b), scan.range_max());
          EXPECT_EQ(scans.velocity(k, b), Vec2::Zero());
        }
      }
    }
  }
}

TEST(SpeedupReference, WrapAngleMatchesFmodBitForBit) {
  auto reference = [](double a) {
    a = std::fmod(a + kPi, kTwoPi);
    if (a < 0.0) a += kTwoPi;
    return a - kPi;
  };
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> u(-30.0, 30.0);
  std::vector<double> xs = {0.0, -0.0, kPi, -kPi, kTwoPi, -kTwoPi, 3.0 * kPi, -3.0 * kPi,
                            std::nextafter(kPi, 0.0), std::nextafter(-kPi, 0.0),
                            std::nextafter(3.0 * kPi, 0.0), 1e-300, -1e-300, 1e6, -1e6};
  for (int i = 0; i < 200000; ++i) xs.push_back(i % 2 ? u(rng) : u(rng) / 10.0);
  for (double x : xs) {
    const double got = wrap_angle(x), want = reference(x);
    ASSERT_EQ(std::signbit(got), std::signbit(want)) << x;
    ASSERT_EQ(got, want) << x;
  }
  EXPECT_TRUE(std::isnan(wrap_angle(std::numeric_limits<double>::quiet_NaN())));
  EXPECT_TRUE(std::isnan(wrap_angle(kInf)));
}
