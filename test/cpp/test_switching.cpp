// Event-based trajectory switching [paper: Gap Trajectory Comparison]: one case per trigger.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <optional>
#include <string>

#include "dynamic_gap/errors.hpp"
#include "dynamic_gap/switching.hpp"

using namespace dynamic_gap;

namespace {
/// Straight 4 s trajectory from the origin to (2, 0) at 0.5 m/s, poses every 0.5 s.
CurrentTrajectory tracking(double elapsed) {
  CurrentTrajectory c;
  for (int k = 0; k <= 8; ++k) {
    TrajectoryPoint p;
    p.time = 0.5 * k;
    p.position = {0.25 * k, 0.0};
    p.velocity = {0.5, 0.0};
    c.trajectory.points.push_back(p);
  }
  c.elapsed = elapsed;
  c.robot_position = {0.5 * elapsed, 0.0};  // on schedule
  c.cost = 1.2;
  c.feasible = true;
  return c;
}
}  // namespace

TEST(SwitchingConfig, InvalidFieldsNameFieldAndValue) {
  EXPECT_NO_THROW(SwitchingConfig{}.validate());
  SwitchingConfig c;
  c.finish_distance = -0.1;
  try {
    c.validate();
    FAIL() << "no throw";
  } catch (const InvalidConfig& e) {
    EXPECT_STREQ(e.what(), "switching.finish_distance must be finite and >= 0 (got -0.1)");
  }
  c = SwitchingConfig{};
  c.finish_time_margin = std::numeric_limits<double>::infinity();
  EXPECT_THROW(c.validate(), InvalidConfig);
}

TEST(Switching, KeepsAHealthyTrajectory) {
  const SwitchDecision d = decide_switch(tracking(1.0), {});
  EXPECT_FALSE(d.switch_trajectory);
  EXPECT_EQ(d.reason, SwitchReason::Keep);
  EXPECT_EQ(d.detail, "keep");
}

TEST(Switching, NoCurrentTrajectory) {
  const SwitchDecision d = decide_switch(std::nullopt, {});
  EXPECT_TRUE(d.switch_trajectory);
  EXPECT_EQ(d.reason, SwitchReason::NoCurrent);
  CurrentTrajectory empty;  // an empty trajectory is nothing to track either
  EXPECT_EQ(decide_switch(empty, {}).reason, SwitchReason::NoCurrent);
}

TEST(Switching, FinishedByTime) {
  // Duration 4 s: at 4 s it is over; 3.9 s with a 0.2 s margin too; 3.9 s without is not.
  CurrentTrajectory c = tracking(4.0);
  c.robot_position = {1.0, 0.0};  // behind schedule, 1 m from the end: only time says done
  SwitchDecision d = decide_switch(c, {});
  EXPECT_TRUE(d.switch_trajectory);
  EXPECT_EQ(d.reason, SwitchReason::FinishedTime);
  c.elapsed = 3.9;
  EXPECT_EQ(decide_switch(c, {}).reason, SwitchReason::Keep);
  SwitchingConfig margin;
  margin.finish_time_margin = 0.2;
  EXPECT_EQ(decide_switch(c, margin).reason, SwitchReason::FinishedTime);
}

TEST(Switching, FinishedByProximityToTheEnd) {
  // At 2 s but already 0.05 m from the end (2, 0): within finish_distance 0.1 m.
  CurrentTrajectory c = tracking(2.0);
  c.robot_position = {1.95, 0.0};
  const SwitchDecision d = decide_switch(c, {});
  EXPECT_TRUE(d.switch_trajectory);
  EXPECT_EQ(d.reason, SwitchReason::FinishedDistance);
  c.robot_position = {1.85, 0.0};  // 0.15 m: not yet
  EXPECT_EQ(decide_switch(c, {}).reason, SwitchReason::Keep);
}

TEST(Switching, CollisionCourse) {
  CurrentTrajectory c = tracking(1.0);
  c.cost = std::numeric_limits<double>::infinity();
  SwitchDecision d = decide_switch(c, {});
  EXPECT_TRUE(d.switch_trajectory);
  EXPECT_EQ(d.reason, SwitchReason::CollisionCourse);
  EXPECT_EQ(d.detail, "collision_course: re-scored cost inf");
  c.cost = std::nan("");
  EXPECT_EQ(decide_switch(c, {}).reason, SwitchReason::CollisionCourse);
  c.cost = 1e6;  // high but finite: not a collision, keep (no cost comparison)
  EXPECT_EQ(decide_switch(c, {}).reason, SwitchReason::Keep);
}

TEST(Switching, InfeasibleGap) {
  CurrentTrajectory c = tracking(1.0);
  c.feasible = false;
  const SwitchDecision d = decide_switch(c, {});
  EXPECT_TRUE(d.switch_trajectory);
  EXPECT_EQ(d.reason, SwitchReason::Infeasible);
}

TEST(Switching, FirstApplicableReasonWins) {
  CurrentTrajectory c = tracking(4.5);
  c.cost = std::numeric_limits<double>::infinity();
  c.feasible = false;
  EXPECT_EQ(decide_switch(c, {}).reason, SwitchReason::FinishedTime);
  c.elapsed = 1.0;
  EXPECT_EQ(decide_switch(c, {}).reason, SwitchReason::CollisionCourse);
}

TEST(Switching, NewGoalComesBeforeEveryOtherReason) {
  // The goal moved 0.3 m (> 0.25 m): replaced, though it is also finished and colliding;
  // 0.2 m is the same goal.
  CurrentTrajectory c = tracking(4.5);
  c.cost = std::numeric_limits<double>::infinity();
  c.goal_moved = 0.3;
  const SwitchDecision d = decide_switch(c, {});
  EXPECT_TRUE(d.switch_trajectory);
  EXPECT_EQ(d.reason, SwitchReason::NewGoal);
  EXPECT_EQ(d.detail, "new_goal: the goal moved 0.3 m > 0.25 m");
  c = tracking(1.0);
  c.goal_moved = 0.2;
  EXPECT_EQ(decide_switch(c, {}).reason, SwitchReason::Keep);
  SwitchingConfig bad;
  bad.new_goal_distance = 0.0;
  try {
    bad.validate();
    FAIL() << "no throw";
  } catch (const InvalidConfig& e) {
    EXPECT_STREQ(e.what(), "switching.new_goal_distance must be > 0 (got 0)");
  }
}

TEST(Switching, ReasonNames) {
  EXPECT_EQ(switch_reason_name(SwitchReason::NoCurrent), "no_current");
  EXPECT_EQ(switch_reason_name(SwitchReason::NewGoal), "new_goal");
  EXPECT_EQ(switch_reason_name(SwitchReason::FinishedTime), "finished_time");
  EXPECT_EQ(switch_reason_name(SwitchReason::FinishedDistance), "finished_distance");
  EXPECT_EQ(switch_reason_name(SwitchReason::CollisionCourse), "collision_course");
  EXPECT_EQ(switch_reason_name(SwitchReason::Evade), "evade");
  EXPECT_EQ(switch_reason_name(SwitchReason::Infeasible), "infeasible");
  EXPECT_EQ(switch_reason_name(SwitchReason::Keep), "keep");
}

TEST(Switching, EvadesWhenAMovingObstacleComesTooNearAndAnAlternativeKeepsClearer) {
  // Default evasion_clearance 0.6 m. Passing 0.4 m from a moving point with an alternative
  // that keeps 0.6 m: replaced; an alternative no clearer (0.4 m), or none measured beside a
  // clear plan (+inf, +inf), keeps it; a collision course still comes first.
  CurrentTrajectory c = tracking(1.0);
  c.moving_clearance = 0.4;
  c.alternative_clearance = 0.6;
  SwitchDecision d = decide_switch(c, {});
  EXPECT_TRUE(d.switch_trajectory);
  EXPECT_EQ(d.reason, SwitchReason::Evade);
  EXPECT_EQ(d.detail, "evade: 0.4 m from a moving obstacle < 0.6 m; an alternative keeps 0.6 m");
  c.alternative_clearance = 0.4;
  EXPECT_EQ(decide_switch(c, {}).reason, SwitchReason::Keep);
  c.moving_clearance = std::numeric_limits<double>::infinity();
  c.alternative_clearance = std::numeric_limits<double>::infinity();
  EXPECT_EQ(decide_switch(c, {}).reason, SwitchReason::Keep);
  c.moving_clearance = 0.4;
  c.alternative_clearance = 0.6;
  c.cost = std::numeric_limits<double>::infinity();
  EXPECT_EQ(decide_switch(c, {}).reason, SwitchReason::CollisionCourse);
  // 0 turns evasion off; a negative clearance is refused, naming the parameter.
  c.cost = 1.0;
  SwitchingConfig off;
  off.evasion_clearance = 0.0;
  EXPECT_EQ(decide_switch(c, off).reason, SwitchReason::Keep);
  SwitchingConfig bad;
  bad.evasion_clearance = -0.1;
  try {
    bad.validate();
    FAIL() << "no throw";
  } catch (const InvalidConfig& e) {
    EXPECT_STREQ(e.what(), "switching.evasion_clearance must be finite and >= 0 (got -0.1)");
  }
}

TEST(Switching, EvadesOnlyForAnAlternativeClearerByTheTolerance) {
  // Default evasion_tolerance 0.05 m. Passing 0.45 m from a moving point: an alternative that
  // keeps 0.48 m (0.03 m more) is no reason to switch, one that keeps 0.52 m is; with 0 any
  // clearer alternative is, and an equal one still is not.
  CurrentTrajectory c = tracking(1.0);
  c.moving_clearance = 0.45;
  c.alternative_clearance = 0.48;
  EXPECT_EQ(decide_switch(c, {}).reason, SwitchReason::Keep);
  c.alternative_clearance = 0.52;
  EXPECT_EQ(decide_switch(c, {}).reason, SwitchReason::Evade);
  SwitchingConfig none;
  none.evasion_tolerance = 0.0;
  c.alternative_clearance = 0.46;
  EXPECT_EQ(decide_switch(c, none).reason, SwitchReason::Evade);
  c.alternative_clearance = 0.45;
  EXPECT_EQ(decide_switch(c, none).reason, SwitchReason::Keep);
  SwitchingConfig bad;
  bad.evasion_tolerance = -0.01;
  try {
    bad.validate();
    FAIL() << "no throw";
  } catch (const InvalidConfig& e) {
    EXPECT_STREQ(e.what(), "switching.evasion_tolerance must be finite and >= 0 (got -0.01)");
  }
}
