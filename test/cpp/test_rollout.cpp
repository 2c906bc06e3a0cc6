// Gap trajectory rollout [paper: Gap Trajectory Rollout]: PN lines, tube chaining, ungap
// trailing, and the unicycle-feasible variant.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "dynamic_gap/errors.hpp"
#include "dynamic_gap/pursuit_guidance.hpp"
#include "dynamic_gap/rollout.hpp"
#include "robot_limits.hpp"

using namespace dynamic_gap;
using dynamic_gap::testing::accelerating_robot;

namespace {

GapGoal goal_at(const Vec2& p, const Vec2& v = Vec2::Zero()) {
  GapGoal g;
  g.position = p;
  g.velocity = v;
  return g;
}

RolloutConfig config_for(RobotModel m) {
  RolloutConfig c;  // step 0.5 s, horizon 5 s, 0.4 m/s, 0.8 rad/s
  c.model = m;
  return c;
}

const TrajectoryPoint* point_at(const Trajectory& t, double time) {
  for (const TrajectoryPoint& p : t.points)
    if (std::abs(p.time - time) < 1e-9) return &p;
  return nullptr;
}

void expect_times_increase(const Trajectory& t) {
  ASSERT_FALSE(t.empty());
  EXPECT_EQ(t.points.front().time, 0.0);
  EXPECT_EQ(t.points.front().position, Vec2::Zero());
  for (std::size_t k = 1; k < t.points.size(); ++k)
    EXPECT_GT(t.points[k].time, t.points[k - 1].time + 1e-9) << "point " << k;
}

std::string model_name(const ::testing::TestParamInfo<RobotModel>& info) {
  return info.param == RobotModel::Holonomic ? "Holonomic" : "DifferentialDrive";
}

}  // namespace

TEST(Rollout, StaticGoalIsAStraightLineReachedAtRangeOverSpeed) {
  // r = 1.2 m at bearing 0.7 rad, v = 0.4 m/s: met at t = 3 s; then 0.5 m more (1.25 s).
  const RolloutConfig c = config_for(RobotModel::Holonomic);
  const Vec2 u(std::cos(0.7), std::sin(0.7));
  const Trajectory t = rollout_goal(goal_at(1.2 * u), c);
  expect_times_increase(t);
  EXPECT_EQ(t.source, TrajectorySource::GapTube);
  ASSERT_EQ(t.points.size(), 10u);  // 0, 0.5, ..., 4.0, and 4.25
  for (const TrajectoryPoint& p : t.points) {
    EXPECT_NEAR((p.position - 0.4 * p.time * u).norm(), 0.0, 1e-12) << "t=" << p.time;
    EXPECT_NEAR(p.heading, 0.7, 1e-12);
    EXPECT_NEAR((p.velocity - 0.4 * u).norm(), 0.0, 1e-12);
  }
  const TrajectoryPoint* met = point_at(t, 3.0);
  ASSERT_NE(met, nullptr);
  EXPECT_NEAR((met->position - 1.2 * u).norm(), 0.0, 1e-12);
  EXPECT_NEAR(t.duration(), 4.25, 1e-12);
  EXPECT_NEAR((t.points.back().position - 1.7 * u).norm(), 0.0, 1e-12);
}

TEST(Rollout, CrossingGoalIsMetAtTheInterceptTime) {
  // Goal at (1.2, 0) moving (0, 0.24), v_e = 0.4: sin(theta_e) = 0.24 / 0.4 = 0.6, so
  // cos(theta_e) = 0.8 and t = 1.2 / (0.4 * 0.8) = 3.75 s; the goal is then at (1.2, 0.9),
  // and the robot flew 0.4 * 3.75 = 1.5 m along (0.8, 0.6): the same point.
  const Trajectory t = rollout_goal(goal_at({1.2, 0.0}, {0.0, 0.24}), config_for(RobotModel::Holonomic));
  expect_times_increase(t);
  const TrajectoryPoint* met = point_at(t, 3.75);
  ASSERT_NE(met, nullptr) << "the intercept time is a trajectory point";
  EXPECT_NEAR((met->position - Vec2(1.2, 0.9)).norm(), 0.0, 1e-9);
  for (const TrajectoryPoint& p : t.points)
    EXPECT_NEAR((p.position - 0.4 * p.time * Vec2(0.8, 0.6)).norm(), 0.0, 1e-9) << p.time;
  // Past the intercept, along the same heading, until the horizon (3.75 + 1.25 = 5).
  EXPECT_NEAR(t.duration(), 5.0, 1e-12);
}

TEST(Rollout, FarGoalIsCutAtTheHorizon) {
  const Trajectory t = rollout_goal(goal_at({3.0, 0.0}), config_for(RobotModel::Holonomic));
  EXPECT_NEAR(t.duration(), 5.0, 1e-12);
  EXPECT_NEAR((t.points.back().position - Vec2(2.0, 0.0)).norm(), 0.0, 1e-12);
  EXPECT_EQ(t.points.size(), 11u);
}

TEST(Rollout, ClosedThenReopenedTubeIdlesDuringTheClosure) {
  // Segment 0 [0, 1): static goal at (2, 0), not reached: the robot is at (0.4, 0) at t = 1.
  // Segment 1 [1, 2): closed: hold at (0.4, 0).
  // Segment 2 [2, 5): goal at (1.0, 0.8): 1 m away along (0.6, 0.8), met at 2 + 2.5 = 4.5 s,
  // then 0.5 s more on the same heading: (1.12, 0.96) at the horizon.
  GapTube tube;
  tube.segments.resize(3);
  tube.segments[0].start = 0.0, tube.segments[0].lifespan = 1.0;
  tube.segments[1].start = 1.0, tube.segments[1].lifespan = 1.0, tube.segments[1].available = false;
  tube.segments[2].start = 2.0, tube.segments[2].lifespan = 3.0;
  const std::vector<GapGoal> goals{goal_at({2.0, 0.0}), goal_at({9.0, 9.0}), goal_at({1.0, 0.8})};
  const Trajectory t = rollout_tube(tube, goals, config_for(RobotModel::Holonomic));
  expect_times_increase(t);
  for (double time : {1.0, 1.5, 2.0}) {
    const TrajectoryPoint* p = point_at(t, time);
    ASSERT_NE(p, nullptr) << time;
    EXPECT_NEAR((p->position - Vec2(0.4, 0.0)).norm(), 0.0, 1e-12) << time;
    if (time < 2.0) EXPECT_EQ(p->velocity, Vec2::Zero()) << time;
  }
  // Leaving at t = 2 toward the reopened gap's goal.
  EXPECT_NEAR((point_at(t, 2.0)->velocity - 0.4 * Vec2(0.6, 0.8)).norm(), 0.0, 1e-12);
  const TrajectoryPoint* met = point_at(t, 4.5);
  ASSERT_NE(met, nullptr);
  EXPECT_NEAR((met->position - Vec2(1.0, 0.8)).norm(), 0.0, 1e-9);
  EXPECT_NEAR(t.duration(), 5.0, 1e-12);
  EXPECT_NEAR((t.points.back().position - Vec2(1.12, 0.96)).norm(), 0.0, 1e-9);
}

TEST(Rollout, ReopenedMovingGoalIsPursuedFromWhereTheRobotIs) {
  // As above, but segment 2's goal moves: PN from (0.4, 0) at t = 2 with the goal's state at
  // its start, so the intercept is 2 + t_pn at the goal's position then.
  GapTube tube;
  tube.segments.resize(3);
  tube.segments[0].lifespan = 1.0;
  tube.segments[1].start = 1.0, tube.segments[1].lifespan = 1.0, tube.segments[1].available = false;
  tube.segments[2].start = 2.0, tube.segments[2].lifespan = 3.0;
  const GapGoal g2 = goal_at({1.2, 0.3}, {0.0, -0.1});
  const Trajectory t =
      rollout_tube(tube, {goal_at({2.0, 0.0}), GapGoal{}, g2}, config_for(RobotModel::Holonomic));
  const Interception pn = parallel_navigation(g2.position - Vec2(0.4, 0.0), g2.velocity, 0.4);
  ASSERT_TRUE(pn.feasible);
  const TrajectoryPoint* met = point_at(t, 2.0 + pn.time);
  ASSERT_NE(met, nullptr);
  EXPECT_NEAR((met->position - (g2.position + g2.velocity * pn.time)).norm(), 0.0, 1e-9);
}

TEST(Rollout, TubeGoalsArePlacedAtTheGapCentreWithoutAWaypoint) {
  GapTube tube;
  tube.segments.resize(1);
  tube.segments[0].lifespan = 5.0;
  Gap& g = tube.segments[0].gap;
  g.right().position = {1.0, -0.5};
  g.left().position = {1.0, 0.5};
  for (Side s : kSides) {
    g.point(s).range = g.point(s).position.norm();
    g.point(s).bearing = bearing_of(g.point(s).position);
  }
  const Trajectory t = rollout_tube(tube, config_for(RobotModel::Holonomic));
  const TrajectoryPoint* met = point_at(t, 2.5);  // (1, 0) at 0.4 m/s
  ASSERT_NE(met, nullptr);
  EXPECT_NEAR((met->position - Vec2(1.0, 0.0)).norm(), 0.0, 1e-12);
  EXPECT_THROW(rollout_tube(tube, std::vector<GapGoal>{}, RolloutConfig{}), InvalidInput);
}

TEST(Rollout, UngapTrajectoryTrailsTheRecedingObstacle) {
  // Goal (0.6, 0) receding at (0.2, 0): closing speed 0.4 - 0.2, met at t = 3 s at (1.2, 0),
  // then shadowing it with (0.2, 0): (1.6, 0) at the horizon.
  const Trajectory t = rollout_ungap(goal_at({0.6, 0.0}, {0.2, 0.0}), config_for(RobotModel::Holonomic));
  expect_times_increase(t);
  EXPECT_EQ(t.source, TrajectorySource::Ungap);
  EXPECT_NEAR((point_at(t, 3.0)->position - Vec2(1.2, 0.0)).norm(), 0.0, 1e-9);
  EXPECT_NEAR((point_at(t, 4.0)->velocity - Vec2(0.2, 0.0)).norm(), 0.0, 1e-9);
  EXPECT_NEAR(t.duration(), 5.0, 1e-12);
  EXPECT_NEAR((t.points.back().position - Vec2(1.6, 0.0)).norm(), 0.0, 1e-9);
}

TEST(Rollout, IdleStandsStill) {
  const Trajectory t = idle_trajectory(RolloutConfig{});
  EXPECT_EQ(t.source, TrajectorySource::Idle);
  EXPECT_EQ(t.points.size(), 11u);
  for (const TrajectoryPoint& p : t.points) EXPECT_EQ(p.position, Vec2::Zero());
}

TEST(Rollout, ToRestDrivesStraightThenStandsUntilTheHorizon) {
  // 1.0 m at bearing -2.0 rad, 0.4 m/s: there at 2.5 s, then standing until 5 s.
  const RolloutConfig c = config_for(RobotModel::Holonomic);
  const Vec2 u(std::cos(-2.0), std::sin(-2.0));
  const Trajectory t = rollout_to_rest(1.0 * u, c);
  expect_times_increase(t);
  EXPECT_EQ(t.source, TrajectorySource::Evasive);
  EXPECT_NEAR(t.duration(), 5.0, 1e-12);
  for (const TrajectoryPoint& p : t.points) {
    const double travelled = std::min(0.4 * p.time, 1.0);
    EXPECT_NEAR((p.position - travelled * u).norm(), 0.0, 1e-12) << "t=" << p.time;
  }
  EXPECT_NEAR(point_at(t, 2.0)->velocity.norm(), 0.4, 1e-12);
  EXPECT_NEAR(point_at(t, 3.0)->velocity.norm(), 0.0, 1e-12);
  EXPECT_THROW(rollout_to_rest(Vec2(std::nan(""), 0.0), c), InvalidInput);
}

TEST(Rollout, ValidateNamesTheField) {
  RolloutConfig c;
  c.step = 0.0;
  try {
    c.validate();
    FAIL() << "expected InvalidConfig";
  } catch (const InvalidConfig& e) {
    EXPECT_NE(std::string(e.what()).find("rollout.step must be > 0 (got 0)"), std::string::npos);
  }
  c = RolloutConfig{};
  c.max_angular_velocity = -1.0;
  EXPECT_THROW(rollout_goal(goal_at({1.0, 0.0}), c), InvalidConfig);
}

TEST(RolloutUnicycle, NeverExceedsTheTurnRateAndOnlyDrivesForward) {
  const RolloutConfig c = config_for(RobotModel::DifferentialDrive);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> pos(-1.5, 1.5), vel(-0.2, 0.2);
  for (int trial = 0; trial < 200; ++trial) {
    const Trajectory t = rollout_goal(goal_at({pos(rng), pos(rng)}, {vel(rng), vel(rng)}), c);
    expect_times_increase(t);
    EXPECT_EQ(t.points.front().heading, 0.0);  // starts facing +x
    for (std::size_t k = 1; k < t.points.size(); ++k) {
      const TrajectoryPoint &a = t.points[k - 1], &b = t.points[k];
      const double dt = b.time - a.time;
      EXPECT_LE(std::abs(wrap_angle(b.heading - a.heading)), c.max_angular_velocity * dt + 1e-9);
      // 1e-8: sample times are snapped to the grid within 1e-9 s.
      EXPECT_LE((b.position - a.position).norm(), c.max_speed * dt + 1e-8);
    }
    for (const TrajectoryPoint& p : t.points) {  // velocity along the body axis, forward
      const Vec2 axis(std::cos(p.heading), std::sin(p.heading));
      EXPECT_NEAR(cross(axis, p.velocity), 0.0, 1e-12);
      EXPECT_GE(axis.dot(p.velocity), -1e-12);
    }
  }
}

TEST(RolloutUnicycle, TurnsInPlaceThenReachesAGoalToTheSide) {
  // Goal at (0, 1): 90 degrees off the nose. Speed is max(0, cos(error)) * v_max, so the
  // robot first turns in place; it reaches the goal later than the holonomic line (2.5 s).
  const RolloutConfig c = config_for(RobotModel::DifferentialDrive);
  const Trajectory t = rollout_goal(goal_at({0.0, 1.0}), c);
  EXPECT_NEAR(t.points[1].position.norm(), 0.0, 0.05);  // barely moved in the first 0.5 s
  EXPECT_GT(t.points[1].heading, 0.3);
  double closest = 1e9, when = 0.0;
  for (const TrajectoryPoint& p : t.points) {
    const double d = (p.position - Vec2(0.0, 1.0)).norm();
    if (d < closest) closest = d, when = p.time;
  }
  EXPECT_LT(closest, 0.02);
  EXPECT_GT(when, 2.5);
  EXPECT_LT(when, 5.0);
}

TEST(RolloutUnicycle, ClosedSegmentTurnsTowardTheReopeningGap) {
  GapTube tube;
  tube.segments.resize(2);
  tube.segments[0].lifespan = 2.0, tube.segments[0].available = false;
  tube.segments[1].start = 2.0, tube.segments[1].lifespan = 3.0;
  const Trajectory t = rollout_tube(tube, {GapGoal{}, goal_at({0.0, 1.0})},
                                    config_for(RobotModel::DifferentialDrive));
  const TrajectoryPoint* p = point_at(t, 2.0);
  ASSERT_NE(p, nullptr);
  EXPECT_EQ(p->position, Vec2::Zero());            // idled...
  // ...but turned toward the goal, in 40 ticks of 0.05 s: 0.04 rad per tick while
  // 4 * error >= 0.8 (35 ticks: error pi/2 - 1.4 = 0.1708), then error *= 1 - 4 * 0.05
  // per tick (5 ticks): 0.1708 * 0.8^5 = 0.0560 rad left.
  EXPECT_NEAR(p->heading, kPi / 2 - 0.0560, 1e-3);
}

class RolloutModels : public ::testing::TestWithParam<RobotModel> {};

TEST_P(RolloutModels, GoalStraightAheadIsTheSameLineForBothModels) {
  const Trajectory t = rollout_goal(goal_at({1.2, 0.0}), config_for(GetParam()));
  const TrajectoryPoint* met = point_at(t, 3.0);
  ASSERT_NE(met, nullptr);
  EXPECT_NEAR((met->position - Vec2(1.2, 0.0)).norm(), 0.0, 1e-9);
  EXPECT_NEAR(t.duration(), 4.25, 1e-9);
  for (const TrajectoryPoint& p : t.points) EXPECT_NEAR(p.position.y(), 0.0, 1e-12);
}

TEST_P(RolloutModels, MirroredGoalGivesTheMirroredTrajectory) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> pos(-1.5, 1.5), vel(-0.3, 0.3);
  const RolloutConfig c = config_for(GetParam());
  for (int trial = 0; trial < 50; ++trial) {
    const Vec2 p(pos(rng), pos(rng)), v(vel(rng), vel(rng));
    const Trajectory a = rollout_goal(goal_at(p, v), c);
    const Trajectory b = rollout_goal(goal_at({p.x(), -p.y()}, {v.x(), -v.y()}), c);
    // Closed-loop PN near the intercept divides by a vanishing range, so rounding differences
    // between the two runs grow to ~1e-8; a sign error would show at the metre scale.
    ASSERT_EQ(a.points.size(), b.points.size());
    for (std::size_t k = 0; k < a.points.size(); ++k) {
      EXPECT_NEAR(a.points[k].time, b.points[k].time, 1e-6);
      EXPECT_NEAR(a.points[k].position.x(), b.points[k].position.x(), 1e-6);
      EXPECT_NEAR(a.points[k].position.y(), -b.points[k].position.y(), 1e-6);
    }
  }
}

TEST_P(RolloutModels, TubeIdlesWhileClosed) {
  GapTube tube;
  tube.segments.resize(2);
  tube.segments[0].lifespan = 2.0, tube.segments[0].available = false;
  tube.segments[1].start = 2.0, tube.segments[1].lifespan = 3.0;
  const Trajectory t = rollout_tube(tube, {GapGoal{}, goal_at({0.8, 0.0})}, config_for(GetParam()));
  for (const TrajectoryPoint& p : t.points) {
    if (p.time <= 2.0 + 1e-9) EXPECT_EQ(p.position, Vec2::Zero()) << p.time;
  }
  const TrajectoryPoint* met = point_at(t, 4.0);  // 0.8 m at 0.4 m/s after t = 2
  ASSERT_NE(met, nullptr);
  EXPECT_NEAR((met->position - Vec2(0.8, 0.0)).norm(), 0.0, 1e-9);
}

INSTANTIATE_TEST_SUITE_P(Models, RolloutModels,
                         ::testing::Values(RobotModel::Holonomic, RobotModel::DifferentialDrive),
                         model_name);

// Issue 11: rollouts from the robot's present motion under its acceleration limits, used by
// feasibility's kinematic check. Constant acceleration within a tick is integrated exactly.

TEST_P(RolloutModels, FromRestAcceleratesAtTheLimit) {
  // Goal 2 m ahead, 1 m/s, 1 m/s^2: x(t) = t^2 / 2 until t = 1 s, then x = t - 0.5; met at
  // 2.5 s (the first-order robot: at 2 s).
  const RolloutConfig c = accelerating_robot(GetParam(), 1.0);
  const Trajectory t = rollout_goal(goal_at({2.0, 0.0}), c, StartMotion{});
  expect_times_increase(t);
  EXPECT_NEAR(point_at(t, 0.5)->position.x(), 0.125, 1e-9);
  EXPECT_NEAR(point_at(t, 1.0)->position.x(), 0.5, 1e-9);
  EXPECT_NEAR(point_at(t, 2.0)->position.x(), 1.5, 1e-9);
  ASSERT_TRUE(t.arrival_time.has_value());
  EXPECT_NEAR(*t.arrival_time, 2.5, 1e-9);
  EXPECT_EQ(t.arrival_segment, 0);
  const Trajectory first_order = rollout_goal(goal_at({2.0, 0.0}), c);
  EXPECT_NEAR(*first_order.arrival_time, 2.0, 1e-9);
}

TEST(Rollout, PresentVelocityAwayFromTheGoalMustBeReversedFirst) {
  // Moving at 1 m/s along +x, goal 1 m behind: v = 1 - t, x = t - t^2 / 2, so the robot
  // turns round at x = 0.5 (t = 1 s), is back at x = 0 at t = 2 s at 1 m/s, and at -1 at 3 s.
  const RolloutConfig c = accelerating_robot(RobotModel::Holonomic, 1.0);
  const Trajectory t = rollout_goal(goal_at({-1.0, 0.0}), c, StartMotion{{1.0, 0.0}, 0.0});
  EXPECT_NEAR(point_at(t, 1.0)->position.x(), 0.5, 1e-9);
  EXPECT_NEAR(point_at(t, 2.0)->position.x(), 0.0, 1e-9);
  ASSERT_TRUE(t.arrival_time.has_value());
  EXPECT_NEAR(*t.arrival_time, 3.0, 1e-9);
}

TEST(RolloutUnicycle, FromRestTurnsWithinTheYawAccelerationLimit) {
  // A goal behind: the turn cannot start faster than 2 rad/s^2 allows, and the robot never
  // exceeds its limits between samples.
  const RolloutConfig c = accelerating_robot(RobotModel::DifferentialDrive, 1.0);
  const Trajectory t = rollout_goal(goal_at({-2.0, 0.1}), c, StartMotion{});
  // After 0.5 s: yaw at most alpha t^2 / 2 = 0.25 rad.
  EXPECT_LE(std::abs(point_at(t, 0.5)->heading), 0.25 + 1e-9);
  ASSERT_TRUE(t.arrival_time.has_value());
  // No forward motion until the error is below 90 degrees: a turn of 3.0916 - pi/2 = 1.521 rad
  // at <= 1 rad/s after 0.5 s of yaw acceleration (0.25 rad): >= 1.771 s; then >= 2 m at
  // <= 1 m/s.
  EXPECT_GE(*t.arrival_time, 0.5 + (std::atan2(0.1, -2.0) - kPi / 2 - 0.25) + 2.0);
  for (std::size_t k = 1; k < t.points.size(); ++k) {
    const double dt = t.points[k].time - t.points[k - 1].time;
    EXPECT_LE(std::abs(wrap_angle(t.points[k].heading - t.points[k - 1].heading)), 1.0 * dt + 1e-9);
  }
}

TEST(Rollout, ToRestFromPresentMotionBrakesToStandAtThePoint) {
  // 2 m ahead from rest: 0.5 m accelerating, 1 m cruising, 0.5 m braking: 3 s.
  const RolloutConfig c = accelerating_robot(RobotModel::Holonomic, 1.0);
  const Trajectory t = rollout_to_rest({2.0, 0.0}, c, StartMotion{});
  ASSERT_TRUE(t.arrival_time.has_value());
  EXPECT_NEAR(*t.arrival_time, 3.0, 0.1);
  EXPECT_NEAR(t.points.back().position.x(), 2.0, 0.03);
  EXPECT_NEAR(t.points.back().velocity.norm(), 0.0, 1e-9);
  StartMotion bad;
  bad.velocity.x() = std::nan("");
  EXPECT_THROW(rollout_to_rest({2.0, 0.0}, c, bad), InvalidInput);
}

// ------------------------------------------------------------ reverse (issue 12, item 2)
// A differential-drive escape may be driven tail-first (Drive::Reverse): the robot turns by
// the smaller angle until its tail faces the point, then backs to it with negative forward
// speed, at most max_reverse_speed, changing speed by at most max_linear_acceleration.

namespace {

RolloutConfig reversing_robot() {
  RolloutConfig c = accelerating_robot(RobotModel::DifferentialDrive, 1.0);
  c.max_reverse_speed = 0.3;
  return c;
}

}  // namespace

TEST(RolloutReverse, BacksToAPointBehindWithinTheReverseSpeedAndAcceleration) {
  // 1 m straight behind, from rest, 0.3 m/s backwards at 1 m/s^2: the tail already faces the
  // point (no turn); |v| = t until 0.3 s (0.045 m), then 0.3 m/s, braking over the last
  // 0.045 m: x(0.5) = -(0.045 + 0.2 * 0.3) = -0.105, x(1) = -0.255, x(2) = -0.555; there
  // at 0.3 + 0.91 / 0.3 + 0.3 = 3.633 s.
  const RolloutConfig c = reversing_robot();
  const Trajectory t = rollout_to_rest({-1.0, 0.0}, c, StartMotion{}, Drive::Reverse);
  expect_times_increase(t);
  EXPECT_EQ(t.source, TrajectorySource::Evasive);
  EXPECT_NEAR(point_at(t, 0.5)->position.x(), -0.105, 1e-9);
  EXPECT_NEAR(point_at(t, 1.0)->position.x(), -0.255, 1e-9);
  EXPECT_NEAR(point_at(t, 2.0)->position.x(), -0.555, 1e-9);
  EXPECT_NEAR(point_at(t, 1.0)->velocity.x(), -0.3, 1e-9);
  ASSERT_TRUE(t.arrival_time.has_value());
  EXPECT_NEAR(*t.arrival_time, 3.633, 0.05);
  EXPECT_NEAR(t.points.back().position.x(), -1.0, 0.03);
  for (const TrajectoryPoint& p : t.points) {
    EXPECT_NEAR(p.heading, 0.0, 1e-9) << "t=" << p.time;  // never turned round
    EXPECT_NEAR(p.position.y(), 0.0, 1e-9) << "t=" << p.time;
    EXPECT_LE(p.velocity.norm(), 0.3 + 1e-12) << "t=" << p.time;
    EXPECT_LE(p.velocity.x(), 0.0) << "t=" << p.time;  // tail first
  }
  // Changes of speed between samples within the acceleration limit.
  for (std::size_t k = 1; k < t.points.size(); ++k) {
    const double dt = t.points[k].time - t.points[k - 1].time;
    EXPECT_LE((t.points[k].velocity - t.points[k - 1].velocity).norm(), 1.0 * dt + 1e-9) << k;
  }
}

TEST(RolloutReverse, DrivingForwardItBrakesThroughZeroFirst) {
  // At 0.3 m/s forward: v = 0.3 - t, so x(0.3) = 0.045 and at 0.5 s v = -0.2, x = 0.045 - 0.02.
  // A point's velocity is that of the interval it starts, the integration tick to 0.55 s,
  // at whose end v = -0.25.
  const RolloutConfig c = reversing_robot();
  const Trajectory t = rollout_to_rest({-1.0, 0.0}, c, StartMotion{{0.3, 0.0}, 0.0}, Drive::Reverse);
  EXPECT_NEAR(point_at(t, 0.5)->position.x(), 0.025, 1e-9);
  EXPECT_NEAR(point_at(t, 0.5)->velocity.x(), -0.25, 1e-9);
  ASSERT_TRUE(t.arrival_time.has_value());
  EXPECT_NEAR(t.points.back().position.x(), -1.0, 0.03);
}

TEST(RolloutReverse, TurnsByTheSmallerAngleToFaceTheTailAtThePoint) {
  // A point at bearing 135 degrees: tail-first the body turns clockwise by about 45 degrees,
  // where driving forward it turns counter-clockwise by about 135. (About: the unicycle
  // starts backing while it still turns, v = v_max cos(error), and so arcs onto the point;
  // observed -0.90 rad at the end.) A turn the long way round would pass +pi/2.
  const RolloutConfig c = reversing_robot();
  const Vec2 p = 1.0 * Vec2(std::cos(0.75 * kPi), std::sin(0.75 * kPi));
  const Trajectory back = rollout_to_rest(p, c, StartMotion{}, Drive::Reverse);
  ASSERT_TRUE(back.arrival_time.has_value());
  for (const TrajectoryPoint& q : back.points) {
    EXPECT_LE(q.heading, 1e-9) << "t=" << q.time;
    EXPECT_GE(q.heading, -0.5 * kPi) << "t=" << q.time;
    EXPECT_LE(q.velocity.dot(Vec2(std::cos(q.heading), std::sin(q.heading))), 1e-12) << "t=" << q.time;
  }
  EXPECT_NEAR(back.points.back().heading, -0.25 * kPi, 0.15);
  EXPECT_LT((back.points.back().position - p).norm(), 0.03);
  const Trajectory forward = rollout_to_rest(p, c, StartMotion{});
  EXPECT_GT(point_at(forward, 0.5)->heading, 0.2);  // turning counter-clockwise
}

TEST(RolloutReverse, OnlyTheDifferentialDriveReversesAndTheLimitIsValidated) {
  RolloutConfig c = reversing_robot();
  c.model = RobotModel::Holonomic;
  EXPECT_THROW(rollout_to_rest({-1.0, 0.0}, c, StartMotion{}, Drive::Reverse), InvalidInput);
  c = reversing_robot();
  c.max_reverse_speed = -0.1;
  try {
    c.validate();
    ADD_FAILURE() << "no throw";
  } catch (const InvalidConfig& e) {
    EXPECT_NE(std::string(e.what()).find("rollout.max_reverse_speed"), std::string::npos) << e.what();
  }
  // 0: the robot cannot reverse, so a reverse escape never arrives.
  c.max_reverse_speed = 0.0;
  EXPECT_FALSE(rest_arrival({-1.0, 0.0}, c, StartMotion{}, Drive::Reverse).time.has_value());
}

// ---------------------------------------------------------------- caller-owned outputs
// The *_into overloads and the arrival probes the planner calls every cycle (issue 14): the
// same trajectories as the value-returning functions, with no heap allocation once warm.

#include "allocation_counter.hpp"
#include "random_tubes.hpp"

namespace {

using dynamic_gap::testing::CountedAllocations;
using dynamic_gap::testing::kAllocationCounterAvailable;

void expect_same(const Trajectory& a, const Trajectory& b) {
  ASSERT_EQ(a.points.size(), b.points.size());
  for (std::size_t k = 0; k < a.points.size(); ++k) {
    // Bitwise: the overloads must not change a single rounding.
    EXPECT_EQ(a.points[k].time, b.points[k].time) << k;
    EXPECT_EQ(a.points[k].position, b.points[k].position) << k;
    EXPECT_EQ(a.points[k].heading, b.points[k].heading) << k;
    EXPECT_EQ(a.points[k].velocity, b.points[k].velocity) << k;
  }
  EXPECT_EQ(a.source, b.source);
  EXPECT_EQ(a.index, b.index);
  EXPECT_EQ(a.arrival_time, b.arrival_time);
  EXPECT_EQ(a.arrival_segment, b.arrival_segment);
}

}  // namespace

TEST(RolloutInto, ReusedTrajectoryAndProbesGiveTheValueFunctionsResults) {
  std::mt19937 rng(14);
  Trajectory reused;  // one output for every call: nothing of a previous call may leak
  std::vector<GapGoal> goals;
  for (int trial = 0; trial < 300; ++trial) {
    const GapTube tube = dynamic_gap::testing::random_tube(rng);
    const RolloutConfig c = dynamic_gap::testing::random_robot(rng);
    const StartMotion start = dynamic_gap::testing::random_start(rng);
    const std::optional<Vec2> waypoint =
        trial % 3 == 0 ? std::nullopt : std::optional<Vec2>(Vec2(3.0, 2.0 * (trial % 5) - 4.0));
    SCOPED_TRACE(trial);
    const bool placed = place_tube_goals(tube, waypoint, goals);
    bool throws = false;
    try {
      (void)rollout_tube(tube, c, waypoint);
    } catch (const InvalidInput&) {
      throws = true;
    }
    ASSERT_EQ(placed, !throws);
    if (!placed) continue;
    rollout_tube_into(tube, goals, c, reused);
    expect_same(reused, rollout_tube(tube, c, waypoint));
    rollout_tube_into(tube, goals, c, reused, start);
    expect_same(reused, rollout_tube(tube, goals, c, start));
    const Trajectory to_goal = rollout_tube_to_goal(tube, c, waypoint, start);
    const RolloutArrival probe = tube_arrival(tube, goals, c, start);
    EXPECT_EQ(probe.time, to_goal.arrival_time);
    EXPECT_EQ(probe.segment, to_goal.arrival_segment);

    const GapGoal& g = goals[0];
    rollout_goal_into(g, c, reused, start);
    expect_same(reused, rollout_goal(g, c, start));
    rollout_ungap_into(g, c, reused);
    expect_same(reused, rollout_ungap(g, c));
    EXPECT_EQ(ungap_arrival(g, c, start).time, rollout_ungap(g, c, start).arrival_time);
    rollout_to_rest_into(g.position, c, reused);
    expect_same(reused, rollout_to_rest(g.position, c));
    EXPECT_EQ(rest_arrival(g.position, c, start).time,
              rollout_to_rest(g.position, c, start).arrival_time);
    idle_trajectory_into(c, reused);
    expect_same(reused, idle_trajectory(c));
  }
}

TEST(RolloutInto, NoHeapAllocationWithAWarmTrajectory) {
  if (!kAllocationCounterAvailable) GTEST_SKIP() << "AddressSanitizer owns malloc";
  std::mt19937 rng(3);
  std::vector<GapTube> tubes;
  while (tubes.size() < 20) {
    GapTube t = dynamic_gap::testing::random_tube(rng);
    std::vector<GapGoal> goals;
    if (place_tube_goals(t, Vec2(3.0, 0.0), goals)) tubes.push_back(t);
  }
  RolloutConfig c;
  const StartMotion start{Vec2(0.2, 0.1), 0.1};
  for (RobotModel model : {RobotModel::Holonomic, RobotModel::DifferentialDrive}) {
    c.model = model;
    Trajectory out;
    std::vector<GapGoal> goals;
    goals.reserve(8);
    out.points.reserve(64);
    {
      // The value-returning path, as the planner calls it today, allocates.
      CountedAllocations counted;
      (void)rollout_tube(tubes[0], c, Vec2(3.0, 0.0));
      EXPECT_GT(counted.count(), 0);
    }
    CountedAllocations counted;
    for (const GapTube& t : tubes) {
      ASSERT_TRUE(place_tube_goals(t, Vec2(3.0, 0.0), goals));
      rollout_tube_into(t, goals, c, out);
      rollout_tube_into(t, goals, c, out, start);
      (void)tube_arrival(t, goals, c, start);
      (void)ungap_arrival(goals.back(), c, start);
      rollout_ungap_into(goals.back(), c, out);
      (void)rest_arrival(Vec2(1.0, 0.5), c, start);
      rollout_to_rest_into(Vec2(1.0, 0.5), c, out);
      rollout_goal_into(goals.back(), c, out);
      idle_trajectory_into(c, out);
    }
    EXPECT_EQ(counted.count(), 0);
  }
}
