/// Tests of OdometryJumps: a pose farther than the thresholds from where the twist carries
/// the previous one is a jump, returned as the transform J with pose = J * predicted.
/// Expected values by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "dynamic_gap/odometry_jumps.hpp"

using namespace dynamic_gap;

namespace {

ControlConfig thresholds() {
  ControlConfig c;  // 0.1 m, 0.1 rad
  c.odometry_jump_distance = 0.1;
  c.odometry_jump_angle = 0.1;
  return c;
}

EgoMotion twist(double v, double w) {
  EgoMotion e;
  e.linear_velocity = {v, 0.0};
  e.angular_velocity = w;
  return e;
}

constexpr double kMaxInterval = 0.2;

}  // namespace

TEST(OdometryJumps, MotionTheTwistExplainsIsNoJump) {
  OdometryJumps j;
  const ControlConfig c = thresholds();
  EXPECT_FALSE(j.update({Vec2(1.0, 2.0), 0.5}, twist(0.4, 0.0), 0.0, kMaxInterval, c));  // first call
  // Straight at 0.4 m/s along yaw 0.5 for 0.1 s: 0.04 m along (cos 0.5, sin 0.5).
  EXPECT_FALSE(j.update({Vec2(1.0 + 0.04 * std::cos(0.5), 2.0 + 0.04 * std::sin(0.5)), 0.5}, twist(0.4, 0.0), 0.1,
                        kMaxInterval, c));
  // On an arc: v = 0.4, w = 0.8 for 0.1 s from the origin, heading 0: the chord of an arc of
  // radius 0.5 through 0.08 rad ends at (0.5 sin 0.08, 0.5 (1 - cos 0.08)).
  OdometryJumps arc;
  arc.update({Vec2::Zero(), 0.0}, twist(0.4, 0.8), 0.0, kMaxInterval, c);
  EXPECT_FALSE(arc.update({Vec2(0.5 * std::sin(0.08), 0.5 * (1.0 - std::cos(0.08))), 0.08}, twist(0.4, 0.8), 0.1,
                          kMaxInterval, c));
}

TEST(OdometryJumps, AJumpIsReturnedAsTheTransformFromThePredictedPose) {
  OdometryJumps j;
  const ControlConfig c = thresholds();
  j.update({Vec2::Zero(), 0.0}, twist(0.4, 0.0), 0.0, kMaxInterval, c);
  // Predicted (0.04, 0), 0; reported 0.3 m to the left of it and turned by 0.2 rad.
  const Pose2 reported{Vec2(0.04, 0.3), 0.2};
  const auto jump = j.update(reported, twist(0.4, 0.0), 0.1, kMaxInterval, c);
  ASSERT_TRUE(jump);
  const Pose2 back = compose(*jump, {Vec2(0.04, 0.0), 0.0});
  EXPECT_NEAR(back.position.x(), 0.04, 1e-12);
  EXPECT_NEAR(back.position.y(), 0.3, 1e-12);
  EXPECT_NEAR(back.yaw, 0.2, 1e-12);
  // A turn alone, past 0.1 rad, is a jump too; 0.05 m alone is not.
  OdometryJumps turn;
  turn.update({Vec2::Zero(), 0.0}, twist(0.0, 0.0), 0.0, kMaxInterval, c);
  EXPECT_TRUE(turn.update({Vec2::Zero(), 0.15}, twist(0.0, 0.0), 0.1, kMaxInterval, c));
  EXPECT_FALSE(turn.update({Vec2(0.05, 0.0), 0.15}, twist(0.0, 0.0), 0.2, kMaxInterval, c));
}

TEST(OdometryJumps, NothingIsSaidOverAPauseABackwardClockOrNonFiniteInput) {
  OdometryJumps j;
  const ControlConfig c = thresholds();
  j.update({Vec2::Zero(), 0.0}, twist(0.0, 0.0), 0.0, kMaxInterval, c);
  EXPECT_FALSE(j.update({Vec2(1.0, 0.0), 0.0}, twist(0.0, 0.0), 0.5, kMaxInterval, c));  // 0.5 s > 0.2 s
  EXPECT_FALSE(j.update({Vec2(2.0, 0.0), 0.0}, twist(0.0, 0.0), 0.5, kMaxInterval, c));  // no time passed
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(j.update({Vec2(nan, 0.0), 0.0}, twist(0.0, 0.0), 0.6, kMaxInterval, c));
  // After non-finite input there is no previous pose: the next call is a first call.
  EXPECT_FALSE(j.update({Vec2(5.0, 0.0), 0.0}, twist(0.0, 0.0), 0.7, kMaxInterval, c));
}

TEST(OdometryJumps, ComposeAndInverse) {
  const Pose2 a{Vec2(1.0, 2.0), 0.7};
  const Pose2 i = compose(a, inverse(a));
  EXPECT_NEAR(i.position.norm(), 0.0, 1e-12);
  EXPECT_NEAR(i.yaw, 0.0, 1e-12);
  // (1, 0) at 90 degrees, then 1 m ahead: (1, 1).
  const Pose2 b = compose({Vec2(1.0, 0.0), M_PI / 2}, {Vec2(1.0, 0.0), 0.0});
  EXPECT_NEAR(b.position.x(), 1.0, 1e-12);
  EXPECT_NEAR(b.position.y(), 1.0, 1e-12);
}

TEST(OdometryJumps, ThresholdsAreValidated) {
  ControlConfig c;
  c.odometry_jump_angle = 0.0;
  try {
    c.validate();
    FAIL() << "no throw";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("control.odometry_jump_angle"), std::string::npos) << e.what();
  }
}
