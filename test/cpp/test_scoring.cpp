// Trajectory scoring [paper: Pose-wise Scoring, eq. traj_cost; Experiment Five, eq.
// rel_vel_cost]. Defaults: w = 1, c_obs = 1, w2 = 5 1/m, r_infl = 0.3 m, r_max = 0.5 m.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "config_testing.hpp"
#include "gap_factories.hpp"
#include "dynamic_gap/errors.hpp"
#include "dynamic_gap/scan.hpp"
#include "dynamic_gap/scan_propagation.hpp"
#include "dynamic_gap/scoring.hpp"
#include "synthetic_scene.hpp"

using namespace dynamic_gap;
using dynamic_gap::testing::Disc;
using dynamic_gap::testing::Scene;
using dynamic_gap::testing::Segment;

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

/// Straight line from the origin with constant velocity v, poses every dt up to duration.
Trajectory straight(const Vec2& v, double dt = 0.5, double duration = 4.0) {
  Trajectory t;
  const int n = static_cast<int>(std::lround(duration / dt));
  for (int k = 0; k <= n; ++k) {
    TrajectoryPoint p;
    p.time = k * dt;
    p.position = v * p.time;
    p.velocity = v;
    p.heading = std::atan2(v.y(), v.x());
    t.points.push_back(p);
  }
  return t;
}


using dynamic_gap::testing::at_beam;
using dynamic_gap::testing::run_edges;

PropagatedScans static_scans(const Scene& scene, int beams = 1440) {
  const PolarScan scan(scene.full_scan(beams));
  return propagate_scan(scan, {}, ScanPropagationConfig{});
}
}  // namespace

TEST(ScoringConfig, InvalidFieldsNameFieldAndValue) {
  EXPECT_NO_THROW(ScoringConfig{}.validate());
  auto message = [](auto set) { return dynamic_gap::testing::validation_error_after<ScoringConfig>(set); };
  EXPECT_EQ(message([](auto& c) { c.terminal_weight = -1.0; }),
            "scoring.terminal_weight must be finite and >= 0 (got -1)");
  EXPECT_EQ(message([](auto& c) { c.inflated_radius = 0.0; }),
            "scoring.inflated_radius must be finite and > 0 (got 0)");
  EXPECT_EQ(message([](auto& c) { c.max_distance = 0.3; }),
            "scoring.max_distance must be finite and > scoring.inflated_radius (got 0.3)");
  EXPECT_EQ(message([](auto& c) { c.social_weight = kInf; }),
            "scoring.social_weight must be finite and >= 0 (got inf)");
  EXPECT_EQ(message([](auto& c) { c.social_radius = -2.0; }),
            "scoring.social_radius must be finite and > 0 (got -2)");
}

TEST(Scoring, ObstacleCostAtHandValues) {
  const ScoringConfig c;
  EXPECT_EQ(obstacle_cost(0.3, c), kInf);   // d = r_infl
  EXPECT_EQ(obstacle_cost(0.1, c), kInf);
  EXPECT_NEAR(obstacle_cost(0.4, c), std::exp(-0.5), 1e-12);   // r_infl + 0.1: e^{-5*0.1}
  EXPECT_NEAR(obstacle_cost(0.4, c), 0.6065306597, 1e-9);
  EXPECT_NEAR(obstacle_cost(0.45, c), 0.4723665527, 1e-9);     // e^{-0.75}
  EXPECT_NEAR(obstacle_cost(0.300001, c), 1.0, 1e-4);          // c_obs just outside r_infl
  EXPECT_EQ(obstacle_cost(0.5, c), 0.0);                        // d = r_max
  EXPECT_EQ(obstacle_cost(2.0, c), 0.0);
  EXPECT_EQ(obstacle_cost(kInf, c), 0.0);
  ScoringConfig c2;
  c2.obstacle_weight = 2.0;
  c2.obstacle_decay = 1.0;
  EXPECT_NEAR(obstacle_cost(0.4, c2), 2.0 * std::exp(-0.1), 1e-12);
}

TEST(Scoring, ScanDistanceVisitsOnlyNearBeamsButFindsTheNearestPoint) {
  // Wall y = 0.4: the nearest point to (x, 0) is (x, 0.4), up to the beam spacing.
  const PropagatedScans s = static_scans(Scene{{}, {{{-5.0, 0.4}, {5.0, 0.4}}}});
  EXPECT_NEAR(scan_distance(s, 0, {0.5, 0.0}, 0.5), 0.4, 1e-4);
  EXPECT_NEAR(scan_distance(s, 0, {-0.9, 0.1}, 0.5), 0.3, 1e-4);
  EXPECT_EQ(scan_distance(s, 0, {0.5, -0.2}, 0.5), kInf);  // 0.6 m > cutoff
  // Far from the origin (only a window of beams is visited): wall x = 3, pose (2.6, 0).
  const PropagatedScans w = static_scans(Scene{{}, {{{3.0, -2.0}, {3.0, 2.0}}}});
  EXPECT_NEAR(scan_distance(w, 0, {2.6, 0.0}, 0.5), 0.4, 1e-3);
  EXPECT_NEAR(scan_distance(w, 0, {2.6, 0.5}, 0.5), 0.4, 1e-3);
}

TEST(Scoring, ScanDistanceEqualsBruteForceOnFullAndPartialScans) {
  // Seeded property: the beam window never misses the nearest point within the cutoff, also
  // on a partial scan for poses just clockwise of angle_min (index wrap at a full turn).
  const Scene scene{{{{1.0, -1.0}, 0.3}, {{-0.5, 0.8}, 0.2}, {{0.2, -1.1}, 0.1}},
                    {{{-3.0, 1.5}, {3.0, 1.5}}, {{-2.0, -2.0}, {-2.0, 2.0}}}};
  const PropagatedScans full = static_scans(scene, 512);
  const PolarScan partial_scan(scene.scan(181, -kPi / 2, kPi / 180));
  const PropagatedScans partial = propagate_scan(partial_scan, {}, ScanPropagationConfig{});
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-2.5, 2.5);
  for (const PropagatedScans* s : {&full, &partial}) {
    for (int trial = 0; trial < 2000; ++trial) {
      const Vec2 p(u(rng), u(rng));
      double brute = kInf;
      for (std::size_t b = 0; b < s->beams(); ++b) {
        if (!s->occupied(0, b)) continue;
        const double d = (s->point(0, b) - p).norm();
        if (d < 0.5 && d < brute) brute = d;
      }
      ASSERT_EQ(scan_distance(*s, 0, p, 0.5), brute) << p.transpose();
    }
  }
}

TEST(Scoring, StraightTrajectoryPastWallAtKnownDistance) {
  // Wall y = 0.4 beside a straight run along x at 0.25 m/s, 4 s, poses every 0.5 s:
  // d = 0.4 at every pose -> C = e^{-0.5}; p[N] = (1, 0), p* = (3, 0) -> terminal = 2.
  const PropagatedScans s = static_scans(Scene{{}, {{{-5.0, 0.4}, {5.0, 0.4}}}});
  TrajectoryScorer scorer;
  scorer.prepare(s, {3.0, 0.0});
  const TrajectoryCost c = scorer.score(straight({0.25, 0.0}));
  EXPECT_NEAR(c.terminal, 2.0, 1e-12);
  EXPECT_NEAR(c.obstacle, std::exp(-0.5), 1e-3);
  EXPECT_EQ(c.social, 0.0);
  EXPECT_NEAR(c.total, 2.0 + std::exp(-0.5), 1e-3);
  EXPECT_EQ(c.first_collision, -1);
  EXPECT_NEAR(c.min_distance, 0.4, 1e-3);
  EXPECT_TRUE(c.safe());

  // Wall at 0.7 m: d >= r_max everywhere, only the terminal term.
  const PropagatedScans far = static_scans(Scene{{}, {{{-5.0, 0.7}, {5.0, 0.7}}}});
  scorer.prepare(far, {3.0, 0.0});
  EXPECT_NEAR(scorer.score(straight({0.25, 0.0})).total, 2.0, 1e-12);

  // Terminal weight w = 0.5 halves the terminal term.
  ScoringConfig half;
  half.terminal_weight = 0.5;
  TrajectoryScorer h(half);
  h.prepare(s, {3.0, 0.0});
  EXPECT_NEAR(h.score(straight({0.25, 0.0})).total, 1.0 + std::exp(-0.5), 1e-3);
}

TEST(Scoring, PosesAreAveragedNotSummed) {
  // Wall y = 0.4 only for x in [0.5, 5]: poses x = 0.125 k, k = 1..8. Poses with x >= 0.5
  // (k = 4..8) are 0.4 m away; k = 3 (x = 0.375) is sqrt(0.125^2 + 0.4^2) = 0.41907 m from
  // the wall's end; k = 1, 2 are farther than r_max (0.5728, 0.4802 -> k = 2 counts).
  const PropagatedScans s = static_scans(Scene{{}, {{{0.5, 0.4}, {5.0, 0.4}}}}, 2880);
  TrajectoryScorer scorer;
  scorer.prepare(s, {1.0, 0.0});
  const TrajectoryCost c = scorer.score(straight({0.25, 0.0}));
  const double d2 = std::hypot(0.25, 0.4), d3 = std::hypot(0.125, 0.4);
  const double expected = (std::exp(-5 * (d2 - 0.3)) + std::exp(-5 * (d3 - 0.3)) + 5 * std::exp(-0.5)) / 8;
  EXPECT_NEAR(c.obstacle, expected, 2e-3);
  EXPECT_NEAR(c.terminal, 0.0, 1e-12);
}

TEST(Scoring, FirstCollidingPoseAndInfiniteCost) {
  // Wall y = 0.25 from x = 0.6: pose k = 4 (0.5, 0) is sqrt(0.1^2 + 0.25^2) = 0.269 m from
  // its end (<= r_infl); k = 3 (0.375, 0) is 0.336 m away.
  const PropagatedScans s = static_scans(Scene{{}, {{{0.6, 0.25}, {5.0, 0.25}}}});
  TrajectoryScorer scorer;
  scorer.prepare(s, {3.0, 0.0});
  const TrajectoryCost c = scorer.score(straight({0.25, 0.0}));
  EXPECT_EQ(c.first_collision, 4);
  EXPECT_EQ(c.obstacle, kInf);
  EXPECT_EQ(c.total, kInf);
  EXPECT_FALSE(c.safe());
}

TEST(Scoring, RobotStartPoseIsNotScored) {
  // An obstacle 0.2 m from the robot's current position but behind it: p[0] is excluded
  // from the sum (k = 1..N), so driving away is not a collision.
  const PropagatedScans s = static_scans(Scene{{{{-0.45, 0.0}, 0.25}}, {}});
  TrajectoryScorer scorer;
  scorer.prepare(s, {2.0, 0.0});
  const TrajectoryCost c = scorer.score(straight({0.5, 0.0}));
  EXPECT_EQ(c.first_collision, -1);
  EXPECT_TRUE(std::isfinite(c.total));
}

TEST(Scoring, MovingObstacleIsScoredAtItsFuturePosition) {
  // Disc r = 0.2 at (1, 1.2) moving (0, -0.4): centre (1, 1.2 - 0.4 t). Robot along x at
  // 0.25 m/s. Pose k = 5 (t = 2.5, (0.625, 0)): centre (1, 0.2) at 0.425 m -> surface 0.225 m
  // (collision); pose k = 4 (t = 2, (0.5, 0)): centre (1, 0.4) at 0.640 m -> 0.440 m.
  const Disc disc{{1.0, 1.2}, 0.2};
  const Vec2 v(0.0, -0.4);
  const PolarScan scan(Scene{{disc}, {}}.full_scan(1440));
  TrajectoryScorer scorer;
  const PropagatedScans moving = propagate_scan(scan, run_edges(scan, v), {});
  scorer.prepare(moving, {3.0, 0.0});
  const TrajectoryCost c = scorer.score(straight({0.25, 0.0}));
  EXPECT_EQ(c.first_collision, 5);
  // Seen as static, the same disc is >= 1.0 m from every pose: no obstacle cost.
  const PropagatedScans still = propagate_scan(scan, run_edges(scan, Vec2::Zero()), {});
  scorer.prepare(still, {3.0, 0.0});
  const TrajectoryCost c0 = scorer.score(straight({0.25, 0.0}));
  EXPECT_EQ(c0.first_collision, -1);
  EXPECT_EQ(c0.obstacle, 0.0);
}

TEST(Scoring, BestIsLowestFiniteTotal) {
  std::vector<TrajectoryCost> costs(3);
  costs[0].total = kInf;
  costs[1].total = 2.0;
  costs[2].total = 1.5;
  EXPECT_EQ(TrajectoryScorer::best(costs), 2);
  costs[2].total = kInf;
  EXPECT_EQ(TrajectoryScorer::best(costs), 1);
  costs[1].total = kInf;
  EXPECT_EQ(TrajectoryScorer::best(costs), -1);
  EXPECT_EQ(TrajectoryScorer::best({}), -1);
}

TEST(Scoring, ScoreBeforePrepareThrows) {
  TrajectoryScorer scorer;
  EXPECT_THROW(scorer.score(straight({0.25, 0.0})), InvalidInput);
}

TEST(Scoring, ScorersAreSmallObjectsWithNames) {
  PoseWiseScorer p;
  SocialScorer s;
  EXPECT_EQ(p.name(), "pose_wise");
  EXPECT_EQ(s.name(), "social");
  // A scorer used on its own adds only its own terms.
  const PropagatedScans sc = static_scans(Scene{{}, {{{-5.0, 0.4}, {5.0, 0.4}}}});
  p.prepare(ScoringContext{&sc, {3.0, 0.0}});
  TrajectoryCost c;
  p.score(straight({0.25, 0.0}), c);
  EXPECT_NEAR(c.terminal, 2.0, 1e-12);
  EXPECT_EQ(c.total, 0.0);  // the composer sums
}

TEST(SocialCost, RelativeVelocityCostByHand) {
  // Robot at 0 moving (1, 0); human 2 m ahead.
  // Same velocity: V_rel = 0 -> (0 + 1) / 2 = 0.5 (only the speed term).
  EXPECT_NEAR(relative_velocity_cost({0, 0}, {1, 0}, {2, 0}, {1, 0}), 0.5, 1e-12);
  // Head-on: V_rel = (2, 0), V_rel . P_rP_h = 4 -> (4 + 1) / 2 = 2.5.
  EXPECT_NEAR(relative_velocity_cost({0, 0}, {1, 0}, {2, 0}, {-1, 0}), 2.5, 1e-12);
  // Moving away from a human behind: the max(., 0) keeps the approach term at 0.
  EXPECT_NEAR(relative_velocity_cost({0, 0}, {1, 0}, {-2, 0}, {-1, 0}), 0.5, 1e-12);
  // Standing robot, human approaching: V_rel = (1, 0) . (2, 0) = 2 -> (2 + 0) / 2 = 1.
  EXPECT_NEAR(relative_velocity_cost({0, 0}, {0, 0}, {2, 0}, {-1, 0}), 1.0, 1e-12);
  EXPECT_EQ(relative_velocity_cost({1, 1}, {1, 0}, {1, 1}, {0, 0}), 0.0);  // coincident
}

TEST(SocialCost, OffByDefault) {
  const Disc disc{{0.0, 0.8}, 0.2};
  const Vec2 v(0.5, 0.0);
  const PolarScan scan(Scene{{disc}, {}}.full_scan(1440));
  const PropagatedScans s = propagate_scan(scan, run_edges(scan, v), {});
  TrajectoryScorer scorer;
  scorer.prepare(s, {2.5, 0.0});
  EXPECT_EQ(scorer.score(straight({-0.5, 0.0}, 0.5, 5.0)).social, 0.0);
}

TEST(SocialCost, MovingBesideAnAgentCostsOnlyTheSpeedTerm) {
  // Agent: disc r = 0.2 at (0, 0.8) moving (0.5, 0); its nearest point is (0.5 t, 0.6) (in
  // beam 1080, bearing pi/2, at t = 0). A robot moving with it at (0.5 t, 0) keeps 0.6 m:
  // V_rel = 0 at every pose, so the approach term is 0 and the cost is ||V_r|| / 0.6 =
  // 0.8333 at every pose (up to the beam spacing on the disc: 1e-3 here).
  const Disc disc{{0.0, 0.8}, 0.2};
  const Vec2 v(0.5, 0.0);
  const PolarScan scan(Scene{{disc}, {}}.full_scan(1440));
  const PropagatedScans s = propagate_scan(scan, run_edges(scan, v), {});
  ScoringConfig c;
  c.social_weight = 2.0;
  TrajectoryScorer scorer(c);
  scorer.prepare(s, {2.5, 0.0});
  const TrajectoryCost with = scorer.score(straight({0.5, 0.0}, 0.5, 5.0));
  EXPECT_NEAR(with.social, 2.0 * 0.5 / 0.6, 1e-3);
  EXPECT_NEAR(with.total, with.terminal + with.obstacle + with.social, 1e-12);
  SocialScorer alone(c);
  alone.prepare(ScoringContext{&s, {2.5, 0.0}});
  TrajectoryPoint pose;
  pose.time = 2.0;
  pose.position = {1.0, 0.0};
  pose.velocity = v;
  EXPECT_NEAR(alone.pose_cost(pose), 0.5 / 0.6, 1e-4);
  // Far from every agent (beyond social_radius 1 m): nothing.
  const PolarScan far(Scene{{{{0.0, 3.0}, 0.2}}, {}}.full_scan(1440));
  const PropagatedScans s3 = propagate_scan(far, run_edges(far, {-0.5, 0.0}), {});
  scorer.prepare(s3, {2.5, 0.0});
  EXPECT_EQ(scorer.score(straight({0.5, 0.0}, 0.5, 5.0)).social, 0.0);
}

TEST(SocialCost, HeadOnCostsMoreThanFollowing) {
  // Agent: disc r = 0.2 at (1.2, 0), front point (1, 0) on beam 720 (bearing 0). Robot
  // moves (0.5, 0); one pose, at t = 0.5 s, (0.25, 0).
  //  Following (agent (0.5, 0)): front at (1.25, 0), d = 1.0, V_rel = 0 -> 0.5 / 1.0 = 0.5.
  //  Head-on (agent (-0.5, 0)): front at (0.75, 0), d = 0.5, V_rel = (1, 0):
  //    (max((1, 0) . (0.5, 0), 0) + 0.5) / 0.5 = (0.5 + 0.5) / 0.5 = 2.0.
  // Every other surface point q at distance D >= d scores cos(angle) + 0.5 / D <= these.
  ScoringConfig c;
  c.social_weight = 3.0;
  c.social_radius = 1.5;
  auto social = [&](const Vec2& agent_velocity) {
    const PolarScan scan(Scene{{{{1.2, 0.0}, 0.2}}, {}}.full_scan(1440));
    const PropagatedScans s = propagate_scan(scan, run_edges(scan, agent_velocity), {});
    TrajectoryScorer scorer(c);
    scorer.prepare(s, {2.0, 0.0});
    return scorer.score(straight({0.5, 0.0}, 0.5, 0.5)).social;
  };
  const double following = social({0.5, 0.0}), head_on = social({-0.5, 0.0});
  EXPECT_NEAR(following, 3.0 * 0.5, 1e-6);
  EXPECT_NEAR(head_on, 3.0 * 2.0, 1e-6);
  EXPECT_GT(head_on, following);
}

TEST(SocialCost, StaticObstaclesAreNotAgents) {
  const PropagatedScans s = static_scans(Scene{{}, {{{-5.0, 0.6}, {5.0, 0.6}}}});
  ScoringConfig c;
  c.social_weight = 1.0;
  TrajectoryScorer scorer(c);
  scorer.prepare(s, {2.0, 0.0});
  EXPECT_EQ(scorer.score(straight({0.5, 0.0})).social, 0.0);
}
