// GoalCheck: what move_base's setPlan / isGoalReached sequence needs from the plugin.
#include <gtest/gtest.h>

#include "dynamic_gap_ros/goal_check.hpp"

using namespace dynamic_gap_ros;

namespace {

PlanGoal goal(double x, double y, double yaw = 0.0, const char* frame = "map") { return {frame, x, y, yaw}; }

GoalCheck::Settings settings(bool latch = false) {
  GoalCheck::Settings s;
  s.yaw_tolerance = 0.1;
  s.min_turn_rate = 0.6;
  s.latch_xy = latch;
  return s;
}

}  // namespace

// move_base re-plans (setPlan) before it asks isGoalReached: a plan to the same goal must
// not clear the flag, or success is never reported with planner_frequency >= controller's.
TEST(GoalCheck, ReplanningToTheSameGoalKeepsReached) {
  GoalCheck g(settings());
  g.new_plan(goal(3.0, 1.0, 0.5));
  EXPECT_TRUE(g.update(true, 0.0, 1.0).reached);
  g.new_plan(goal(3.0, 1.0, 0.5));
  EXPECT_TRUE(g.reached());
  g.new_plan(goal(3.0 + 0.5e-3, 1.0, 0.5 + 0.5e-3));  // within kSameGoal*: the same goal
  EXPECT_TRUE(g.reached());
}

TEST(GoalCheck, ANewGoalClearsReached) {
  GoalCheck g(settings());
  g.new_plan(goal(3.0, 1.0));
  g.update(true, 0.0, 1.0);
  g.new_plan(goal(3.1, 1.0));
  EXPECT_FALSE(g.reached());
  g.new_plan(goal(3.1, 1.0));
  g.update(true, 0.0, 1.0);
  g.new_plan(goal(3.1, 1.0, 0.2));  // same place, another heading
  EXPECT_FALSE(g.reached());
  g.new_plan(goal(3.1, 1.0, 0.2));
  g.update(true, 0.0, 1.0);
  g.new_plan(goal(3.1, 1.0, 0.2, "odom"));  // same numbers, another frame
  EXPECT_FALSE(g.reached());
  g.update(true, 0.0, 1.0);
  g.new_plan(std::nullopt);  // an empty plan
  EXPECT_FALSE(g.reached());
}

TEST(GoalCheck, AtThePositionTheRobotTurnsOntoTheHeading) {
  GoalCheck g(settings());
  g.new_plan(goal(0.0, 0.0));
  GoalDecision d = g.update(true, 0.5, 1.0);  // 0.5 rad left to turn: gain 1/s -> 0.5 rad/s, floor 0.6
  EXPECT_TRUE(d.at_position);
  EXPECT_FALSE(d.reached);
  EXPECT_DOUBLE_EQ(d.turn_rate, 0.6);
  d = g.update(true, -0.9, 1.0);  // above the floor: proportional
  EXPECT_DOUBLE_EQ(d.turn_rate, -0.9);
  d = g.update(true, 2.0, 1.0);  // clamped to the limit
  EXPECT_DOUBLE_EQ(d.turn_rate, 1.0);
  d = g.update(true, 0.05, 1.0);  // within yaw tolerance 0.1
  EXPECT_TRUE(d.reached);
  EXPECT_DOUBLE_EQ(d.turn_rate, 0.0);
  d = g.update(false, 0.5, 1.0);  // away from the position: the planner drives, no turn
  EXPECT_FALSE(d.at_position);
  EXPECT_FALSE(d.reached);
  EXPECT_DOUBLE_EQ(d.turn_rate, 0.0);
}

TEST(GoalCheck, TurnFloorNeverExceedsTheLimit) {
  EXPECT_DOUBLE_EQ(align_rate(0.1, 0.4, 0.6), 0.4);
  EXPECT_DOUBLE_EQ(align_rate(-0.1, 0.4, 0.6), -0.4);
  EXPECT_DOUBLE_EQ(align_rate(0.0, 0.4, 0.6), 0.0);
}

// Like latch_xy_goal_tolerance: turning in place may drift the base out of the xy
// tolerance; latched, the robot keeps turning instead of driving back.
TEST(GoalCheck, LatchedXyToleranceSurvivesDrift) {
  GoalCheck latched(settings(true)), plain(settings(false));
  for (GoalCheck* g : {&latched, &plain}) {
    g->new_plan(goal(1.0, 1.0));
    g->update(true, 1.0, 1.0);
  }
  EXPECT_TRUE(latched.update(false, 1.0, 1.0).at_position);
  EXPECT_FALSE(plain.update(false, 1.0, 1.0).at_position);
  EXPECT_TRUE(latched.update(false, 0.0, 1.0).reached);
  latched.new_plan(goal(1.0, 1.0));  // re-planning to the same goal keeps the latch
  EXPECT_TRUE(latched.xy_latched());
  latched.new_plan(goal(2.0, 1.0));  // a new goal drops it
  EXPECT_FALSE(latched.xy_latched());
  EXPECT_FALSE(latched.update(false, 0.0, 1.0).at_position);
}
