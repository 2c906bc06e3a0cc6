// Gap tube feasibility [paper: Pursuit Guidance Analysis] on tubes from propagate_gaps, with
// hand-derived intercept times and lifespans (see test_propagation.cpp for the scenes).
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "gap_factories.hpp"
#include "robot_limits.hpp"
#include "dynamic_gap/errors.hpp"
#include "dynamic_gap/feasibility.hpp"
#include "dynamic_gap/propagation.hpp"
#include "dynamic_gap/rollout.hpp"

using namespace dynamic_gap;
using dynamic_gap::testing::accelerating_robot;

namespace {
const Vec2 kStill = Vec2::Zero();
GapPoint pt(const Vec2& p, const Vec2& v, long track = -1, long ungap = -1) {
  return dynamic_gap::testing::gap_point_at(p, v, track, ungap);
}
Gap gap(const GapPoint& right, const GapPoint& left) {
  return dynamic_gap::testing::make_gap(right, left, GapKind::Swept);
}
GapTube tube_of(const Gap& g, double lifespan, bool available = true) {
  GapTube t;
  t.segments.push_back({g, 0.0, lifespan, available});
  return t;
}
PropagationConfig fine() {
  PropagationConfig c;
  c.event_tolerance = 1e-7;
  return c;
}
bool has(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }
}  // namespace

TEST(FeasibilityConfig, InvalidMarginNamesFieldAndValue) {
  EXPECT_NO_THROW(FeasibilityConfig{}.validate());
  FeasibilityConfig c;
  c.lifespan_margin = -0.5;
  FeasibilityConfig negative_static;
  negative_static.static_speed = -0.1;
  EXPECT_THROW(negative_static.validate(), InvalidConfig);
  try {
    c.validate();
    FAIL();
  } catch (const InvalidConfig& e) {
    EXPECT_STREQ(e.what(), "feasibility.lifespan_margin must be finite and >= 0 (got -0.5)");
  }
  const GapTube t = tube_of(gap(pt(polar_point(2, -0.3), kStill), pt(polar_point(2, 0.3), kStill)), 5.0);
  EXPECT_THROW(evaluate_tube(t, 0.5, std::nullopt, c), InvalidConfig);
  EXPECT_THROW(evaluate_tube(t, 0.0), InvalidInput);
}

TEST(Feasibility, StaticGapInFrontIsFeasible) {
  // Goal at the middle of the chord, (2 cos 0.3, 0): t = 2 cos(0.3) / 0.5 = 3.8213 s < 5 s.
  const std::vector<Gap> g = {gap(pt(polar_point(2, -0.3), kStill), pt(polar_point(2, 0.3), kStill))};
  const std::vector<GapTube> tubes = propagate_gaps(g, true);
  const FeasibilityResult r = evaluate_tube(tubes[0], 0.5);
  ASSERT_TRUE(r.feasible) << r.reason;
  EXPECT_EQ(r.failure, Infeasibility::None);
  EXPECT_TRUE(r.reason.empty());
  EXPECT_EQ(r.segment, 0);
  EXPECT_EQ(r.start_time, 0.0);
  EXPECT_NEAR(r.interception.heading, 0.0, 1e-12);
  EXPECT_NEAR(r.interception.time, 2 * std::cos(0.3) / 0.5, 1e-12);
  EXPECT_NEAR(r.arrival_time(), 3.8213, 1e-4);
  EXPECT_NEAR((r.goal.position - Vec2(2 * std::cos(0.3), 0.0)).norm(), 0.0, 1e-12);
}

TEST(Feasibility, GapClosingBeforeTheRobotArrivesIsInfeasible) {
  // The crossing pair of test_propagation: closes at t_c = 4 sin(0.3) = 1.182 s; its goal
  // (2 cos 0.3, 0) is static, so PN needs 3.82 s at 0.5 m/s.
  const std::vector<Gap> g = {gap(pt(polar_point(2, -0.3), {0.0, 0.5}), pt(polar_point(2, 0.3), {0.0, -0.5}))};
  const std::vector<GapTube> tubes = propagate_gaps(g, false, fine());
  ASSERT_EQ(tubes[0].segments.size(), 2u);
  const FeasibilityResult r = evaluate_tube(tubes[0], 0.5);
  EXPECT_FALSE(r.feasible);
  EXPECT_EQ(r.failure, Infeasibility::ClosesFirst);
  EXPECT_STREQ(to_string(r.failure), "closes_first");
  EXPECT_EQ(r.segment, 0);
  EXPECT_TRUE(has(r.reason, "closes at t=1.18")) << r.reason;
  EXPECT_TRUE(has(r.reason, "intercepts its goal at t=3.82")) << r.reason;
  // A robot fast enough gets through first: 2 cos(0.3) / 2 = 0.955 s < 1.182 s.
  EXPECT_TRUE(evaluate_tube(tubes[0], 2.0).feasible);
  // ... unless the margin asks for more than the 0.227 s to spare.
  FeasibilityConfig c;
  c.lifespan_margin = 0.3;
  EXPECT_EQ(evaluate_tube(tubes[0], 2.0, std::nullopt, c).failure, Infeasibility::ClosesFirst);
}

TEST(Feasibility, GapRecedingTooFastIsInfeasible) {
  const Vec2 v(1.0, 0.0);  // the whole gap moves away at 1 m/s, the robot drives 0.5 m/s
  const std::vector<Gap> g = {gap(pt(polar_point(2, -0.3), v), pt(polar_point(2, 0.3), v))};
  const std::vector<GapTube> tubes = propagate_gaps(g, true);
  ASSERT_EQ(tubes[0].segments.size(), 1u);  // it keeps its shape: one segment
  const FeasibilityResult r = evaluate_tube(tubes[0], 0.5);
  EXPECT_FALSE(r.feasible);
  EXPECT_EQ(r.failure, Infeasibility::Kinematic);
  EXPECT_TRUE(has(r.reason, "recedes")) << r.reason;
}

TEST(Feasibility, ClosedThenReopenedGapIsReachedAfterWaiting) {
  // The passing agents of test_propagation: A is open until 5/3 s and reopens at 7/3 s between
  // agent 2's top (3, 1.7 - 0.75 t) and agent 1's bottom (2, -1.2 + 0.5 t).
  const Vec2 v1(0.0, 0.5), v2(0.0, -0.75);
  const std::vector<Gap> g = {
      gap(pt(polar_point(4.0, -1.5), kStill, 0), pt({2.0, -1.2}, v1, 1, 0)),
      gap(pt({2.0, -0.8}, v1, 2, 0), pt({3.0, 1.3}, v2, 3, 1)),
      gap(pt({3.0, 1.7}, v2, 4, 1), pt(polar_point(4.0, 1.5), kStill, 5))};
  const std::vector<GapTube> tubes = propagate_gaps(g, false, fine());
  const GapTube& a = tubes[1];
  ASSERT_EQ(a.segments.size(), 4u);
  FeasibilityConfig strict;
  strict.reject_beyond_horizon = true;  // the reopened segment's end (5 s) counts (default)
  // At 1 m/s segment 0 fails: goal (2.5, 0.25) moving (0, -0.125) needs ~2.5 s > 5/3 s, so
  // the robot flies that PN heading for 5/3 s, holds while A is closed, and at 7/3 s aims from
  // there at the reopened goal: the middle of (3, -0.05) and (2, -1/30), moving (0, -0.125).
  const Interception first = parallel_navigation({2.5, 0.25}, {0.0, -0.125}, 1.0);
  ASSERT_TRUE(first.feasible);
  EXPECT_GT(first.time, 5.0 / 3);
  const Vec2 held = polar_point(5.0 / 3, first.heading);
  const Vec2 goal(2.5, 0.5 * (-0.05 - 1.0 / 30));
  const Interception expected = parallel_navigation(goal - held, {0.0, -0.125}, 1.0);
  ASSERT_TRUE(expected.feasible);
  const FeasibilityResult r = evaluate_tube(a, 1.0, std::nullopt, strict);
  ASSERT_TRUE(r.feasible) << r.reason;
  EXPECT_EQ(r.segment, 3);
  EXPECT_NEAR(r.start_time, 7.0 / 3, 1e-6);
  EXPECT_NEAR((r.start_position - held).norm(), 0.0, 1e-6);
  EXPECT_NEAR((r.goal.position - goal).norm(), 0.0, 1e-6);
  EXPECT_NEAR(r.interception.time, expected.time, 1e-5);
  EXPECT_NEAR(r.interception.heading, expected.heading, 1e-5);
  EXPECT_NEAR((r.interception.point - (goal + Vec2(0.0, -0.125) * expected.time)).norm(), 0.0, 1e-5);
  EXPECT_LE(r.arrival_time(), 5.0);
  // At 0.4 m/s: held at 0.67 m, the reopened goal ~1.8 m away needs more than the 2.67 s left.
  const FeasibilityResult slow = evaluate_tube(a, 0.4, std::nullopt, strict);
  EXPECT_FALSE(slow.feasible);
  EXPECT_EQ(slow.failure, Infeasibility::ClosesFirst);
  EXPECT_EQ(slow.segment, 0);
  EXPECT_TRUE(has(slow.reason, "and 1 later available segment")) << slow.reason;
  // Without the strict horizon the reopened segment is the last one and open-ended.
  FeasibilityConfig open;
  open.reject_beyond_horizon = false;
  EXPECT_TRUE(evaluate_tube(a, 0.4, std::nullopt, open).feasible);
}

TEST(Feasibility, InterceptBeyondTheHorizonIsRejected) {
  // Issue 11: the last segment accepted any intercept time. A gap 2 cos(0.3) = 1.911 m ahead
  // receding at 0.99 m/s from a 1 m/s robot: PN closes at 0.01 m/s, t = 191 s >> T = 5 s.
  const Vec2 v(0.99, 0.0);
  const std::vector<GapTube> receding =
      propagate_gaps({gap(pt(polar_point(2, -0.3), v), pt(polar_point(2, 0.3), v))}, true);
  ASSERT_EQ(receding[0].segments.size(), 1u);
  FeasibilityConfig strict;  // reject_beyond_horizon is off by default: see its comment
  strict.reject_beyond_horizon = true;
  const FeasibilityResult r = evaluate_tube(receding[0], 1.0, std::nullopt, strict);
  EXPECT_FALSE(r.feasible) << "intercept at t=" << r.arrival_time() << " s accepted";
  EXPECT_NEAR(r.interception.time, 2 * std::cos(0.3) / 0.01, 1e-6);
  EXPECT_EQ(r.failure, Infeasibility::ClosesFirst);
  EXPECT_TRUE(has(r.reason, "reaches the horizon")) << r.reason;
  // A static goal 3 m ahead: 7.5 s at 0.4 m/s, also beyond the horizon, but a static gap
  // outlives the horizon (feasibility.static_speed): still feasible, also for the kinematic
  // check, which the robot cannot pass within 5 s either. With static_speed = 0 it is not.
  const Gap g = gap(pt(polar_point(3 / std::cos(0.3), -0.3), kStill), pt(polar_point(3 / std::cos(0.3), 0.3), kStill));
  const std::vector<GapTube> far = propagate_gaps({g}, false);
  EXPECT_TRUE(evaluate_tube(far[0], 0.4, std::nullopt, strict).feasible);
  RolloutConfig turtlebot;  // 0.4 m/s, 1 m/s^2
  const FeasibilityResult k = evaluate_tube(far[0], turtlebot, StartMotion{}, std::nullopt, strict);
  EXPECT_TRUE(k.feasible) << k.reason;
  EXPECT_FALSE(k.reach_time.has_value());
  FeasibilityConfig literal = strict;
  literal.static_speed = 0.0;
  const FeasibilityResult s = evaluate_tube(far[0], 0.4, std::nullopt, literal);
  EXPECT_EQ(s.failure, Infeasibility::ClosesFirst);
  EXPECT_NEAR(s.interception.time, 7.5, 1e-12);
  EXPECT_FALSE(evaluate_tube(far[0], turtlebot, StartMotion{}, std::nullopt, literal).feasible);
  // Points just at static_speed are moving: the 0.99 m/s gap with static_speed = 1 is static.
  FeasibilityConfig fast = strict;
  fast.static_speed = 1.0;
  EXPECT_TRUE(evaluate_tube(receding[0], 1.0, std::nullopt, fast).feasible);
  // The reading before issue 11 is still available.
  FeasibilityConfig open;
  open.reject_beyond_horizon = false;
  EXPECT_TRUE(evaluate_tube(receding[0], 1.0, std::nullopt, open).feasible);
  EXPECT_TRUE(evaluate_tube(far[0], 0.4, std::nullopt, open).feasible);
}

TEST(Feasibility, DefaultMarginCoversTheControlLatency) {
  // The crossing pair closes at t_c = 2 sin(0.3) / 0.5 = 1.182 s; a robot whose PN intercept
  // comes 0.1 s before that has less time to spare than one control period plus the scan
  // latency (0.2 s): issue 11 measured feasibility.lifespan_margin = 0.
  const double tc = 2 * std::sin(0.3) / 0.5;
  const std::vector<Gap> g = {gap(pt(polar_point(2, -0.3), {0.0, 0.5}), pt(polar_point(2, 0.3), {0.0, -0.5}))};
  const std::vector<GapTube> tubes = propagate_gaps(g, false, fine());
  const double speed = 2 * std::cos(0.3) / (tc - 0.1);
  EXPECT_GE(FeasibilityConfig{}.lifespan_margin, 0.2);
  const FeasibilityResult r = evaluate_tube(tubes[0], speed);
  EXPECT_EQ(r.failure, Infeasibility::ClosesFirst) << "intercept at " << r.arrival_time() << " s, closes at " << tc;
  FeasibilityConfig none;
  none.lifespan_margin = 0.0;
  EXPECT_TRUE(evaluate_tube(tubes[0], speed, std::nullopt, none).feasible);
}


TEST(FeasibilityKinematic, AccelerationFromRestMissesAGapThatFullSpeedMakes) {
  // The crossing pair (closes at 1.182 s, static goal 1.911 m ahead) for a 2 m/s robot: PN at
  // full speed from t = 0 intercepts at 0.955 s, within the margin. From rest at 1 m/s^2 the
  // robot needs sqrt(2 * 1.911 / 1) = 1.955 s (still below 2 m/s then): too late.
  const std::vector<Gap> g = {gap(pt(polar_point(2, -0.3), {0.0, 0.5}), pt(polar_point(2, 0.3), {0.0, -0.5}))};
  const std::vector<GapTube> tubes = propagate_gaps(g, false, fine());
  EXPECT_TRUE(evaluate_tube(tubes[0], 2.0).feasible);  // PN alone: full speed from rest
  const RolloutConfig robot = accelerating_robot(RobotModel::Holonomic, 2.0);
  const FeasibilityResult rest = evaluate_tube(tubes[0], robot, StartMotion{}, std::nullopt);
  EXPECT_FALSE(rest.feasible);
  EXPECT_EQ(rest.failure, Infeasibility::Unreachable);
  EXPECT_STREQ(to_string(rest.failure), "unreachable");
  EXPECT_TRUE(has(rest.reason, "present speed 0 m/s")) << rest.reason;
  // Already at 2 m/s toward it: it arrives when PN says, 2 cos(0.3) / 2 = 0.955 s.
  const FeasibilityResult moving = evaluate_tube(tubes[0], robot, StartMotion{{2.0, 0.0}, 0.0}, std::nullopt);
  ASSERT_TRUE(moving.feasible) << moving.reason;
  ASSERT_TRUE(moving.reach_time.has_value());
  EXPECT_NEAR(*moving.reach_time, std::cos(0.3), 1e-6);
}

TEST(FeasibilityKinematic, DifferentialDriveFacingAwayCannotTurnInTime) {
  // A gap behind-left (centre bearing 2.6 rad, 1.529 m away) whose points meet at its centre
  // at t = 2.5 s. Holonomic PN: 1.529 s; holonomic from rest at 1 m/s^2 (1 m/s top speed):
  // 1 s to reach 1 m/s over 0.5 m, then 1.029 m: 2.029 s <= 2.5 - 0.2. A unicycle facing +x
  // makes no forward progress until it has turned 2.6 - pi/2 = 1.03 rad (>= 1.03 s at
  // 1 rad/s) and then drives 1.529 m (>= 1.529 s): >= 2.56 s > 2.3 s.
  const Vec2 pr = polar_point(1.6, 2.6 - 0.3), pl = polar_point(1.6, 2.6 + 0.3);
  const Vec2 centre = 0.5 * (pr + pl);
  const std::vector<Gap> g = {gap(pt(pr, (centre - pr) / 2.5), pt(pl, (centre - pl) / 2.5))};
  const std::vector<GapTube> tubes = propagate_gaps(g, true, fine());
  ASSERT_GE(tubes[0].segments.size(), 1u);
  EXPECT_NEAR(tubes[0].segments[0].lifespan, 2.5, 1e-3);
  EXPECT_TRUE(evaluate_tube(tubes[0], 1.0).feasible);  // PN alone judges both robots alike
  const FeasibilityResult holo =
      evaluate_tube(tubes[0], accelerating_robot(RobotModel::Holonomic, 1.0), StartMotion{}, std::nullopt);
  ASSERT_TRUE(holo.feasible) << holo.reason;
  EXPECT_NEAR(*holo.reach_time, 1.0 + (centre.norm() - 0.5), 1e-6);
  const FeasibilityResult diff =
      evaluate_tube(tubes[0], accelerating_robot(RobotModel::DifferentialDrive, 1.0), StartMotion{}, std::nullopt);
  EXPECT_FALSE(diff.feasible);
  EXPECT_EQ(diff.failure, Infeasibility::Unreachable);
  EXPECT_TRUE(has(diff.reason, "turning at most 1 rad/s")) << diff.reason;
}

TEST(FeasibilityKinematic, StaticGapWithinReachStaysFeasible) {
  // Static gaps live until the horizon: a goal 1.911 m ahead, 1 m/s, from rest: 2.411 s.
  const std::vector<Gap> g = {gap(pt(polar_point(2, -0.3), kStill), pt(polar_point(2, 0.3), kStill))};
  const std::vector<GapTube> tubes = propagate_gaps(g, true);
  for (RobotModel m : {RobotModel::Holonomic, RobotModel::DifferentialDrive}) {
    const FeasibilityResult r = evaluate_tube(tubes[0], accelerating_robot(m, 1.0), StartMotion{}, std::nullopt);
    ASSERT_TRUE(r.feasible) << r.reason;
    EXPECT_NEAR(*r.reach_time, 1.0 + (2 * std::cos(0.3) - 0.5), 1e-6);
  }
}

TEST(FeasibilityKinematic, ArrivesByNeedsTheGoalMetInTime) {
  RolloutConfig c = accelerating_robot(RobotModel::Holonomic, 1.0);
  // To rest 2 m ahead from rest: 1 s up to 1 m/s (0.5 m), 1 m at 1 m/s, 1 s braking (0.5 m).
  const Trajectory near = rollout_to_rest({2.0, 0.0}, c, StartMotion{});
  ASSERT_TRUE(near.arrival_time.has_value());
  EXPECT_NEAR(*near.arrival_time, 3.0, 0.1);
  EXPECT_TRUE(arrives_by(near, 5.0));
  EXPECT_FALSE(arrives_by(near, 2.5));
  // 4.9 m: 5.9 s > 5 s although the first-order robot gets there at 4.9 s.
  EXPECT_TRUE(arrives_by(rollout_to_rest({4.9, 0.0}, c), 5.0));
  EXPECT_FALSE(arrives_by(rollout_to_rest({4.9, 0.0}, c, StartMotion{}), 5.0));
  EXPECT_FALSE(arrives_by(idle_trajectory(c), 5.0));  // no goal
}

TEST(Feasibility, TruncatedTubeRejectsLateIntercept) {
  // Earlier-version mode: the crossing gap's only segment ends at its first change, 1.18 s,
  // which is a real end even though it is the last segment.
  const std::vector<Gap> g = {gap(pt(polar_point(2, -0.3), {0.0, 0.5}), pt(polar_point(2, 0.3), {0.0, -0.5}))};
  PropagationConfig c = fine();
  c.truncate_at_first_change = true;
  const std::vector<GapTube> tubes = propagate_gaps(g, false, c);
  ASSERT_TRUE(tubes[0].truncated);
  const FeasibilityResult r = evaluate_tube(tubes[0], 0.5);
  EXPECT_EQ(r.failure, Infeasibility::ClosesFirst);
  EXPECT_TRUE(has(r.reason, "changes at t=1.18")) << r.reason;
}

TEST(Feasibility, ClosedTubeAndNonConvexGap) {
  const Gap g = gap(pt(polar_point(2, -0.3), kStill), pt(polar_point(2, 0.3), kStill));
  const FeasibilityResult closed = evaluate_tube(tube_of(g, 5.0, false), 1.0);
  EXPECT_EQ(closed.failure, Infeasibility::NoAvailableSegment);
  EXPECT_EQ(closed.segment, -1);
  EXPECT_FALSE(closed.reason.empty());
  EXPECT_EQ(evaluate_tube(GapTube{}, 1.0).failure, Infeasibility::NoAvailableSegment);
  const Gap wide = gap(pt(polar_point(2, -2.0), kStill), pt(polar_point(2, 2.0), kStill));
  const FeasibilityResult r = evaluate_tube(tube_of(wide, 5.0), 1.0);
  EXPECT_EQ(r.failure, Infeasibility::NotConvex);
  EXPECT_TRUE(has(r.reason, "not in (0, pi)")) << r.reason;
}

TEST(Feasibility, CourseCrossingTheGapLineOutsideIsRejected) {
  // pursuit_guidance's passes_between example: the left point sweeps down past the goal's
  // line of sight before the intercept.
  const Gap g = gap(pt({2.0, -0.5}, kStill), pt({2.0, 0.5}, {0.0, -1.0}));
  const GapTube t = tube_of(g, 5.0);
  const FeasibilityResult r = evaluate_tube(t, 1.0);
  EXPECT_EQ(r.failure, Infeasibility::PassesOutside);
  FeasibilityConfig c;
  c.require_passing = false;
  EXPECT_TRUE(evaluate_tube(t, 1.0, std::nullopt, c).feasible);
}

TEST(Feasibility, WaypointBiasesTheGoal) {
  const Gap g = gap(pt(polar_point(2, -0.3), kStill), pt(polar_point(2, 0.3), kStill));
  const FeasibilityResult r = evaluate_tube(tube_of(g, 5.0), 1.0, Vec2(5.0, 5.0));
  ASSERT_TRUE(r.feasible);
  EXPECT_NEAR((r.goal.position - g.left().position).norm(), 0.0, 1e-12);  // waypoint left of the gap
}

TEST(Feasibility, PruneKeepsFeasibleTubesInOrder) {
  const Gap near = gap(pt(polar_point(2, -0.3), kStill), pt(polar_point(2, 0.3), kStill));
  const Vec2 away(1.0, 0.0);
  const Gap fleeing = gap(pt(polar_point(2, 1.0), away), pt(polar_point(2, 1.5), away));
  const std::vector<GapTube> tubes = {tube_of(near, 5.0), tube_of(fleeing, 5.0), tube_of(near, 5.0)};
  const std::vector<FeasibilityResult> res = evaluate_tubes(tubes, 0.5);
  ASSERT_EQ(res.size(), 3u);
  EXPECT_TRUE(res[0].feasible);
  EXPECT_FALSE(res[1].feasible);
  const std::vector<FeasibleTube> kept = prune_infeasible(tubes, res);
  ASSERT_EQ(kept.size(), 2u);
  EXPECT_TRUE(kept[0].result.feasible && kept[1].result.feasible);
  EXPECT_THROW(prune_infeasible(tubes, {res[0]}), InvalidInput);
}

// ---------------------------------------------------------------- caller-owned outputs
// The workspace overload the planner calls every cycle (issue 14): the verdicts of
// evaluate_tube, the goals the candidate rollout needs, and no heap allocation once warm.

#include <random>

#include "allocation_counter.hpp"
#include "random_tubes.hpp"

namespace {

using dynamic_gap::testing::CountedAllocations;
using dynamic_gap::testing::kAllocationCounterAvailable;

void expect_same(const FeasibilityResult& a, const FeasibilityResult& b, bool reach_time = true) {
  EXPECT_EQ(a.feasible, b.feasible);
  EXPECT_EQ(a.failure, b.failure);
  EXPECT_EQ(a.reason, b.reason);
  EXPECT_EQ(a.segment, b.segment);
  EXPECT_EQ(a.start_time, b.start_time);
  EXPECT_EQ(a.start_position, b.start_position);
  EXPECT_EQ(a.goal.position, b.goal.position);
  EXPECT_EQ(a.goal.velocity, b.goal.velocity);
  EXPECT_EQ(a.goal.kappa, b.goal.kappa);
  EXPECT_EQ(a.interception.feasible, b.interception.feasible);
  EXPECT_EQ(a.interception.reason, b.interception.reason);
  EXPECT_EQ(a.interception.heading, b.interception.heading);
  EXPECT_EQ(a.interception.time, b.interception.time);
  EXPECT_EQ(a.interception.point, b.interception.point);
  EXPECT_EQ(a.interception.theta_e, b.interception.theta_e);
  EXPECT_EQ(a.interception.theta_g, b.interception.theta_g);
  if (reach_time) EXPECT_EQ(a.reach_time, b.reach_time);
}

std::vector<GapTube> random_tubes(std::mt19937& rng, std::size_t n) {
  std::vector<GapTube> tubes;
  for (std::size_t i = 0; i < n; ++i) tubes.push_back(dynamic_gap::testing::random_tube(rng));
  return tubes;
}

}  // namespace

TEST(FeasibilityWorkspace, RepeatedCallsGiveEvaluateTubesResultsAndTheRolloutGoals) {
  std::mt19937 rng(11);
  FeasibilityWorkspace workspace;  // one for all calls, as in the planner
  std::vector<FeasibilityResult> out;
  FeasibilityWorkspace skipping;
  skipping.skip_decided_rollouts = true;
  std::vector<FeasibilityResult> skipped;
  std::size_t feasible = 0, failed = 0, unreached = 0, skips = 0;
  for (int trial = 0; trial < 150; ++trial) {
    SCOPED_TRACE(trial);
    // Varying counts: the workspace shrinks and grows across calls.
    const std::vector<GapTube> tubes = random_tubes(rng, 1 + static_cast<std::size_t>(trial % 9));
    const RolloutConfig robot = dynamic_gap::testing::random_robot(rng);
    const StartMotion start = dynamic_gap::testing::random_start(rng);
    FeasibilityConfig config;
    config.reject_beyond_horizon = trial % 4 == 0;
    const Vec2 waypoint(3.0, 0.5 * (trial % 7) - 1.5);
    evaluate_tubes(tubes, robot, start, waypoint, config, workspace, out);
    evaluate_tubes(tubes, robot, start, waypoint, config, skipping, skipped);
    ASSERT_EQ(out.size(), tubes.size());
    ASSERT_EQ(skipped.size(), tubes.size());
    for (std::size_t i = 0; i < tubes.size(); ++i) {
      const FeasibilityResult expected = evaluate_tube(tubes[i], robot, start, waypoint, config);
      expect_same(out[i], expected);
      // Skipping only the rollouts that cannot fail: the same verdicts, reach_time at most
      // dropped.
      expect_same(skipped[i], expected, false);
      if (skipped[i].reach_time) EXPECT_EQ(skipped[i].reach_time, expected.reach_time);
      if (expected.reach_time && !skipped[i].reach_time) ++skips;
      if (!expected.feasible) {
        ++failed;
        unreached += expected.failure == Infeasibility::Unreachable;
        continue;
      }
      ++feasible;
      // The goals left for the candidate rollout: its trajectory exactly.
      ASSERT_EQ(workspace.goals[i].size(), tubes[i].segments.size());
      Trajectory t;
      rollout_tube_into(tubes[i], workspace.goals[i], robot, t);
      const Trajectory value = rollout_tube(tubes[i], robot, waypoint);
      ASSERT_EQ(t.points.size(), value.points.size());
      for (std::size_t k = 0; k < t.points.size(); ++k) {
        EXPECT_EQ(t.points[k].position, value.points[k].position);
        EXPECT_EQ(t.points[k].heading, value.points[k].heading);
      }
    }
  }
  // The scenes exercise every path.
  EXPECT_GT(feasible, 50u);
  EXPECT_GT(failed, 50u);
  EXPECT_GT(unreached, 0u);
  EXPECT_GT(skips, 20u);
}

TEST(FeasibilityWorkspace, NoHeapAllocationOnceWarm) {
  if (!kAllocationCounterAvailable) GTEST_SKIP() << "AddressSanitizer owns malloc";
  std::mt19937 rng(5);
  const std::vector<GapTube> tubes = random_tubes(rng, 12);
  const RolloutConfig robot = accelerating_robot(RobotModel::Holonomic, 0.5);
  const StartMotion start{Vec2(0.2, 0.1), 0.0};
  const Vec2 waypoint(3.0, 0.0);
  FeasibilityWorkspace workspace;
  std::vector<FeasibilityResult> out;
  evaluate_tubes(tubes, robot, start, waypoint, {}, workspace, out);  // warm-up
  std::size_t failures = 0;
  for (const FeasibilityResult& r : out) failures += !r.feasible;
  ASSERT_GT(failures, 0u);  // failures too: their reasons reuse the strings' capacity
  ASSERT_LT(failures, out.size());
  {
    // The value-returning overload, as the planner calls it today, allocates.
    CountedAllocations counted;
    (void)evaluate_tubes(tubes, robot, start, waypoint, {});
    EXPECT_GT(counted.count(), 0);
  }
  CountedAllocations counted;
  evaluate_tubes(tubes, robot, start, waypoint, {}, workspace, out);
  EXPECT_EQ(counted.count(), 0);
}
