// Collisions between a trajectory's samples (issue 12): the robot and every moving obstacle
// point move in straight lines from one sample to the next (the points at their constant
// velocity, as scan propagation moves them), and a trajectory collides where the robot comes
// within r_infl of such a point at any time of that motion, not only at the samples, 0.5 s
// apart; static structure is judged at the samples.
// Defaults: r_infl = 0.3 m, r_max = 0.5 m.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "gap_factories.hpp"
#include "dynamic_gap/scan.hpp"
#include "dynamic_gap/scan_propagation.hpp"
#include "dynamic_gap/scoring.hpp"
#include "synthetic_scene.hpp"

using namespace dynamic_gap;
using dynamic_gap::testing::Disc;
using dynamic_gap::testing::Scene;
using dynamic_gap::testing::Segment;

namespace {

/// Constant velocity v from `from`, samples every dt for `duration` seconds.
Trajectory straight(const Vec2& v, const Vec2& from = Vec2::Zero(), double dt = 0.5,
                    double duration = 4.0) {
  Trajectory t;
  const int n = static_cast<int>(std::lround(duration / dt));
  for (int k = 0; k <= n; ++k) {
    TrajectoryPoint p;
    p.time = k * dt;
    p.position = from + v * p.time;
    p.velocity = v;
    t.points.push_back(p);
  }
  return t;
}

struct MovingDisc {
  Disc disc;
  Vec2 velocity;
};

/// The scene's scan, with every run end a gap point carrying the velocity of the disc it lies
/// on (zero on walls and still discs): what a converged tracker would give.
PropagatedScans propagated(const std::vector<MovingDisc>& discs,
                           const std::vector<Segment>& walls = {}) {
  Scene scene;
  for (const MovingDisc& d : discs) scene.discs.push_back(d.disc);
  scene.segments = walls;
  const PolarScan scan(scene.full_scan(1440));
  std::vector<GapPoint> points = dynamic_gap::testing::run_edges(scan, Vec2::Zero());
  for (GapPoint& p : points) {
    for (const MovingDisc& d : discs) {
      if (std::abs((p.position - d.disc.center).norm() - d.disc.radius) < 1e-6) p.velocity = d.velocity;
    }
  }
  return propagate_scan(scan, points, ScanPropagationConfig{});
}

TrajectoryCost scored(const PropagatedScans& scans, const Trajectory& t) {
  TrajectoryScorer scorer;
  scorer.prepare(scans, {3.0, 0.0});
  return scorer.score(t);
}

}  // namespace

TEST(SweptCollision, ThinObstacleCrossingBetweenSamplesCollides) {
  // A pole (r = 0.05) crosses the robot's line at 1.6 m/s: centre (0.3, 1.2 - 1.6 t). The
  // robot drives along x at 0.4 m/s. At t = 0.75 both are at (0.3, 0): contact. At the
  // samples around it the pole's surface is 0.362 m away (t = 0.5: robot (0.2, 0), centre
  // (0.3, 0.4), |(0.1, 0.4)| - 0.05; t = 1.0: robot (0.4, 0), centre (0.3, -0.4), the same),
  // and farther at every other sample, so a check of the samples alone finds no collision.
  const PropagatedScans scans = propagated({{{{0.3, 1.2}, 0.05}, {0.0, -1.6}}});
  const TrajectoryCost c = scored(scans, straight({0.4, 0.0}));
  EXPECT_EQ(c.first_collision, 2);  // the motion from sample 1 (0.5 s) to sample 2 (1.0 s)
  EXPECT_FALSE(c.safe());
  // The same pole passing 0.5 m ahead of the robot's line (centre x = 0.8 at t = 0.75, when
  // the robot is at 0.3; the robot reaches x = 0.8 at 2 s, when the pole is 2 m away) is
  // no collision at any time.
  const PropagatedScans ahead = propagated({{{{0.8, 1.2}, 0.05}, {0.0, -1.6}}});
  EXPECT_TRUE(scored(ahead, straight({0.4, 0.0})).safe());
}

TEST(SweptCollision, StandingStillIsStruckBetweenSamples) {
  // A robot that waits at the origin; the pole passes over it at t = 0.75 (centre
  // (0, 1.2 - 1.6 t)), 0.4 m from it at t = 0.5 and t = 1.0 (surface 0.35 m).
  const PropagatedScans scans = propagated({{{{0.0, 1.2}, 0.05}, {0.0, -1.6}}});
  const TrajectoryCost c = scored(scans, straight(Vec2::Zero()));
  EXPECT_EQ(c.first_collision, 2);
}

TEST(SweptCollision, StaticStructureIsJudgedAtTheSamples) {
  // A robot at 1 m/s steps 0.5 m from (0, 0) to (0.5, 0) in the first 0.5 s. A post
  // (r = 0.01) at (0.25, 0.29) is 0.373 m from both ends of that step (|(0.25, 0.29)| - 0.01)
  // and 0.28 m from its middle. Static structure is scored at the samples, as the paper
  // does (scoring.cpp says why): no collision, and the pose cost of 0.373 m.
  const PropagatedScans scans = propagated({{{{0.25, 0.29}, 0.01}, Vec2::Zero()}});
  const TrajectoryCost c = scored(scans, straight({1.0, 0.0}, Vec2::Zero(), 0.5, 2.0));
  EXPECT_TRUE(c.safe());
  EXPECT_NEAR(c.min_distance, std::hypot(0.25, 0.29) - 0.01, 0.01);
  // The same post walking toward the line at 0.2 m/s (a person's edge): 0.23 m from the
  // robot at t = 0.25 (centre (0.25, 0.24)), 0.304 m at the sample (robot (0.5, 0), centre
  // (0.25, 0.19)): the step enters it.
  const PropagatedScans moving = propagated({{{{0.25, 0.29}, 0.01}, {0.0, -0.2}}});
  EXPECT_EQ(scored(moving, straight({1.0, 0.0}, Vec2::Zero(), 0.5, 2.0)).first_collision, 1);
}

TEST(SweptCollision, LeavingWhatTheRobotIsAlreadyNearIsNoCollision) {
  // A pole 0.2 m behind the robot now (within r_infl), following it at 0.1 m/s while the
  // robot drives away at 0.4 m/s: 0.34 m from it at the first sample (0.2 m - (-0.15 m), less
  // r = 0.01), farther after. The first step starts inside r_infl and leaves it: only
  // entering counts, and the samples judge it as they did before.
  const PropagatedScans scans = propagated({{{{-0.2, 0.0}, 0.01}, {0.1, 0.0}}});
  EXPECT_TRUE(scored(scans, straight({0.4, 0.0})).safe());
}

TEST(SweptCollision, FirstCollisionAgreesWithDenseSamplingOfTheSameMotion) {
  // Random scenes (a wall, still and moving discs, thin as legs and poles or as wide as a
  // person, up to 1.5 m/s) and random straight trajectories up to the benchmark robot's
  // 1 m/s. The reference: the points of L_k (k = the sample's scan), moved at their velocity,
  // against the robot at 401 instants of each step; a collision where a distance less reach
  // is at most r_infl after being above it at the step's start, or at a sample. Trials with
  // an approach within 1 mm of r_infl are ambiguous between the two and are not compared.
  std::mt19937 rng(12);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double r_infl = ScoringConfig{}.inflated_radius;
  int compared = 0, collisions = 0, between = 0;
  for (int trial = 0; trial < 1000; ++trial) {
    std::vector<MovingDisc> discs;
    for (int i = 0; i < 4; ++i) {
      const Vec2 c(2.0 * u(rng), 2.0 * u(rng));
      if (c.norm() < 0.6) continue;
      const double r = 0.03 + 0.17 * (u(rng) + 1.0) / 2.0;
      const Vec2 v = i % 2 == 0 ? Vec2(Vec2(1.5 * u(rng), 1.5 * u(rng)) / std::sqrt(2.0)) : Vec2(Vec2::Zero());
      discs.push_back({{c, r}, v});
    }
    const std::vector<Segment> walls{{{-3.0, 2.5}, {3.0, 2.5}}};
    const PropagatedScans scans = propagated(discs, walls);
    const double heading = M_PI * u(rng), speed = 0.5 * (u(rng) + 1.0);
    const Trajectory t = straight(speed * Vec2(std::cos(heading), std::sin(heading)));

    long expected = -1;
    bool ambiguous = false, only_between = false;
    for (std::size_t k = 1; k < t.points.size() && expected < 0; ++k) {
      const std::size_t at = scans.index_at(t.points[k].time);
      const double t0 = t.points[k - 1].time, t1 = t.points[k].time;
      const Vec2 p0 = t.points[k - 1].position, p1 = t.points[k].position;
      bool at_sample = false, in_between = false;
      // One point (reach, velocity zero for a static one) against the step.
      // Static points (moving = false) count at the samples only.
      auto judge = [&](const Vec2& q, const Vec2& v, double reach, bool moving) {
        auto gap_at = [&](double s) {
          const Vec2 p = p0 + s * (p1 - p0);
          return (p - (q + v * (t0 + s * (t1 - t0) - scans.time(at)))).norm() - reach - r_infl;
        };
        const double start = gap_at(0.0), end = gap_at(1.0);
        const double travel = ((p1 - p0) - v * (t1 - t0)).norm();
        if (end - travel > 1e-3) return;  // farther than its relative travel: never near
        double lowest = end;
        for (int j = 0; j <= 400; ++j) lowest = std::min(lowest, gap_at(j / 400.0));
        if (std::abs(lowest) < 1e-3 || std::abs(end) < 1e-3) ambiguous = true;
        at_sample = at_sample || end <= 0.0;
        in_between = in_between || (moving && start > 0.0 && lowest <= 0.0);
      };
      for (std::size_t b = 0; b < scans.beams(); ++b) {
        if (scans.occupied(at, b)) {
          judge(scans.point(at, b), scans.velocity(at, b), scans.reach(at, b), scans.moved(at)[b] != 0);
        }
      }
      for (std::size_t j = 0; j < scans.hidden_count(at); ++j) judge(scans.hidden(at)[j], Vec2::Zero(), 0.0, false);
      if (at_sample || in_between) expected = static_cast<long>(k);
      only_between = in_between && !at_sample;
    }
    if (ambiguous) continue;
    ++compared;
    collisions += expected >= 0;
    between += only_between;
    EXPECT_EQ(scored(scans, t).first_collision, expected) << "trial " << trial;
  }
  // The comparison means something: most trials decided, some collide, some only between.
  EXPECT_GT(compared, 700);
  EXPECT_GT(collisions, 60);
  EXPECT_GT(between, 3);
}

TEST(SweptCollision, ClosestApproachByHand) {
  // From (-1, 0.5) to (1, 0.5): passes 0.5 from the origin at its middle.
  EXPECT_DOUBLE_EQ(closest_approach({-1.0, 0.5}, {2.0, 0.0}), 0.5);
  // From (1, 1) to (2, 1): nearest at its start, sqrt(2).
  EXPECT_DOUBLE_EQ(closest_approach({1.0, 1.0}, {1.0, 0.0}), std::sqrt(2.0));
  // From (3, 4) to (0.6, 0.8): nearest at its end, 1.
  EXPECT_DOUBLE_EQ(closest_approach({3.0, 4.0}, {-2.4, -3.2}), 1.0);
  // No change: the distance itself.
  EXPECT_DOUBLE_EQ(closest_approach({0.0, -2.0}, Vec2::Zero()), 2.0);
}

TEST(SweptCollision, MovingGroupsAreBoundedByNeighbouringBeams) {
  // Two poles apart in bearing, each moving: two separate groups in L_0, their points all
  // gathered (a pole of r = 0.1 at 1.5 m spans about 31 beams of 1440: two groups of at
  // most 16 each).
  const PropagatedScans scans =
      propagated({{{{1.5, 0.0}, 0.1}, {0.0, 0.5}}, {{{0.0, 1.5}, 0.1}, {0.5, 0.0}}});
  MovingGroups groups;
  groups.gather(scans);
  EXPECT_GE(groups.groups(0), 4u);
  EXPECT_LE(groups.groups(0), 6u);
  // A step along y = 0.5 from x = 1 (t = 0.5) to x = 2 (t = 1) meets the first pole, centre
  // (1.5, 0.5 t): at t = 0.75 the robot is at (1.5, 0.5), the centre at (1.5, 0.375); at the
  // step's start the pole's near side, about (1.4, 0.25), is 0.46 m away. Along y = 1.2 the
  // pole (y <= 0.5 + 0.1 over the step) stays more than 0.6 m away.
  EXPECT_TRUE(groups.entered(scans.index_at(1.0), {{1.0, 0.5}, {2.0, 0.5}, 0.5, 1.0}, 0.3));
  EXPECT_FALSE(groups.entered(scans.index_at(1.0), {{1.0, 1.2}, {2.0, 1.2}, 0.5, 1.0}, 0.3));
}

TEST(SweptCollision, ClosestFractionByHand) {
  EXPECT_DOUBLE_EQ(closest_fraction({-1.0, 0.5}, {2.0, 0.0}), 0.5);   // the middle
  EXPECT_DOUBLE_EQ(closest_fraction({1.0, 1.0}, {1.0, 0.0}), 0.0);    // moving away: the start
  EXPECT_DOUBLE_EQ(closest_fraction({3.0, 4.0}, {-2.4, -3.2}), 1.0);  // still closing: the end
  EXPECT_DOUBLE_EQ(closest_fraction({0.0, -2.0}, Vec2::Zero()), 0.0);  // no change
}
