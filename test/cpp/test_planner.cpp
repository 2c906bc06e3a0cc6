#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "config_testing.hpp"
#include "dynamic_gap/errors.hpp"
#include "dynamic_gap/planner.hpp"
#include "synthetic_scene.hpp"

using namespace dynamic_gap;
using dynamic_gap::testing::Scene;

namespace {

std::string config_error(const PlannerConfig& c) {
  const std::string e = dynamic_gap::testing::validation_error(c);
  return e == "no throw" ? "" : e;
}

/// A room 8 x 5 m around the robot, its far wall beyond range_max ahead.
Scene room() {
  Scene s;
  s.segments = {{{-1.5, -2.5}, {6.5, -2.5}}, {{6.5, -2.5}, {6.5, 2.5}},
                {{6.5, 2.5}, {-1.5, 2.5}}, {{-1.5, 2.5}, {-1.5, -2.5}}};
  return s;
}

PlannerInput input(const Scene& scene, double time, std::vector<Vec2> path) {
  PlannerInput in;
  in.scan = scene.full_scan(512);
  in.time = time;
  in.path = std::move(path);
  return in;
}

}  // namespace

TEST(PlannerConfig, ModeNames) {
  EXPECT_EQ(mode_name(PlannerMode::DynamicGapPlus), "dgap+");
  EXPECT_EQ(mode_name(PlannerMode::DynamicGap), "dgap");
  EXPECT_EQ(mode_name(PlannerMode::StaticGap), "static-gap");
}

TEST(PlannerConfig, SharedFieldsAreWrittenIntoTheStages) {
  PlannerConfig c;
  c.robot.radius = 0.15;
  c.robot.inflation_ratio = 1.25;
  c.robot.max_linear_velocity = 0.7;
  c.robot.model = RobotModel::DifferentialDrive;
  c.horizon.horizon = 4.0;
  c.horizon.step = 0.25;
  c.mode = PlannerMode::DynamicGap;
  const PlannerConfig r = c.resolved();
  EXPECT_DOUBLE_EQ(r.manipulation.robot_radius, 0.15);
  EXPECT_DOUBLE_EQ(r.scoring.inflated_radius, 0.15 * 1.25);
  EXPECT_DOUBLE_EQ(r.projection.min_clearance, 0.15 * 1.25);
  EXPECT_DOUBLE_EQ(r.rollout.max_speed, 0.7);
  EXPECT_DOUBLE_EQ(r.control.max_linear_velocity, 0.7);
  EXPECT_EQ(r.rollout.model, RobotModel::DifferentialDrive);
  EXPECT_EQ(r.control.model, RobotModel::DifferentialDrive);
  EXPECT_DOUBLE_EQ(r.propagation.horizon, 4.0);
  EXPECT_DOUBLE_EQ(r.scan_propagation.horizon, 4.0);
  EXPECT_DOUBLE_EQ(r.scan_propagation.step, 0.25);
  EXPECT_DOUBLE_EQ(r.rollout.step, 0.25);
  EXPECT_LE(r.propagation.step, 0.25);
  EXPECT_TRUE(r.propagation.truncate_at_first_change);  // the earlier version
  c.mode = PlannerMode::DynamicGapPlus;
  EXPECT_FALSE(c.resolved().propagation.truncate_at_first_change);
}

TEST(PlannerConfig, InvalidValuesNameTheField) {
  PlannerConfig c;
  c.robot.radius = -1.0;
  EXPECT_EQ(config_error(c), "robot.radius must be finite and > 0 (got -1)");
  c = PlannerConfig{};
  c.robot.inflation_ratio = 0.5;
  EXPECT_EQ(config_error(c), "robot.inflation_ratio must be finite and >= 1 (got 0.5)");
  c = PlannerConfig{};
  c.horizon.step = 6.0;
  EXPECT_EQ(config_error(c), "horizon.step must be <= horizon.horizon (got 6)");
  c = PlannerConfig{};
  c.goal.xy_tolerance = 0.0;
  EXPECT_EQ(config_error(c), "goal.xy_tolerance must be finite and > 0 (got 0)");
  c = PlannerConfig{};
  c.perception.estimation.range_noise = -1.0;
  EXPECT_NE(config_error(c).find("estimation.range_noise"), std::string::npos);
  EXPECT_THROW(Planner{c}, InvalidConfig);
  EXPECT_EQ(config_error(PlannerConfig{}), "");
}

TEST(Planner, BadInputStopsWithAReason) {
  Planner p;
  PlannerInput in = input(room(), 0.0, {{3.0, 0.0}});
  in.scan.ranges.clear();
  PlannerOutput out = p.update(in);
  EXPECT_EQ(out.status, Status::InvalidScan);
  EXPECT_NE(out.reason.find("scan.ranges.size()"), std::string::npos);
  EXPECT_EQ(out.command.linear_velocity, Vec2::Zero());

  out = p.update(input(room(), 1.0, {}));
  EXPECT_EQ(out.status, Status::NoPath);
  out = p.update(input(room(), 2.0, {{std::nan(""), 0.0}}));
  EXPECT_EQ(out.status, Status::NoPath);
  // Finite but absurd (found by test_fuzz_planner.py: its distance overflowed the costs).
  out = p.update(input(room(), 2.2, {{3.0, 0.0}, {1e300, 0.0}}));
  EXPECT_EQ(out.status, Status::NoPath);
  EXPECT_NE(out.reason.find("path point must be finite and within 1e6 m"), std::string::npos) << out.reason;
  out = p.update(input(room(), 2.5, {{3.0, 0.0}}));
  EXPECT_EQ(out.status, Status::Ok) << out.reason;  // works again on good input
  out = p.update(input(room(), 2.5, {{3.0, 0.0}}));  // time did not advance
  EXPECT_EQ(out.status, Status::InvalidTime);
  EXPECT_EQ(out.command.linear_velocity, Vec2::Zero());
}

TEST(Planner, GoalWithinToleranceIsReached) {
  Planner p;
  const PlannerOutput out = p.update(input(room(), 0.0, {{0.15, 0.05}}));  // 0.158 m < 0.2 m
  EXPECT_EQ(out.status, Status::GoalReached);
  EXPECT_EQ(out.command.linear_velocity, Vec2::Zero());
}

TEST(Planner, LocalWaypointIsTheFirstPathPointFarEnough) {
  Planner p;  // goal.waypoint_distance = 2 m
  const PlannerOutput out = p.update(input(room(), 0.0, {{1.0, 0.0}, {2.5, 0.5}, {4.0, 1.0}}));
  ASSERT_EQ(out.status, Status::Ok) << out.reason;
  EXPECT_EQ(out.waypoint, Vec2(2.5, 0.5));
}

TEST(Planner, ClearRoomDrivesTowardTheGoal) {
  Planner p;
  const PlannerOutput out = p.update(input(room(), 0.0, {{4.0, 0.0}}));
  ASSERT_EQ(out.status, Status::Ok) << out.reason;
  EXPECT_TRUE(out.switched);
  ASSERT_FALSE(out.candidates.empty());
  ASSERT_EQ(out.costs.size(), out.candidates.size());
  // First command: forward, bounded by the acceleration limit over one control period.
  const ControlConfig& c = p.config().control;
  EXPECT_GT(out.command.linear_velocity.x(), 0.0);
  EXPECT_NEAR(out.command.linear_velocity.y(), 0.0, 1e-6);
  EXPECT_LE(out.command.linear_velocity.norm(), c.max_linear_acceleration * c.control_period + 1e-9);
  // The chosen trajectory heads to the goal: its end is nearer to it than the start.
  ASSERT_GE(out.chosen.points.size(), 2u);
  EXPECT_LT((out.chosen.points.back().position - Vec2(4.0, 0.0)).norm(), 4.0);
  EXPECT_GE(out.timings.total, 0.0);
}

TEST(Planner, BlockedEverywhereStops) {
  // A ring of walls 0.5 m around the robot: no gap, no corridor, no safe trajectory.
  Scene s;
  const int n = 24;
  for (int i = 0; i < n; ++i) {
    const double a = kTwoPi * i / n, b = kTwoPi * (i + 1) / n;
    s.segments.push_back({polar_point(0.5, a), polar_point(0.5, b)});
  }
  Planner p;
  const PlannerOutput out = p.update(input(s, 0.0, {{3.0, 0.0}}));
  EXPECT_EQ(out.status, Status::NoSafeTrajectory);
  EXPECT_FALSE(out.reason.empty());
  EXPECT_EQ(out.command.linear_velocity, Vec2::Zero());
  EXPECT_EQ(out.command.angular_velocity, 0.0);
}

TEST(Planner, RetuneKeepsTheTracksThePerceptionAndTheTrackedTrajectory) {
  // dynamic_reconfigure of a planning parameter must not cost the robot its tracks: a new
  // Planner would have perceived nothing and would start a new trajectory.
  Planner p;
  const PlannerOutput first = p.update(input(room(), 0.0, {{4.0, 0.0}}));
  ASSERT_EQ(first.status, Status::Ok) << first.reason;
  ASSERT_TRUE(first.switched);
  PlannerConfig c;
  c.robot.max_linear_velocity = 0.3;
  c.switching.finish_distance = 0.25;
  c.perception.estimation.range_noise = 0.5;  // a perception change: not retune's to apply
  p.retune(c);
  EXPECT_TRUE(p.perceived().has_value());
  EXPECT_EQ(p.config().switching.finish_distance, 0.25);
  EXPECT_EQ(p.config().control.max_linear_velocity, 0.3);  // shared fields resolved again
  EXPECT_EQ(p.config().perception.estimation.range_noise, PlannerConfig{}.perception.estimation.range_noise);
  // Planning straight away works on the kept perception, and keeps the tracked trajectory.
  const PlannerOutput second = p.plan(Pose2{}, {{4.0, 0.0}}, 0.0);
  ASSERT_EQ(second.status, Status::Ok) << second.reason;
  EXPECT_FALSE(second.switched);
}

TEST(Planner, RetuneRejectsAnInvalidConfigAndKeepsTheOldOne) {
  Planner p;
  PlannerConfig c;
  c.scoring.max_distance = 0.1;  // not beyond r_infl = 0.3
  EXPECT_THROW(p.retune(c), InvalidConfig);
  EXPECT_EQ(p.config().scoring.max_distance, PlannerConfig{}.scoring.max_distance);
}
