/// Tests of CommandedMotion: the robot's velocity from the commands it was given, kept
/// within reach of a twist that may be control.odometry_latency old. Expected values by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "dynamic_gap/commanded_motion.hpp"

using namespace dynamic_gap;

namespace {

/// a = 1 m/s^2, alpha = 2 rad/s^2, latency 0.2 s: the estimate may lie 0.2 m/s and
/// 0.4 rad/s from the twist.
ControlConfig limits() {
  ControlConfig c;
  c.max_linear_acceleration = 1.0;
  c.max_angular_acceleration = 2.0;
  c.odometry_latency = 0.2;
  return c;
}

EgoMotion twist(double vx, double vy, double w) {
  EgoMotion e;
  e.linear_velocity = {vx, vy};
  e.angular_velocity = w;
  return e;
}

Command command(double vx, double vy, double w) {
  Command c;
  c.linear_velocity = {vx, vy};
  c.angular_velocity = w;
  return c;
}

}  // namespace

TEST(CommandedMotion, WithoutAPreviousCycleTheTwistIsAllThereIs) {
  CommandedMotion m;
  const EgoMotion e = m.estimate(twist(0.3, 0.1, 0.5), 0.1, true, limits());
  EXPECT_EQ(e.linear_velocity, Vec2(0.3, 0.1));
  EXPECT_EQ(e.angular_velocity, 0.5);
  // Nor after a pause (not continuing) or reset().
  m.commanded(command(0.0, 0.0, 0.0));
  EXPECT_EQ(m.estimate(twist(0.3, 0.0, 0.0), 0.1, false, limits()).linear_velocity, Vec2(0.3, 0.0));
  m.commanded(command(0.0, 0.0, 0.0));
  m.reset();
  EXPECT_EQ(m.estimate(twist(0.3, 0.0, 0.0), 0.1, true, limits()).linear_velocity, Vec2(0.3, 0.0));
}

TEST(CommandedMotion, TheCommandFollowedWithinTheLimitsAndWithinReachOfTheTwist) {
  CommandedMotion m;
  m.estimate(twist(0.4, 0.0, 0.0), 0.1, true, limits());  // the first cycle: 0.4 m/s
  // Told 0.3 m/s (a step within a * 0.1 s): 0.3, though the late twist still says 0.4.
  m.commanded(command(0.3, 0.0, -0.1));
  EgoMotion e = m.estimate(twist(0.4, 0.0, 0.0), 0.1, true, limits());
  EXPECT_NEAR(e.linear_velocity.x(), 0.3, 1e-12);
  EXPECT_NEAR(e.angular_velocity, -0.1, 1e-12);
  // Told to stop (a refusal): braking at a = 1 m/s^2 for 0.1 s, 0.2; the yaw rate told
  // 1.0 from -0.1: alpha * 0.1 = 0.2 later, 0.1.
  m.commanded(command(0.0, 0.0, 1.0));
  e = m.estimate(twist(0.4, 0.0, 0.0), 0.1, true, limits());
  EXPECT_NEAR(e.linear_velocity.x(), 0.2, 1e-12);
  EXPECT_NEAR(e.angular_velocity, 0.1, 1e-12);
  // Still told to stop, the twist still 0.4: following says 0.1, but a twist at most 0.2 s
  // old allows no less than 0.4 - 1 * 0.2 = 0.2.
  m.commanded(command(0.0, 0.0, 0.1));
  e = m.estimate(twist(0.4, 0.0, 0.0), 0.1, true, limits());
  EXPECT_NEAR(e.linear_velocity.x(), 0.2, 1e-12);
}

TEST(CommandedMotion, TheHolonomicReachIsAVectorNorm) {
  CommandedMotion m;
  m.estimate(twist(0.3, 0.1, 0.0), 0.5, true, limits());
  // Told (0, 0.5) and 0.5 s to get there: followed exactly; then within 0.2 of the twist
  // (0.3, 0.1): the difference (-0.3, 0.4) has norm 0.5, 0.2 of it is (-0.12, 0.16).
  m.commanded(command(0.0, 0.5, 0.0));
  const EgoMotion e = m.estimate(twist(0.3, 0.1, 0.0), 0.5, true, limits());
  EXPECT_NEAR(e.linear_velocity.x(), 0.18, 1e-12);
  EXPECT_NEAR(e.linear_velocity.y(), 0.26, 1e-12);
}

TEST(CommandedMotion, ZeroLatencyTrustsTheTwist) {
  ControlConfig c = limits();
  c.odometry_latency = 0.0;
  CommandedMotion m;
  m.estimate(twist(0.0, 0.0, 0.0), 0.1, true, c);
  m.commanded(command(0.1, 0.0, 0.2));
  const EgoMotion e = m.estimate(twist(0.4, 0.0, 0.7), 0.1, true, c);
  EXPECT_EQ(e.linear_velocity, Vec2(0.4, 0.0));
  EXPECT_EQ(e.angular_velocity, 0.7);
}

TEST(CommandedMotion, ANonFiniteTwistStaysNonFiniteAndIsForgotten) {
  // The planner refuses a non-finite twist; the estimate must not hide it, nor carry it on.
  CommandedMotion m;
  m.estimate(twist(0.2, 0.0, 0.0), 0.1, true, limits());
  m.commanded(command(0.2, 0.0, 0.0));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(m.estimate(twist(nan, 0.0, 0.0), 0.1, true, limits()).linear_velocity.allFinite());
  m.commanded(command(0.0, 0.0, 0.0));
  EXPECT_EQ(m.estimate(twist(0.3, 0.0, 0.0), 0.1, true, limits()).linear_velocity, Vec2(0.3, 0.0));
  EXPECT_FALSE(std::isfinite(m.estimate(twist(0.0, 0.0, nan), 0.1, true, limits()).angular_velocity));
}

TEST(CommandedMotion, OdometryLatencyIsValidated) {
  ControlConfig c;
  c.odometry_latency = -0.1;
  try {
    c.validate();
    FAIL() << "no throw";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("control.odometry_latency"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("-0.1"), std::string::npos) << e.what();
  }
}
