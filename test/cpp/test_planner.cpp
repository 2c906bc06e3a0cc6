#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include <complex>
#include <tuple>

#include "config_testing.hpp"
#include "dynamic_gap/errors.hpp"
#include "dynamic_gap/planner.hpp"
#include "planner_loop.hpp"
#include "synthetic_scene.hpp"

using namespace dynamic_gap;
using dynamic_gap::testing::PlannerLoop;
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
  c.control.max_reverse_velocity = 0.35;
  const PlannerConfig r = c.resolved();
  EXPECT_DOUBLE_EQ(r.rollout.max_reverse_speed, 0.35);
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

TEST(PlannerConfig, GapWidthAndPassDistanceFollowTheRobotRadiusUnlessSet) {
  // detection.min_gap_width = 3 r and rollout.pass_distance = 2.5 r unless set: today's
  // 0.6 m and 0.5 m at the default 0.2 m. They stayed at 0.6 and 0.5 for any robot before.
  PlannerConfig c;
  EXPECT_DOUBLE_EQ(c.resolved().perception.detection.min_gap_width, 0.6);
  EXPECT_DOUBLE_EQ(c.resolved().rollout.pass_distance, 0.5);
  c.robot.radius = 0.3;
  EXPECT_DOUBLE_EQ(c.resolved().perception.detection.min_gap_width, 0.9);
  EXPECT_DOUBLE_EQ(c.resolved().rollout.pass_distance, 0.75);
  EXPECT_DOUBLE_EQ(Planner(c).config().perception.detection.min_gap_width, 0.9);
  EXPECT_DOUBLE_EQ(Planner(c).config().rollout.pass_distance, 0.75);
  // Set explicitly: kept whatever the radius.
  c.perception.detection.min_gap_width = 0.7;
  c.rollout.pass_distance = 0.4;
  EXPECT_DOUBLE_EQ(c.resolved().perception.detection.min_gap_width, 0.7);
  EXPECT_DOUBLE_EQ(c.resolved().rollout.pass_distance, 0.4);
  // Still validated: a negative value names its field.
  c.perception.detection.min_gap_width = -1.0;
  EXPECT_EQ(config_error(c), "detection.min_gap_width must be finite and > 0 (got -1)");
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

// ---------------------------------------------------------------------------------------
// Tracking feedback: the controller follows where the plan says the robot should be now
// [paper: Gap Trajectory Tracking], so an offset from the plan (odometry drift, latency,
// wheel slip) is corrected by the configured gains.

namespace {

std::string model_label(RobotModel m) {
  return m == RobotModel::Holonomic ? "Holonomic" : "DifferentialDrive";
}

PlannerConfig tracking_config(RobotModel model) {
  PlannerConfig c;
  c.robot.model = model;
  return c;
}

/// A room 5.5 x 4 m whose walls are all within range: no gap, so the only candidate is the
/// waypoint trajectory, kept while its corridor stays clear (a gap tube's trajectory is
/// replaced when its gap's tracks change, which would reset the reference).
Scene closed_room() {
  Scene s;
  s.segments = {{{-1.5, -2.0}, {4.0, -2.0}}, {{4.0, -2.0}, {4.0, 2.0}},
                {{4.0, 2.0}, {-1.5, 2.0}}, {{-1.5, 2.0}, {-1.5, -2.0}}};
  return s;
}

/// Goal 3 m straight ahead in the closed room: the plan runs along +x at full speed
/// (0.4 m/s) for the whole 5 s horizon.
PlannerLoop straight_ahead(const PlannerConfig& c) {
  PlannerLoop loop(c, closed_room(), Vec2(3.0, 0.0));
  loop.twist.linear_velocity = {c.robot.max_linear_velocity, 0.0};  // already at plan speed
  return loop;
}

struct OffsetCommand {
  Reference reference;  ///< the plan at 0.2 s (odometry frame = planning frame)
  Command command;      ///< the second cycle's command
  bool switched = true;
};

/// Plans at the origin, then 0.2 s later odometry puts the robot `offset` (x ahead, y left,
/// in the plan's heading frame) and `yaw_offset` away from the plan's reference, moving
/// with the plan's velocity: the second command is the controller's answer to that error.
OffsetCommand command_at_offset(const PlannerConfig& c, const Vec2& offset, double yaw_offset) {
  PlannerLoop loop = straight_ahead(c);
  const PlannerOutput first = loop.cycle();
  OffsetCommand r;
  if (first.status != Status::Ok) return r;
  r.reference = reference_at(first.chosen, 0.2);
  loop.pose = {r.reference.position + rotation(r.reference.heading) * offset,
               r.reference.heading + yaw_offset};
  loop.twist = Command{};
  loop.twist.linear_velocity = rotation(-loop.pose.yaw) * r.reference.velocity;
  loop.time = 0.2;
  const PlannerOutput second = loop.cycle();
  r.command = second.command;
  r.switched = second.switched || second.status != Status::Ok;
  return r;
}

}  // namespace

TEST(PlannerTrackingFeedback, HolonomicGainsActOnTheOffsetFromThePlan) {
  // v = v_ref + position_gain (p_ref - p), omega = omega_ref + heading_gain (theta_ref - theta).
  // 2 cm to the left of the plan: the body velocity is (v_r, -0.02 * position_gain), scaled
  // back to the 0.4 m/s limit (the plan already runs at full speed). Before the fix the
  // lateral part was -0.02 / 0.3 (the chord from the robot to the next sample) for every
  // gain, 0, 1 or 5.
  for (double k : {0.0, 1.0, 5.0}) {
    PlannerConfig c = tracking_config(RobotModel::Holonomic);
    c.control.position_gain = k;
    const OffsetCommand r = command_at_offset(c, Vec2(0.0, 0.02), 0.0);
    ASSERT_FALSE(r.switched) << "k = " << k;
    const double v_r = r.reference.velocity.norm();
    ASSERT_NEAR(v_r, 0.4, 1e-9);
    const Vec2 wanted(v_r, -0.02 * k);
    const Vec2 expected = wanted * std::min(1.0, 0.4 / wanted.norm());
    EXPECT_NEAR(r.command.linear_velocity.x(), expected.x(), 1e-9) << "k = " << k;
    EXPECT_NEAR(r.command.linear_velocity.y(), expected.y(), 1e-9) << "k = " << k;
    EXPECT_NEAR(r.command.angular_velocity, r.reference.yaw_rate, 1e-9) << "k = " << k;
  }
  // Yawed 0.03 rad to the left of the direction of travel: omega = -0.03 * heading_gain.
  for (double k : {0.0, 1.0, 5.0}) {
    PlannerConfig c = tracking_config(RobotModel::Holonomic);
    c.control.heading_gain = k;
    const OffsetCommand r = command_at_offset(c, Vec2::Zero(), 0.03);
    ASSERT_FALSE(r.switched) << "k = " << k;
    EXPECT_NEAR(r.command.angular_velocity, r.reference.yaw_rate - 0.03 * k, 1e-9) << "k = " << k;
  }
}

TEST(PlannerTrackingFeedback, DifferentialDriveGainsActOnTheOffsetFromThePlan) {
  // Kanayama: v = v_r cos(e_th) + gain_x e_x, omega = omega_r + v_r (gain_y e_y + gain_theta
  // sin(e_th)), e in the body frame. Before the fix every e was 0: omega = 0 for a robot 2 cm
  // beside its plan, whatever the gains.
  const auto with = [](void (*set)(ControlConfig&, double), double k) {
    PlannerConfig c = tracking_config(RobotModel::DifferentialDrive);
    set(c.control, k);
    return c;
  };
  // 2 cm left of the plan, aligned: e_y = -0.02.
  for (double k : {0.0, 6.0, 30.0}) {
    const OffsetCommand r = command_at_offset(
        with([](ControlConfig& cc, double g) { cc.gain_y = g; }, k), Vec2(0.0, 0.02), 0.0);
    ASSERT_FALSE(r.switched) << "gain_y = " << k;
    const double v_r = r.reference.velocity.norm();
    ASSERT_NEAR(v_r, 0.4, 1e-9);
    EXPECT_NEAR(r.command.angular_velocity, r.reference.yaw_rate + v_r * k * -0.02, 1e-9)
        << "gain_y = " << k;
    EXPECT_NEAR(r.command.linear_velocity.x(), v_r, 1e-9) << "gain_y = " << k;
  }
  // Yawed 0.03 rad left of the plan's heading: e_th = -0.03.
  for (double k : {0.0, 5.0, 25.0}) {
    const OffsetCommand r = command_at_offset(
        with([](ControlConfig& cc, double g) { cc.gain_theta = g; }, k), Vec2::Zero(), 0.03);
    ASSERT_FALSE(r.switched) << "gain_theta = " << k;
    const double v_r = r.reference.velocity.norm();
    EXPECT_NEAR(r.command.angular_velocity,
                r.reference.yaw_rate + v_r * k * std::sin(-0.03), 1e-9)
        << "gain_theta = " << k;
    EXPECT_NEAR(r.command.linear_velocity.x(), v_r * std::cos(0.03), 1e-9) << "gain_theta = " << k;
  }
  // 3 cm ahead of the plan: e_x = -0.03, the robot slows down by 0.03 * gain_x.
  for (double k : {0.0, 1.0, 5.0}) {
    const OffsetCommand r = command_at_offset(
        with([](ControlConfig& cc, double g) { cc.gain_x = g; }, k), Vec2(0.03, 0.0), 0.0);
    ASSERT_FALSE(r.switched) << "gain_x = " << k;
    const double v_r = r.reference.velocity.norm();
    EXPECT_NEAR(r.command.linear_velocity.x(), v_r - 0.03 * k, 1e-9) << "gain_x = " << k;
  }
}

namespace {

/// The robot's offset from the first plan, sampled after every cycle of a 10 Hz loop in
/// which the robot slips by (0, y0) and yaw0 right after the first command.
struct Deviation {
  double time, lateral, heading;
};

std::vector<Deviation> slip_response(const PlannerConfig& c, double y0, double yaw0,
                                     double duration) {
  constexpr double T = 0.1;
  PlannerLoop loop = straight_ahead(c);
  PlannerOutput out = loop.cycle();
  EXPECT_EQ(out.status, Status::Ok) << out.reason;
  const Trajectory plan = out.chosen;  // planned at the origin: odometry frame
  loop.hold(out.command, T);
  loop.pose.position += rotation(loop.pose.yaw) * Vec2(0.0, y0);
  loop.pose.yaw += yaw0;
  std::vector<Deviation> seen;
  while (loop.time < duration - 1e-9) {
    const Reference ref = reference_at(plan, loop.time);
    const Vec2 e = rotation(-ref.heading) * (loop.pose.position - ref.position);
    seen.push_back({loop.time, e.y(), wrap_angle(loop.pose.yaw - ref.heading)});
    out = loop.cycle();
    EXPECT_EQ(out.status, Status::Ok) << out.reason;
    EXPECT_FALSE(out.switched) << "t = " << loop.time << ": " << out.switch_decision.detail;
    loop.hold(out.command, T);
  }
  return seen;
}

}  // namespace

TEST(PlannerTrackingFeedback, HolonomicSlipDecaysAtTheRateOfTheGains) {
  // Holding v = v_ref + k_p e for T shrinks the lateral error by (1 - k_p T) per cycle, and
  // omega = omega_ref + k_h e_th the heading error by (1 - k_h T): geometric decay at
  // exactly the configured rates. Before the fix the controller steered toward the next
  // trajectory sample instead, at a rate set by the cycle phase (1/0.4 s ... 1/0.1 s).
  for (const auto& [kp, kh] : {std::pair{1.0, 1.0}, std::pair{2.0, 3.0}}) {
    PlannerConfig c = tracking_config(RobotModel::Holonomic);
    c.control.position_gain = kp;
    c.control.heading_gain = kh;
    // Small enough that neither limit binds: the plan runs at the 0.4 m/s limit, so a
    // lateral correction k_p y is scaled back by 1 - (k_p y)^2 / 0.32 (0.1 % here), and the
    // first yaw-rate step k_h yaw0 stays under 2 rad/s^2 * 0.1 s.
    const double y0 = 0.01, yaw0 = 0.05;
    const std::vector<Deviation> seen = slip_response(c, y0, yaw0, 3.0);
    ASSERT_GT(seen.size(), 25u);
    for (std::size_t n = 0; n < seen.size(); ++n) {
      const double lateral = y0 * std::pow(1.0 - kp * 0.1, static_cast<double>(n));
      const double heading = yaw0 * std::pow(1.0 - kh * 0.1, static_cast<double>(n));
      EXPECT_NEAR(seen[n].lateral, lateral, 0.02 * y0) << "k_p " << kp << ", t = " << seen[n].time;
      EXPECT_NEAR(seen[n].heading, heading, 0.02 * yaw0) << "k_h " << kh << ", t = " << seen[n].time;
    }
  }
}

TEST(PlannerTrackingFeedback, DifferentialDriveSlipDecaysAsKanayamasLinearization) {
  // Linearized about a straight line at speed v, Kanayama's law gives the lateral error
  // y'' + v k_th y' + v^2 k_y y = 0 with y(0) = y0, y'(0) = v yaw0 (body yawed away from the
  // line). The 10 Hz loop follows the solution within the discretization error (a few % of
  // y0); before the fix omega was 0 and the robot drifted off along its yawed heading.
  for (const auto& [ky, kth] : {std::pair{6.0, 5.0}, std::pair{12.0, 4.0}}) {
    PlannerConfig c = tracking_config(RobotModel::DifferentialDrive);
    c.control.gain_y = ky;
    c.control.gain_theta = kth;
    const double y0 = 0.02, yaw0 = 0.04, v = c.robot.max_linear_velocity;
    // Roots of s^2 + v k_th s + v^2 k_y (complex when underdamped).
    const std::complex<double> disc = std::sqrt(std::complex<double>(v * v * kth * kth - 4.0 * v * v * ky));
    const std::complex<double> r1 = (-v * kth + disc) / 2.0, r2 = (-v * kth - disc) / 2.0;
    const std::complex<double> a = (v * yaw0 - r2 * y0) / (r1 - r2), b = y0 - a;
    const std::vector<Deviation> seen = slip_response(c, y0, yaw0, 4.0);
    ASSERT_GT(seen.size(), 35u);
    const double t0 = seen.front().time;
    double worst = 0.0;
    for (const Deviation& d : seen) {
      const double s = d.time - t0;
      const double predicted = (a * std::exp(r1 * s) + b * std::exp(r2 * s)).real();
      worst = std::max(worst, std::abs(d.lateral - predicted));
    }
    EXPECT_LT(worst, 0.1 * y0) << "k_y " << ky << ", k_th " << kth;
    // And it has decayed: under a quarter of y0 after 4 s.
    EXPECT_LT(std::abs(seen.back().lateral), 0.25 * y0) << "k_y " << ky << ", k_th " << kth;
  }
}

// ---------------------------------------------------------------------------------------
// The acceleration step uses the time between planning cycles, not a fixed period.

class PlannerRates : public ::testing::TestWithParam<std::tuple<RobotModel, double>> {};

TEST_P(PlannerRates, AccelerationLimitHoldsAtEveryRate) {
  // From rest toward a goal 4 m ahead: with control.control_period = 0.2 s and a 10 Hz
  // loop, the commands used to change by a * 0.2 every 0.1 s: twice the limit.
  const auto [model, rate] = GetParam();
  PlannerConfig c = tracking_config(model);
  PlannerLoop loop(c, closed_room(), Vec2(3.0, 0.0));
  const ControlConfig limits = Planner(c).config().control;  // a copy: the Planner is a temporary
  const double dt = 1.0 / rate;
  double fastest = 0.0;
  for (int k = 0; loop.time < 3.0; ++k) {
    const Command before = loop.twist;
    const PlannerOutput out = loop.cycle();
    ASSERT_EQ(out.status, Status::Ok) << out.reason;
    // The first cycle has no previous one to measure: it assumes control_period.
    const double period = k == 0 ? limits.control_period : dt;
    EXPECT_LE((out.command.linear_velocity - before.linear_velocity).norm(),
              limits.max_linear_acceleration * period + 1e-9)
        << rate << " Hz, cycle " << k;
    EXPECT_LE(std::abs(out.command.angular_velocity - before.angular_velocity),
              limits.max_angular_acceleration * period + 1e-9)
        << rate << " Hz, cycle " << k;
    fastest = std::max(fastest, out.command.linear_velocity.norm());
    loop.hold(out.command, dt);
  }
  EXPECT_GT(fastest, 0.3);  // it did accelerate: the limit was exercised
}

INSTANTIATE_TEST_SUITE_P(
    ModelsAndRates, PlannerRates,
    ::testing::Combine(::testing::Values(RobotModel::Holonomic, RobotModel::DifferentialDrive),
                       ::testing::Values(5.0, 10.0, 20.0)),
    [](const ::testing::TestParamInfo<PlannerRates::ParamType>& info) {
      return model_label(std::get<0>(info.param)) + "_" +
             std::to_string(static_cast<int>(std::get<1>(info.param))) + "Hz";
    });

TEST(PlannerRates, FirstCycleAfterResetOrPauseAssumesTheControlPeriod) {
  // No measurement to go by: the first cycle, the first after reset(), and one after a pause
  // longer than control_period (a stalled loop) all limit the step to a * control_period.
  PlannerConfig c = tracking_config(RobotModel::Holonomic);
  c.control.control_period = 0.15;
  const double step = c.control.max_linear_acceleration * 0.15;
  PlannerLoop loop(c, closed_room(), Vec2(3.0, 0.0));
  PlannerOutput out = loop.cycle();
  ASSERT_EQ(out.status, Status::Ok) << out.reason;
  EXPECT_NEAR(out.command.linear_velocity.norm(), step, 1e-9);
  // 0.05 s later the robot has reached a * 0.05 of it (0.05 m/s); the next step is a * 0.05
  // from there: 0.1 m/s.
  loop.hold(out.command, 0.05);
  out = loop.cycle();
  EXPECT_NEAR(out.command.linear_velocity.norm(), 2.0 * c.control.max_linear_acceleration * 0.05, 1e-9);
  // A 2 s pause at that speed: the next step is a * control_period, not a * 2 s.
  loop.hold(out.command, 2.0);
  const double speed = loop.twist.linear_velocity.norm();
  out = loop.cycle();
  EXPECT_NEAR(out.command.linear_velocity.norm() - speed, step, 1e-9);
  // After reset(): as on the first cycle, from the twist (told to stop for 0.05 s, the
  // robot is 0.05 m/s slower).
  loop.planner.reset();
  loop.hold(Command{}, 0.05);
  const double slower = loop.twist.linear_velocity.norm();
  EXPECT_NEAR(slower, speed - c.control.max_linear_acceleration * 0.05, 1e-9);
  out = loop.cycle();
  EXPECT_NEAR(out.command.linear_velocity.norm(), slower + step, 1e-9);
}

// ---------------------------------------------------------------------------------------
// Odometry that lags the robot (scans and odometry 0.2 s late, a robot base whose twist is
// filtered): the acceleration step starts from the command the robot was given, so the
// commands accelerate and brake at the configured limits. From the lagging twist they
// changed by a * dt relative to a speed of two cycles ago: from rest 0.1, 0.1, 0.1, 0.2,
// 0.2, 0.2, 0.3 m/s (a third of the limit), and braking took three times as long.

class PlannerOdometryLag : public ::testing::TestWithParam<RobotModel> {};

TEST_P(PlannerOdometryLag, AcceleratesAtTheLimitWhenTheTwistLags) {
  // A 10 Hz loop whose command period is the cycle time (every step a * 0.1 s, which the
  // loop's robot follows exactly), odometry two cycles late; the goal 3 m ahead.
  PlannerConfig c = tracking_config(GetParam());
  c.control.control_period = 0.1;
  const double dt = 0.1, step = c.control.max_linear_acceleration * dt, v_max = c.robot.max_linear_velocity;
  PlannerLoop loop(c, closed_room(), Vec2(3.0, 0.0));
  loop.twist_lag = 2;
  std::vector<double> speeds;
  PlannerOutput out;
  for (int k = 0; k < 150; ++k) {
    out = loop.cycle();
    if (out.status == Status::GoalReached) break;
    ASSERT_EQ(out.status, Status::Ok) << "cycle " << k << ": " << out.reason;
    speeds.push_back(out.command.linear_velocity.x());
    loop.hold(out.command, dt);
  }
  ASSERT_EQ(out.status, Status::GoalReached) << out.reason;
  // Accelerating at the limit: 0.1, 0.2, 0.3, 0.4 m/s (braking with a lagging twist:
  // CommandedMotion's tests in test_control.cpp).
  ASSERT_GE(speeds.size(), 4u);
  for (std::size_t k = 0; k < 4; ++k) EXPECT_NEAR(speeds[k], std::min((k + 1) * step, v_max), 1e-6) << "cycle " << k;
}

INSTANTIATE_TEST_SUITE_P(Models, PlannerOdometryLag,
                         ::testing::Values(RobotModel::Holonomic, RobotModel::DifferentialDrive),
                         [](const ::testing::TestParamInfo<RobotModel>& info) { return model_label(info.param); });

// ---------------------------------------------------------------------------------------
// An odometry jump (a wheel slip, an odometry reset, an EKF correction: the pose moves
// while the twist says the robot did not) is not a tracking error: the tracked plan is
// re-anchored, so the robot does not swerve to "correct" it. With the plan anchored to the
// odometry pose, a 0.3 m / 0.2 rad jump made the holonomic robot side-step at 0.3 m/s and
// the differential-drive one turn (bench faults odometry_jumps, seeds 0-4: 33 of 40 trials
// fed back, 35 re-anchored).

class PlannerOdometryJump : public ::testing::TestWithParam<RobotModel> {};

TEST_P(PlannerOdometryJump, IsNotFedBackAsATrackingError) {
  const PlannerConfig c = tracking_config(GetParam());
  PlannerLoop jumped = straight_ahead(c), steady = straight_ahead(c);
  double worst_v = 0.0, worst_w = 0.0, worst_y = 0.0;
  for (int k = 0; k < 25; ++k) {
    if (k == 5) jumped.odometry_jump = {Vec2(0.1, 0.3), 0.2};
    const PlannerOutput a = jumped.cycle(), b = steady.cycle();
    ASSERT_EQ(a.status, Status::Ok) << "cycle " << k << ": " << a.reason;
    ASSERT_EQ(b.status, Status::Ok) << "cycle " << k << ": " << b.reason;
    worst_v = std::max(worst_v, (a.command.linear_velocity - b.command.linear_velocity).norm());
    worst_w = std::max(worst_w, std::abs(a.command.angular_velocity - b.command.angular_velocity));
    jumped.hold(a.command, 0.1);
    steady.hold(b.command, 0.1);
    worst_y = std::max(worst_y, std::abs(jumped.pose.position.y()));
  }
  EXPECT_LT(worst_v, 0.02);
  EXPECT_LT(worst_w, 0.02);
  EXPECT_LT(worst_y, 0.02);
}

INSTANTIATE_TEST_SUITE_P(Models, PlannerOdometryJump,
                         ::testing::Values(RobotModel::Holonomic, RobotModel::DifferentialDrive),
                         [](const ::testing::TestParamInfo<RobotModel>& info) { return model_label(info.param); });

// ---------------------------------------------------------------------------------------
// A new goal (move_base's next goal, a goal moved by its user) replaces the tracked
// trajectory on the next cycle. Kept under the paper's switching rules until it ended or
// collided, the old plan was driven for seconds: toward a goal 3 m ahead at 0.4 m/s, a new
// goal 1 m behind the robot left the command at 0.4 m/s forward for at least four cycles.

class PlannerNewGoal : public ::testing::TestWithParam<RobotModel> {};

TEST_P(PlannerNewGoal, ReplacesTheTrackedTrajectoryAtOnce) {
  const PlannerConfig c = tracking_config(GetParam());
  PlannerLoop loop = straight_ahead(c);
  for (int k = 0; k < 5; ++k) {
    const PlannerOutput out = loop.cycle();
    ASSERT_EQ(out.status, Status::Ok) << out.reason;
    loop.hold(out.command, 0.1);
  }
  const double cruising = loop.twist.linear_velocity.x();
  ASSERT_GT(cruising, 0.3);
  loop.goal = loop.pose.position - Vec2(1.0, 0.0);
  const PlannerOutput out = loop.cycle();
  ASSERT_EQ(out.status, Status::Ok) << out.reason;
  EXPECT_TRUE(out.switched);
  EXPECT_EQ(out.switch_decision.reason, SwitchReason::NewGoal) << out.switch_decision.detail;
  // Braking toward it at once: the step of a * dt = 0.1 m/s points mostly backward (the
  // holonomic one partly sideways): the forward speed drops by more than half of it.
  EXPECT_LT(out.command.linear_velocity.x(), cruising - 0.05);
  // The same goal given again (a global plan re-planned to it) is not a new goal.
  loop.hold(out.command, 0.1);
  const PlannerOutput again = loop.cycle();
  EXPECT_NE(again.switch_decision.reason, SwitchReason::NewGoal) << again.switch_decision.detail;
}

INSTANTIATE_TEST_SUITE_P(Models, PlannerNewGoal,
                         ::testing::Values(RobotModel::Holonomic, RobotModel::DifferentialDrive),
                         [](const ::testing::TestParamInfo<RobotModel>& info) { return model_label(info.param); });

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
