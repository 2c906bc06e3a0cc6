// Tests of ego motion: exact twist integration (arc chord), frame change, and the inertial
// acceleration derived from successive body twists.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "dynamic_gap/ego_motion.hpp"
#include "dynamic_gap/errors.hpp"

using namespace dynamic_gap;

namespace {

/// Displacement under a constant body twist by RK4 on (x, y, theta), independent of the
/// closed form.
Displacement rk4_twist(const Vec2& v, double w, double dt, int steps = 2000) {
  auto f = [&](const Eigen::Vector3d& s) {
    const double c = std::cos(s(2)), sn = std::sin(s(2));
    return Eigen::Vector3d(c * v.x() - sn * v.y(), sn * v.x() + c * v.y(), w);
  };
  Eigen::Vector3d s = Eigen::Vector3d::Zero();
  const double h = dt / steps;
  for (int k = 0; k < steps; ++k) {
    const Eigen::Vector3d k1 = f(s), k2 = f(s + 0.5 * h * k1), k3 = f(s + 0.5 * h * k2),
                          k4 = f(s + h * k3);
    s += h / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  return {s.head<2>(), s(2)};
}

}  // namespace

TEST(EgoMotion, TurningRobotMovesAlongTheArcChord) {
  // Forward speed v = 1 m/s, omega = 0.5 rad/s for 2 s: a 1 rad arc of radius 2 m.
  // Centre at (0, 2); end point (r sin 1, r (1 - cos 1)); chord 2 r sin(0.5).
  const Displacement d = integrate_twist({1.0, 0.0}, 0.5, 2.0);
  EXPECT_NEAR(d.rotation, 1.0, 1e-15);
  EXPECT_NEAR(d.translation.x(), 2.0 * std::sin(1.0), 1e-12);
  EXPECT_NEAR(d.translation.y(), 2.0 * (1.0 - std::cos(1.0)), 1e-12);
  EXPECT_NEAR(d.translation.norm(), 4.0 * std::sin(0.5), 1e-12);
  // The chord leaves at half the turn angle.
  EXPECT_NEAR(std::atan2(d.translation.y(), d.translation.x()), 0.5, 1e-12);
}

TEST(EgoMotion, RightTurnIsTheMirrorImage) {
  const Displacement l = integrate_twist({0.7, 0.0}, 0.9, 1.3);
  const Displacement r = integrate_twist({0.7, 0.0}, -0.9, 1.3);
  EXPECT_NEAR(r.translation.x(), l.translation.x(), 1e-14);
  EXPECT_NEAR(r.translation.y(), -l.translation.y(), 1e-14);
  EXPECT_NEAR(r.rotation, -l.rotation, 1e-15);
}

TEST(EgoMotion, StraightLineAndPureRotation) {
  const Displacement s = integrate_twist({0.4, -0.3}, 0.0, 2.5);
  EXPECT_DOUBLE_EQ(s.translation.x(), 1.0);
  EXPECT_DOUBLE_EQ(s.translation.y(), -0.75);
  EXPECT_EQ(s.rotation, 0.0);
  const Displacement p = integrate_twist(Vec2::Zero(), -2.0, 0.3);
  EXPECT_EQ(p.translation.norm(), 0.0);
  EXPECT_NEAR(p.rotation, -0.6, 1e-15);
}

TEST(EgoMotion, MatchesRk4ForHolonomicTwistsAcrossTheSeriesSwitch) {
  // Includes turn angles either side of the 1e-6 switch to the series, and large turns.
  const Vec2 v(1.3, -0.6);
  for (double th : {1e-9, 0.99e-6, 1.01e-6, 1e-3, 0.2, 1.5, 3.0, 6.0}) {
    const double dt = 0.5, w = th / dt;
    const Displacement d = integrate_twist(v, w, dt);
    const Displacement ref = rk4_twist(v, w, dt);
    SCOPED_TRACE("turn " + std::to_string(th));
    EXPECT_NEAR((d.translation - ref.translation).norm(), 0.0, 1e-12);
    EXPECT_NEAR(d.rotation, ref.rotation, 1e-12);  // RK4's sum of 2000 steps drifts ~1e-13
  }
}

TEST(EgoMotion, ToFrameAfterByHand) {
  // Robot drove 1 m forward and turned left 90 deg. A point at (1, 1) in the start frame is
  // 1 m to its left in the world, i.e. straight ahead of the new heading: (1, 0).
  const Displacement d{{1.0, 0.0}, kPi / 2};
  const Vec2 p = to_frame_after(d, {1.0, 1.0});
  EXPECT_NEAR(p.x(), 1.0, 1e-15);
  EXPECT_NEAR(p.y(), 0.0, 1e-15);
  // The robot's own new position is the origin of the new frame.
  EXPECT_NEAR(to_frame_after(d, d.translation).norm(), 0.0, 1e-15);
}

TEST(EgoMotion, TwoHalfStepsEqualOneStep) {
  // A constant twist is a one-parameter group: composing two half steps gives the full one.
  const Vec2 v(0.9, 0.2);
  const double w = 1.7, dt = 0.6;
  const Displacement full = integrate_twist(v, w, dt);
  const Displacement half = integrate_twist(v, w, dt / 2);
  const Vec2 world(2.0, -1.5);
  const Vec2 once = to_frame_after(full, world);
  const Vec2 twice = to_frame_after(half, to_frame_after(half, world));
  EXPECT_NEAR((once - twice).norm(), 0.0, 1e-13);
}

TEST(EgoMotion, ValidateNamesTheField) {
  EgoMotion e;
  e.linear_velocity = {std::numeric_limits<double>::quiet_NaN(), 0.0};
  try {
    e.validate();
    FAIL();
  } catch (const InvalidInput& ex) {
    EXPECT_NE(std::string(ex.what()).find("ego.linear_velocity"), std::string::npos);
  }
  e.linear_velocity = Vec2::Zero();
  e.angular_velocity = std::numeric_limits<double>::infinity();
  EXPECT_THROW(e.validate(), InvalidInput);
  e.angular_velocity = 0.0;
  e.linear_acceleration = Vec2(0.0, std::numeric_limits<double>::quiet_NaN());
  EXPECT_THROW(e.validate(), InvalidInput);
  e.linear_acceleration = Vec2(1.0, 2.0);
  EXPECT_NO_THROW(e.validate());
}

TEST(EgoAcceleration, CircleAtConstantSpeedIsCentripetal) {
  // v = 1.5 m/s on a circle of radius 3 m (omega = 0.5 rad/s, turning left): |a| = v^2/r
  // = 0.75 m/s^2 pointing at the centre, which in the body frame is at (0, +r).
  const double v = 1.5, r = 3.0, w = v / r;
  EgoAccelerationEstimator est;
  Vec2 a = est.start({v, 0.0}, w);
  for (int k = 0; k < 100; ++k) a = est.update(0.04, {v, 0.0}, w);
  EXPECT_NEAR(a.x(), 0.0, 1e-12);
  EXPECT_NEAR(a.y(), v * v / r, 1e-12);
  // Turning right: the centre, and the acceleration, are on the right.
  EgoAccelerationEstimator right;
  right.start({v, 0.0}, -w);
  for (int k = 0; k < 100; ++k) a = right.update(0.04, {v, 0.0}, -w);
  EXPECT_NEAR(a.y(), -v * v / r, 1e-12);
}

TEST(EgoAcceleration, HolonomicCircleMatchesWorldFrameDifferencing) {
  // Body velocity with a lateral component, constant omega. The world acceleration is
  // obtained by central differences of the world velocity R(theta) v_b and rotated into the
  // body frame; it must match the estimate and have magnitude |v|^2 / r, r = |v| / omega.
  const Vec2 vb(0.8, -0.6);
  const double w = 1.2, t = 0.7, h = 1e-5;
  auto world_vel = [&](double s) { return Vec2(rotation(w * s) * vb); };
  const Vec2 aw = (world_vel(t + h) - world_vel(t - h)) / (2 * h);
  const Vec2 ab = rotation(-w * t) * aw;
  EgoAccelerationEstimator est({0.0});
  est.start(vb, w);
  const Vec2 a = est.update(0.05, vb, w);
  EXPECT_NEAR((a - ab).norm(), 0.0, 1e-8);
  EXPECT_NEAR(a.norm(), vb.squaredNorm() / (vb.norm() / w), 1e-12);
}

TEST(EgoAcceleration, SpeedingUpWhileTurning) {
  // v_b = (k t, 0), omega constant: true a_b(t) = (k, omega k t). The estimate from samples
  // at t - dt and t (no low-pass) is exact at the midpoint t - dt/2.
  const double k = 0.8, w = 0.6, dt = 0.05;
  EgoAccelerationEstimator est({0.0});
  est.start({0.0, 0.0}, w);
  Vec2 a;
  for (int i = 1; i <= 20; ++i) a = est.update(dt, {k * i * dt, 0.0}, w);
  const double t_mid = 20 * dt - dt / 2;
  EXPECT_NEAR(a.x(), k, 1e-12);
  EXPECT_NEAR(a.y(), w * k * t_mid, 1e-12);
}

TEST(EgoAcceleration, LowPassStepResponse) {
  // raw jumps from 0 to 2 m/s^2 along x at the first update (v = 2 t): after n updates the
  // filtered value is 2 (1 - (1 - alpha)^n), alpha = dt / (tau + dt).
  const double tau = 0.1, dt = 0.01, alpha = dt / (tau + dt);
  EgoAccelerationEstimator est({tau});
  est.start(Vec2::Zero(), 0.0);
  Vec2 a;
  for (int n = 1; n <= 30; ++n) {
    a = est.update(dt, {2.0 * n * dt, 0.0}, 0.0);
    EXPECT_NEAR(a.x(), 2.0 * (1.0 - std::pow(1.0 - alpha, n)), 1e-12) << n;
  }
  EXPECT_NEAR(a.y(), 0.0, 1e-15);
  EXPECT_NEAR(est.acceleration().x(), a.x(), 0.0);
}

TEST(EgoAcceleration, UpdateWithoutStartAndReset) {
  EgoAccelerationEstimator est;
  // The first sample only starts the estimator (steady-turn guess omega x v).
  Vec2 a = est.update(0.1, {1.0, 0.0}, 0.5);
  EXPECT_NEAR(a.y(), 0.5, 1e-15);
  est.update(0.1, {3.0, 0.0}, 0.5);
  est.reset();
  EXPECT_EQ(est.acceleration().norm(), 0.0);
  // After reset the next sample restarts: no jump from the stale previous velocity.
  a = est.update(0.1, {0.0, 0.0}, 0.0);
  EXPECT_EQ(a.norm(), 0.0);
}

TEST(EgoAcceleration, InvalidConfigAndDt) {
  try {
    EgoAccelerationEstimator est({-1.0});
    FAIL();
  } catch (const InvalidConfig& e) {
    EXPECT_STREQ(e.what(),
                 "ego_acceleration.filter_time_constant must be finite and >= 0 (got -1)");
  }
  EXPECT_THROW(EgoAccelerationEstimator({std::numeric_limits<double>::quiet_NaN()}),
               InvalidConfig);
  EgoAccelerationEstimator est;
  est.start(Vec2::Zero(), 0.0);
  for (double dt : {0.0, -0.1, std::numeric_limits<double>::quiet_NaN()}) {
    try {
      est.update(dt, Vec2::Zero(), 0.0);
      FAIL() << dt;
    } catch (const InvalidInput& e) {
      EXPECT_EQ(std::string(e.what()).rfind("dt must be finite and > 0", 0), 0u) << e.what();
    }
  }
}
