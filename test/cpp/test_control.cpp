// Gap trajectory tracking [paper: Gap Trajectory Tracking]: holonomic feedforward +
// feedback with a heading loop; differential drive with Kanayama's law and rotate-in-place.
// Every command is computed as the Planner computes it (track_as_planner): the plan in the
// robot's current frame, tracked at time 0 from the origin.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "dynamic_gap/control.hpp"
#include "dynamic_gap/errors.hpp"
#include "dynamic_gap/rollout.hpp"

using namespace dynamic_gap;

namespace {

Trajectory straight(double speed, double duration, double dt = 0.5) {
  Trajectory t;
  for (double s = 0.0; s <= duration + 1e-9; s += dt)
    t.points.push_back({s, Vec2(speed * s, 0.0), 0.0, Vec2(speed, 0.0)});
  return t;
}

/// Counter-clockwise arc of radius r from the origin, starting along +x.
Trajectory arc(double r, double speed, double angle, double dt = 0.1) {
  Trajectory t;
  const double w = speed / r, duration = angle / w;
  for (double s = 0.0; s <= duration + 1e-9; s += dt) {
    const double a = w * s;
    t.points.push_back(
        {s, Vec2(r * std::sin(a), r * (1.0 - std::cos(a))), a, speed * Vec2(std::cos(a), std::sin(a))});
  }
  return t;
}

ControlConfig config_for(RobotModel m) {
  ControlConfig c;  // 0.4 m/s, 0.8 rad/s, 1.0 m/s^2, 2.0 rad/s^2, 0.2 s
  c.model = m;
  return c;
}

/// Perfect actuation: the body velocity and yaw rate held for one period.
void apply(RobotState& x, const Command& c, double period) {
  const double w = c.angular_velocity;
  Vec2 d = c.linear_velocity * period;
  if (std::abs(w) > 1e-12) {
    const double s = std::sin(w * period) / w, k = (1.0 - std::cos(w * period)) / w;
    const Vec2& v = c.linear_velocity;
    d = Vec2(s * v.x() - k * v.y(), k * v.x() + s * v.y());
  }
  x.position += rotation(x.yaw) * d;
  x.yaw = wrap_angle(x.yaw + w * period);
  x.velocity = c.linear_velocity;
  x.angular_velocity = w;
}

/// What the Planner does every cycle: the plan re-expressed in the robot's current frame from
/// its own time base (remaining_in_robot_frame), tracked at time 0 from the origin with the
/// measured twist. `x` is the robot's state in the planning frame.
Command track_as_planner(const Trajectory& plan, double t, const RobotState& x, const ControlConfig& cfg) {
  RobotState body;
  body.velocity = x.velocity;
  body.angular_velocity = x.angular_velocity;
  return track(remaining_in_robot_frame(plan, t, x.position, x.yaw), 0.0, body, cfg);
}

/// Every limit, against the state the command was computed from.
void expect_within_limits(const Command& c, const RobotState& x, const ControlConfig& cfg) {
  const double T = cfg.control_period;
  EXPECT_LE(c.linear_velocity.norm(), cfg.max_linear_velocity + 1e-12);
  EXPECT_LE(std::abs(c.angular_velocity), cfg.max_angular_velocity + 1e-12);
  EXPECT_LE((c.linear_velocity - x.velocity).norm(), cfg.max_linear_acceleration * T + 1e-12);
  EXPECT_LE(std::abs(c.angular_velocity - x.angular_velocity),
            cfg.max_angular_acceleration * T + 1e-12);
  if (cfg.model == RobotModel::DifferentialDrive) {
    EXPECT_EQ(c.linear_velocity.y(), 0.0);
    EXPECT_GE(c.linear_velocity.x(), -cfg.max_reverse_velocity);
  }
}

/// Closed loop from `x` until `until`; returns the final state; `each` sees (t, state).
template <typename F>
RobotState simulate(const Trajectory& traj, RobotState x, const ControlConfig& cfg, double until,
                    F each) {
  const double T = cfg.control_period;
  for (int k = 0; k * T < until - 1e-9; ++k) {
    const double t = k * T;
    const Command c = track_as_planner(traj, t, x, cfg);
    expect_within_limits(c, x, cfg);
    apply(x, c, T);
    each(t + T, x);
  }
  return x;
}

std::string model_name(const testing::TestParamInfo<RobotModel>& info) {
  return info.param == RobotModel::Holonomic ? "Holonomic" : "DifferentialDrive";
}

}  // namespace

TEST(ControlReference, InterpolatesWithChordVelocity) {
  Trajectory t;
  t.points = {{0.0, {0.0, 0.0}, 0.0, {9.0, 9.0}}, {1.0, {0.4, 0.2}, 0.5, {}}, {2.0, {0.4, 0.2}, 3.0, {}}};
  Reference r = reference_at(t, 0.25);
  EXPECT_NEAR((r.position - Vec2(0.1, 0.05)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((r.velocity - Vec2(0.4, 0.2)).norm(), 0.0, 1e-15);  // not the stored (9, 9)
  EXPECT_NEAR(r.heading, 0.125, 1e-15);
  EXPECT_NEAR(r.yaw_rate, 0.5, 1e-15);
  // Across +/-pi the heading turns the short way: 0.5 -> 3.0 is +2.5 rad.
  r = reference_at(t, 1.5);
  EXPECT_NEAR(r.heading, 1.75, 1e-12);
  // Past the end (and before the start): the end point, at rest.
  r = reference_at(t, 7.0);
  EXPECT_EQ(r.position, Vec2(0.4, 0.2));
  EXPECT_EQ(r.velocity, Vec2::Zero());
  EXPECT_EQ(r.yaw_rate, 0.0);
  EXPECT_EQ(reference_at(t, -1.0).position, Vec2::Zero());
  EXPECT_THROW(reference_at(Trajectory{}, 0.0), InvalidInput);
}

TEST(ControlReference, RemainingPlanStartsWhereThePlanSaysTheRobotShouldBe) {
  // Straight at 0.3 m/s along +x, samples every 0.5 s. At 0.7 s the plan is at (0.21, 0);
  // a robot at (0.2, 0.05) yawed 0.1 rad sees that point at R(-0.1) (0.01, -0.05), not at
  // its own origin (the Planner made it the origin before, so no error was ever fed back).
  const Trajectory plan = straight(0.3, 5.0);
  const Trajectory now = remaining_in_robot_frame(plan, 0.7, Vec2(0.2, 0.05), 0.1);
  ASSERT_EQ(now.points.size(), 1u + 9u);  // the reference, then the samples at 1.0 ... 5.0 s
  EXPECT_EQ(now.points[0].time, 0.0);
  EXPECT_NEAR((now.points[0].position - rotation(-0.1) * Vec2(0.01, -0.05)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(now.points[0].heading, -0.1, 1e-12);
  EXPECT_NEAR((now.points[0].velocity - rotation(-0.1) * Vec2(0.3, 0.0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(now.points[1].time, 0.3, 1e-12);
  EXPECT_NEAR((now.points[1].position - rotation(-0.1) * Vec2(0.1, -0.05)).norm(), 0.0, 1e-12);
  // Past the end: the last point alone, at rest; empty stays empty.
  const Trajectory after = remaining_in_robot_frame(plan, 9.0, Vec2::Zero(), 0.0);
  ASSERT_EQ(after.points.size(), 1u);
  EXPECT_NEAR((after.points[0].position - Vec2(1.5, 0.0)).norm(), 0.0, 1e-12);
  EXPECT_EQ(after.points[0].velocity, Vec2::Zero());
  EXPECT_TRUE(remaining_in_robot_frame(Trajectory{}, 0.0, Vec2::Zero(), 0.0).empty());
}

TEST(Control, ValidateNamesTheField) {
  ControlConfig c;
  c.control_period = -0.1;
  try {
    c.validate();
    FAIL() << "expected InvalidConfig";
  } catch (const InvalidConfig& e) {
    EXPECT_NE(std::string(e.what()).find("control.control_period must be > 0 (got -0.1)"),
              std::string::npos);
  }
  c = ControlConfig{};
  c.rotate_in_place_angle = 4.0;
  EXPECT_THROW(track(straight(0.3, 5), 0.0, RobotState{}, c), InvalidConfig);
  c = ControlConfig{};
  c.max_reverse_velocity = -0.2;
  try {
    c.validate();
    FAIL() << "expected InvalidConfig";
  } catch (const InvalidConfig& e) {
    EXPECT_NE(std::string(e.what()).find("control.max_reverse_velocity must be >= 0 (got -0.2)"),
              std::string::npos) << e.what();
  }
}

TEST(ControlHolonomic, FeedforwardPlusProportionalFeedbackInTheBodyFrame) {
  ControlConfig c = config_for(RobotModel::Holonomic);
  c.max_linear_acceleration = 10.0;  // no acceleration limit in this step
  c.heading_gain = 0.0;              // no turning: the body frame is the start yaw
  // Robot at (1.0, 0.1) facing +y, moving the reference along +x at 0.3 m/s; at t = 2 the
  // reference is at (0.6, 0): world command (0.3, 0) + 1.0 * (-0.4, -0.1) = (-0.1, -0.1),
  // which in a body frame rotated by +90 degrees is (-0.1, 0.1).
  RobotState x;
  x.position = {1.0, 0.1};
  x.yaw = kPi / 2;
  const Command cmd = track_as_planner(straight(0.3, 5), 2.0, x, c);
  EXPECT_NEAR((cmd.linear_velocity - Vec2(-0.1, 0.1)).norm(), 0.0, 1e-12);
  EXPECT_EQ(cmd.angular_velocity, 0.0);
}

TEST(ControlHolonomic, HeadingLoopTurnsTowardTheDirectionOfTravel) {
  // A trajectory along +y (heading pi/2), robot facing +x: omega = 1.0 * pi/2, limited to
  // the acceleration step 2.0 * 0.2 = 0.4 rad/s from rest. The original commanded 0.
  Trajectory t;
  for (int k = 0; k <= 10; ++k) t.points.push_back({0.5 * k, Vec2(0.0, 0.15 * k), kPi / 2, Vec2(0.0, 0.3)});
  const Command cmd = track_as_planner(t, 0.0, RobotState{}, config_for(RobotModel::Holonomic));
  EXPECT_NEAR(cmd.angular_velocity, 0.4, 1e-12);
  EXPECT_GT(cmd.linear_velocity.y(), 0.0);
}

TEST(ControlDifferentialDrive, RotatesInPlaceWhenTheTargetIsBehind) {
  // The reference runs along -x; the robot faces +x: v = 0, omega ramps to +0.8 rad/s.
  Trajectory t;
  for (int k = 0; k <= 10; ++k) t.points.push_back({0.5 * k, Vec2(-0.15 * k, 0.0), kPi, Vec2(-0.3, 0.0)});
  const ControlConfig c = config_for(RobotModel::DifferentialDrive);
  RobotState x;
  Command cmd = track_as_planner(t, 0.0, x, c);
  EXPECT_EQ(cmd.linear_velocity, Vec2::Zero());
  EXPECT_NEAR(cmd.angular_velocity, 0.4, 1e-12);  // 2.0 rad/s^2 * 0.2 s
  x.angular_velocity = 0.4;
  cmd = track_as_planner(t, 0.0, x, c);
  EXPECT_NEAR(cmd.angular_velocity, 0.8, 1e-12);
  // Once facing the reference it drives.
  x = RobotState{};
  x.yaw = kPi;
  x.velocity = {0.3, 0.0};
  cmd = track_as_planner(t, 1.0, x, c);
  EXPECT_GT(cmd.linear_velocity.x(), 0.2);
}

TEST(ControlDifferentialDrive, SlowsDownToKeepTheCurvatureWhenTurnIsSaturated) {
  // Reference 0.3 m ahead and 0.3 m to the left (within 1.2 rad of the nose): Kanayama asks
  // for a large omega; v is scaled by max_angular_velocity / |omega| to keep the arc.
  ControlConfig c = config_for(RobotModel::DifferentialDrive);
  c.max_linear_acceleration = c.max_angular_acceleration = 100.0;
  Trajectory t;
  for (int k = 0; k <= 10; ++k) t.points.push_back({0.5 * k, Vec2(0.3 + 0.15 * k, 0.3), 0.0, Vec2(0.3, 0.0)});
  // At t = 0: e = (0.3, 0.3), e_th = 0, v_r = 0.3: v = 0.3 + 1 * 0.3 = 0.6 -> 0.4,
  // omega = 0.3 * 6 * 0.3 = 0.54: not saturated.
  Command cmd = track_as_planner(t, 0.0, RobotState{}, c);
  EXPECT_NEAR(cmd.linear_velocity.x(), 0.4, 1e-12);
  EXPECT_NEAR(cmd.angular_velocity, 0.54, 1e-12);
  // With the robot yawed -0.5 rad: e = R(0.5) (0.3, 0.3), e_th = 0.5.
  RobotState x;
  x.yaw = -0.5;
  cmd = track_as_planner(t, 0.0, x, c);
  const Vec2 e = rotation(0.5) * Vec2(0.3, 0.3);
  const double v = 0.3 * std::cos(0.5) + e.x(), w = 0.3 * (6.0 * e.y() + 5.0 * std::sin(0.5));
  ASSERT_GT(w, 0.8);
  EXPECT_NEAR(cmd.angular_velocity, 0.8, 1e-12);
  EXPECT_NEAR(cmd.linear_velocity.x(), std::min(v, 0.4) * 0.8 / w, 1e-12);
}

class TrackingModels : public testing::TestWithParam<RobotModel> {};

TEST_P(TrackingModels, ConvergesOnAStraightLine) {
  const ControlConfig c = config_for(GetParam());
  const Trajectory traj = straight(0.3, 12.0);
  RobotState x;
  x.position = {0.0, 0.3};  // 0.3 m to the left of the line, at rest
  double worst_late = 0.0;
  simulate(traj, x, c, 10.0, [&](double t, const RobotState& s) {
    const Reference r = reference_at(traj, t);
    if (t >= 8.0) {
      worst_late = std::max(worst_late, (s.position - r.position).norm());
      EXPECT_LT(std::abs(wrap_angle(s.yaw)), 0.05) << t;
    }
  });
  EXPECT_LT(worst_late, 0.02);
}

TEST_P(TrackingModels, ConvergesOnAQuarterCircleWithinLimits) {
  // r = 1 m at 0.3 m/s: 0.3 rad/s < 0.8, duration (pi/2) / 0.3 = 5.24 s.
  const ControlConfig c = config_for(GetParam());
  const Trajectory traj = arc(1.0, 0.3, kPi / 2);
  double worst_after_start = 0.0;
  const RobotState end = simulate(traj, RobotState{}, c, 8.0, [&](double t, const RobotState& s) {
    if (t >= 2.0 && t <= traj.duration())
      worst_after_start = std::max(worst_after_start, (s.position - reference_at(traj, t).position).norm());
  });
  EXPECT_LT(worst_after_start, 0.05);
  EXPECT_LT((end.position - traj.points.back().position).norm(), 0.03);
  EXPECT_LT(std::abs(wrap_angle(end.yaw - traj.points.back().heading)), 0.1);
}

TEST_P(TrackingModels, AccelerationLimitsHoldStepToStep) {
  // Demanding references: full speed from rest, then a reversal at t = 3 s.
  const ControlConfig c = config_for(GetParam());
  Trajectory traj;
  for (int k = 0; k <= 6; ++k) traj.points.push_back({0.5 * k, Vec2(0.4 * 0.5 * k, 0.0), 0.0, {}});
  for (int k = 1; k <= 6; ++k)
    traj.points.push_back({3.0 + 0.5 * k, Vec2(1.2 - 0.2 * k, 0.3), kPi, {}});
  Command first = track_as_planner(traj, 0.0, RobotState{}, c);
  EXPECT_LE(first.linear_velocity.norm(), 0.2 + 1e-12);  // 1.0 m/s^2 * 0.2 s from rest
  int steps = 0;
  simulate(traj, RobotState{}, c, 8.0, [&](double, const RobotState&) { ++steps; });
  EXPECT_EQ(steps, 40);  // expect_within_limits ran on every one
  // Braking from full speed toward an idle reference: at most 0.2 m/s less per period.
  RobotState fast;
  fast.velocity = {0.4, 0.0};
  Trajectory idle;
  idle.points = {{0.0, Vec2::Zero(), 0.0, {}}};
  const Command brake = track_as_planner(idle, 0.0, fast, c);
  expect_within_limits(brake, fast, c);
  EXPECT_NEAR(brake.linear_velocity.norm(), 0.2, 1e-12);
}

TEST_P(TrackingModels, TracksItsOwnRollout) {
  // The rollout of the same model toward a goal 60 degrees to the left: the tracker follows
  // it closely (for the differential drive, the unicycle rollout is what makes this work).
  RolloutConfig rc;
  rc.model = GetParam();
  GapGoal g;
  g.position = 1.5 * Vec2(std::cos(1.0), std::sin(1.0));
  const Trajectory traj = rollout_goal(g, rc);
  const ControlConfig c = config_for(GetParam());
  double worst = 0.0;
  simulate(traj, RobotState{}, c, traj.duration(), [&](double t, const RobotState& s) {
    worst = std::max(worst, (s.position - reference_at(traj, t).position).norm());
  });
  // Observed 0.041 m (holonomic) and 0.047 m (differential drive): the start-up lag of a
  // robot accelerating at 1 m/s^2 behind a reference already at 0.4 m/s (v^2 / 2a = 0.08 m
  // at most, halved by the feedback).
  EXPECT_LT(worst, 0.06);
}

INSTANTIATE_TEST_SUITE_P(Models, TrackingModels,
                         testing::Values(RobotModel::Holonomic, RobotModel::DifferentialDrive),
                         model_name);

TEST(TrackingMismatch, UnicycleRolloutIsFollowedWhereTheHolonomicPlanIsNot) {
  // The paper's diff-drive failure mode: a holonomic PN line 90 degrees off the nose is
  // tracked by a unicycle that must first turn, so the executed path leaves the planned (and
  // collision-checked) one. The unicycle rollout plans the turn, and is followed closely.
  GapGoal g;
  g.position = {0.0, 1.2};
  const ControlConfig c = config_for(RobotModel::DifferentialDrive);
  double worst[2] = {0.0, 0.0};
  for (RobotModel m : {RobotModel::Holonomic, RobotModel::DifferentialDrive}) {
    RolloutConfig rc;
    rc.model = m;
    const Trajectory traj = rollout_goal(g, rc);
    double& w = worst[static_cast<int>(m)];
    simulate(traj, RobotState{}, c, traj.duration(), [&](double t, const RobotState& s) {
      w = std::max(w, (s.position - reference_at(traj, t).position).norm());
    });
  }
  // Observed: 0.60 m off the holonomic plan, 0.063 m off the unicycle plan.
  EXPECT_GT(worst[0], 0.3);
  EXPECT_LT(worst[1], 0.08);
}

// ------------------------------------------------------------ reverse (issue 12, item 2)
// A differential-drive escape more than 90 degrees off the nose is driven tail-first: the
// plan's velocity points against its heading. Kanayama's law with a signed reference speed
// v_r < 0 (and |v_r| on the heading term, so that its Lyapunov function still decreases)
// tracks it; the rotate-in-place rule measures the bearing from the tail.

TEST(ControlDifferentialDrive, TracksAStraightReverseReferenceTailFirst) {
  // The reference backs along -x at 0.2 m/s facing +x (heading 0); the default reverse
  // limit, control.max_reverse_velocity, is 0.2 m/s. From rest on the line: e = 0,
  // e_th = 0, v_r = -0.2: v = -0.2 (reachable in one period: 1 m/s^2 * 0.2 s), omega = 0.
  Trajectory traj;
  for (int k = 0; k <= 20; ++k) traj.points.push_back({0.5 * k, Vec2(-0.1 * k, 0.0), 0.0, Vec2(-0.2, 0.0)});
  const ControlConfig c = config_for(RobotModel::DifferentialDrive);
  Command first = track_as_planner(traj, 0.0, RobotState{}, c);
  EXPECT_NEAR(first.linear_velocity.x(), -0.2, 1e-12);
  EXPECT_NEAR(first.angular_velocity, 0.0, 1e-12);
  // From 0.1 m to the left of the line: the robot converges onto it still facing +x, never
  // turning round (a robot that turned in place would end facing pi).
  RobotState x;
  x.position = {0.0, 0.1};
  double worst_late = 0.0, most_yaw = 0.0;
  const double T = c.control_period;
  for (int k = 0; k * T < 8.0 - 1e-9; ++k) {
    const Command cmd = track_as_planner(traj, k * T, x, c);
    EXPECT_GE(cmd.linear_velocity.x(), -0.2 - 1e-12) << k;  // the reverse speed limit
    EXPECT_LE(cmd.linear_velocity.x(), 0.0 + 0.05) << k;     // no forward dash
    EXPECT_LE((cmd.linear_velocity - x.velocity).norm(), c.max_linear_acceleration * T + 1e-12) << k;
    EXPECT_LE(std::abs(cmd.angular_velocity - x.angular_velocity), c.max_angular_acceleration * T + 1e-12) << k;
    apply(x, cmd, T);
    most_yaw = std::max(most_yaw, std::abs(x.yaw));
    if ((k + 1) * T >= 6.0) worst_late = std::max(worst_late, (x.position - reference_at(traj, (k + 1) * T).position).norm());
  }
  EXPECT_LT(most_yaw, 0.3);
  EXPECT_LT(worst_late, 0.03);  // observed 0.021 m (the forward line's test: 0.02 from 0.3 m)
  EXPECT_LT(std::abs(x.yaw), 0.05);
}

TEST(ControlDifferentialDrive, TurnsItsTailTowardAReverseReferenceFarOffIt) {
  // A plan backing along +y at 0.3 m/s with its tail toward +y (heading -pi/2); the robot
  // faces +x. The look-ahead point (0, 0.15) lies at +pi/2 from the nose, -pi/2 from the tail:
  // beyond rotate_in_place_angle either way, so the robot turns in place, clockwise (the
  // tail's way, a quarter turn) at the yaw-acceleration limit, 2 rad/s^2 * 0.2 s.
  Trajectory t;
  for (int k = 0; k <= 10; ++k) t.points.push_back({0.5 * k, Vec2(0.0, 0.15 * k), -0.5 * kPi, Vec2(0.0, 0.3)});
  ControlConfig c = config_for(RobotModel::DifferentialDrive);
  Command cmd = track_as_planner(t, 0.0, RobotState{}, c);
  EXPECT_EQ(cmd.linear_velocity, Vec2::Zero());
  EXPECT_NEAR(cmd.angular_velocity, -0.4, 1e-12);
  // Without reversing (max_reverse_velocity 0) the same plan turns the nose toward it.
  c.max_reverse_velocity = 0.0;
  cmd = track_as_planner(t, 0.0, RobotState{}, c);
  EXPECT_NEAR(cmd.angular_velocity, 0.4, 1e-12);
  // Never a negative speed then, whatever the plan.
  const Trajectory back = [] {
    Trajectory b;
    for (int k = 0; k <= 10; ++k) b.points.push_back({0.5 * k, Vec2(-0.05 * k, 0.0), 0.0, Vec2(-0.1, 0.0)});
    return b;
  }();
  EXPECT_GE(track_as_planner(back, 0.0, RobotState{}, c).linear_velocity.x(), 0.0);
}
