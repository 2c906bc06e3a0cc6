// Tests of gap-point estimation: the closed-form rotating-frame transition against a fine
// RK4 integration of the ODE, the polar measurement covariance, hand-computed predict and
// update steps, convergence on simulated scans (static world and a moving obstacle seen
// from a robot that drives and turns), covariance health, and error reporting.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>

#include "dynamic_gap/ego_motion.hpp"
#include "dynamic_gap/errors.hpp"
#include "dynamic_gap/estimation.hpp"

using namespace dynamic_gap;

namespace {

/// The model written out: p' = v - w x p, v' = -a - w x v, integrated by RK4.
Vec4 rk4_model(Vec4 x, double dt, double w, const Vec2& a, int steps = 4000) {
  auto f = [&](const Vec4& s) {
    const Vec2 p = s.head<2>(), v = s.tail<2>();
    Vec4 d;
    d << v - Vec2(-w * p.y(), w * p.x()), -a - Vec2(-w * v.y(), w * v.x());
    return d;
  };
  const double h = dt / steps;
  for (int k = 0; k < steps; ++k) {
    const Vec4 k1 = f(x), k2 = f(x + 0.5 * h * k1), k3 = f(x + 0.5 * h * k2), k4 = f(x + h * k3);
    x += h / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  return x;
}

/// World pose of a robot holding body twist (v, w) from the origin for t seconds, written
/// by hand: theta = w t, position = int_0^t R(w s) v ds.
struct Pose {
  Vec2 p;
  double th;
};
Pose pose_at(const Vec2& v, double w, double t) {
  const double th = w * t;
  if (std::abs(w) < 1e-12) return {v * t, 0.0};
  const double s = std::sin(th) / w, c = (1.0 - std::cos(th)) / w;
  return {Vec2(s * v.x() - c * v.y(), c * v.x() + s * v.y()), th};
}

Vec2 in_robot_frame(const Pose& pose, const Vec2& world) {
  return rotation(-pose.th) * (world - pose.p);
}

/// Simulates one point (world position q0 + u t) seen at `rate` Hz from a robot holding
/// body twist (v, w); inputs are the exact omega and a_e = w x v (constant twist). Returns
/// the world-velocity error per scan (index 0 = after the first measurement).
struct SimRun {
  std::vector<double> error;  ///< |world_velocity - u| after each scan (m/s)
  GapPointFilter filter;
};
SimRun simulate(const Vec2& q0, const Vec2& u, const Vec2& v, double w, int scans, double rate,
             const EstimationConfig& cfg, std::mt19937* rng, const Vec2& prior_ego_velocity) {
  std::normal_distribution<double> n01(0.0, 1.0);
  auto measure = [&](double t) {
    const Vec2 z = in_robot_frame(pose_at(v, w, t), q0 + u * t);
    if (!rng) return z;
    return polar_point(z.norm() + cfg.range_noise * n01(*rng),
                       bearing_of(z) + cfg.bearing_noise * n01(*rng));
  };
  const double dt = 1.0 / rate;
  const Vec2 a_e(-w * v.y(), w * v.x());  // w x v: centripetal, constant twist
  SimRun run{{}, GapPointFilter(measure(0.0), prior_ego_velocity, cfg)};
  // The ego velocity in the body frame is constant; the point's true world velocity u,
  // expressed in the body frame, rotates with the robot.
  auto err = [&](double t) {
    return (run.filter.world_velocity(v) - rotation(-w * t) * u).norm();
  };
  run.error.push_back(err(0.0));
  for (int k = 1; k < scans; ++k) {
    run.filter.predict(dt, w, a_e);
    run.filter.update(measure(k * dt));
    run.error.push_back(err(k * dt));
  }
  return run;
}

void expect_spd(const Mat4& p, const std::string& where) {
  // Exactly symmetric: the filter symmetrizes after every step.
  ASSERT_EQ((p - p.transpose()).cwiseAbs().maxCoeff(), 0.0) << where << "\n" << p;
  Eigen::SelfAdjointEigenSolver<Mat4> es(p);
  ASSERT_GT(es.eigenvalues().minCoeff(), 0.0) << where << "\n" << p;
}

}  // namespace

TEST(Transition, MatchesRk4OfTheRotatingFrameModel) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  // omega*dt across the 1e-4 switch to the series, up to a fast spin over a long step.
  for (auto [dt, w] : std::vector<std::pair<double, double>>{
           {0.04, 0.0}, {0.04, 1e-6}, {0.04, 2.4e-3}, {0.04, 2.6e-3}, {0.04, 1.0},
           {0.2, -2.0}, {0.5, 5.0}, {1.0, -3.0}}) {
    const Vec2 a(u(rng), u(rng));
    Vec4 x;
    x << u(rng), u(rng), u(rng), u(rng);
    Vec4 input;
    const Mat4 f = transition(dt, w, a, &input);
    const Vec4 ref = rk4_model(x, dt, w, a);
    SCOPED_TRACE("dt " + std::to_string(dt) + " omega " + std::to_string(w));
    EXPECT_LT((f * x + input - ref).norm(), 1e-10 * (1.0 + ref.norm()));
    // F is the Jacobian: the response to each unit state with no input.
    for (int i = 0; i < 4; ++i) {
      const Vec4 e = Vec4::Unit(i);
      EXPECT_LT((f * e - rk4_model(e, dt, w, Vec2::Zero())).norm(), 1e-10);
    }
    // Without an input pointer it still returns F.
    EXPECT_EQ(transition(dt, w, a, nullptr), f);
  }
}

TEST(Transition, EulerStepIsNotGoodEnoughAtHighTurnRate) {
  // The reason for the closed form: one Euler step at omega = 3 rad/s over 0.2 s is off by
  // centimetres, the closed form is not.
  const double dt = 0.2, w = 3.0;
  Vec4 x;
  x << 4.0, 0.0, -1.0, 0.0;
  const Vec4 ref = rk4_model(x, dt, w, Vec2::Zero());
  Vec4 euler = x;
  euler.head<2>() += dt * (x.tail<2>() - Vec2(-w * x(1), w * x(0)));
  euler.tail<2>() += dt * (-Vec2(-w * x(3), w * x(2)));
  Vec4 input;
  const Mat4 f = transition(dt, w, Vec2::Zero(), &input);
  EXPECT_GT((euler - ref).norm(), 0.5);
  EXPECT_LT((f * x + input - ref).norm(), 1e-10);
}

TEST(Transition, StaticPointSeenFromATurningRobot) {
  // Robot at constant twist; a static world point: the model must carry it exactly to where
  // the robot sees it after dt (state from the hand-written pose formula).
  const Vec2 v(1.0, 0.0), q(3.0, 2.0);
  const double w = 0.8, dt = 0.5;
  const Pose p1 = pose_at(v, w, dt);
  Vec4 x;
  x << q, -v;  // at t = 0 the robot is at the origin; v_{s/e} = -v_e
  Vec4 input;
  const Mat4 f = transition(dt, w, Vec2(-w * v.y(), w * v.x()), &input);
  const Vec4 y = f * x + input;
  EXPECT_LT((y.head<2>() - in_robot_frame(p1, q)).norm(), 1e-12);
  EXPECT_LT((y.tail<2>() + v).norm(), 1e-12);  // still -v_e in the new body frame
}

TEST(MeasurementCovariance, PolarNoiseMappedToCartesian) {
  EstimationConfig c;
  c.range_noise = 0.05;
  c.bearing_noise = 0.01;
  const double r = 4.0;
  // Straight ahead: radial = x, tangential = y.
  Mat2 m = measurement_covariance({r, 0.0}, c);
  EXPECT_NEAR(m(0, 0), 0.05 * 0.05, 1e-15);
  EXPECT_NEAR(m(1, 1), r * r * 0.01 * 0.01, 1e-15);
  EXPECT_NEAR(m(0, 1), 0.0, 1e-15);
  // To the left: swapped.
  m = measurement_covariance({0.0, r}, c);
  EXPECT_NEAR(m(0, 0), r * r * 0.01 * 0.01, 1e-15);
  EXPECT_NEAR(m(1, 1), 0.05 * 0.05, 1e-15);
  // Any bearing: the radial direction is an eigenvector with variance sigma_r^2, the
  // tangential one with (r sigma_b)^2; symmetric.
  for (double b : {0.3, 2.0, -2.7}) {
    const Vec2 radial(std::cos(b), std::sin(b)), tangential(-std::sin(b), std::cos(b));
    m = measurement_covariance(r * radial, c);
    EXPECT_NEAR((m * radial - 0.05 * 0.05 * radial).norm(), 0.0, 1e-15);
    EXPECT_NEAR((m * tangential - r * r * 1e-4 * tangential).norm(), 0.0, 1e-15);
    EXPECT_EQ(m(0, 1), m(1, 0));  // exactly: R enters S = HPH^T + R
  }
}

TEST(GapPointFilter, StartsAtMeasurementWithStaticWorldPrior) {
  EstimationConfig c;
  const GapPointFilter f({2.0, -1.0}, {0.5, 0.1}, c);
  EXPECT_EQ(f.position(), Vec2(2.0, -1.0));
  EXPECT_EQ(f.relative_velocity(), Vec2(-0.5, -0.1));
  EXPECT_EQ(f.world_velocity({0.5, 0.1}), Vec2::Zero());
  Mat4 p0 = Mat4::Zero();
  p0.diagonal() << 0.01, 0.01, 1.0, 1.0;  // initial_position_std 0.1, initial_velocity_std 1
  EXPECT_LT((f.covariance() - p0).cwiseAbs().maxCoeff(), 1e-15);
}

TEST(GapPointFilter, PredictCovarianceByHand) {
  // P0 = diag(sp^2, sp^2, sv^2, sv^2): P = F P0 F^T + Q is, per axis and for any omega
  // (isotropic blocks commute with the rotation),
  //   Ppp = sp^2 + sv^2 dt^2 + q dt^3/3,  Ppv = sv^2 dt + q dt^2/2,  Pvv = sv^2 + q dt,
  // since F = [[R, R dt], [0, R]] with R = R(-w dt) and R R^T = I.
  EstimationConfig c;
  c.process_noise = 0.7;
  const double sp2 = 0.01, sv2 = 1.0, q = 0.7, dt = 0.1;
  for (double w : {0.0, 1.5}) {
    GapPointFilter f({3.0, 0.0}, Vec2::Zero(), c);
    f.predict(dt, w, Vec2::Zero());
    const Mat4& p = f.covariance();
    EXPECT_NEAR(p(0, 0), sp2 + sv2 * dt * dt + q * dt * dt * dt / 3, 1e-14);
    EXPECT_NEAR(p(1, 1), p(0, 0), 1e-14);
    EXPECT_NEAR(p(2, 2), sv2 + q * dt, 1e-14);
    const Mat2 expected_pv = (sv2 * dt + q * dt * dt / 2) * Mat2::Identity();
    EXPECT_NEAR((p.block<2, 2>(0, 2) - expected_pv).norm(), 0.0, 1e-14) << w;
    EXPECT_NEAR((p.block<2, 2>(0, 0) - p(0, 0) * Mat2::Identity()).norm(), 0.0, 1e-14) << w;
  }
}

namespace {
/// The filter of the hand-derived updates: at (2, 0) m, closing at 0.3 m/s, sigma_p 0.2 m,
/// range noise 0.1 m, bearing noise 0.02 rad.
GapPointFilter hand_filter() {
  EstimationConfig c;
  c.range_noise = 0.1;
  c.bearing_noise = 0.02;
  c.initial_position_std = 0.2;
  return GapPointFilter({2.0, 0.0}, {0.3, 0.0}, c);
}
}  // namespace

TEST(GapPointFilter, UpdateByHand) {
  // With no position-velocity correlation, an update straight ahead blends the x position
  // with weight sp^2 / (sp^2 + sr^2) and leaves the velocity alone.
  GapPointFilter f = hand_filter();
  f.update({2.5, 0.0});
  const double kx = 0.04 / (0.04 + 0.01);
  const double ry = 2.5 * 2.5 * 0.02 * 0.02, ky = 0.04 / (0.04 + ry);
  EXPECT_NEAR(f.position().x(), 2.0 + kx * 0.5, 1e-12);
  EXPECT_NEAR(f.position().y(), 0.0, 1e-15);
  EXPECT_EQ(f.relative_velocity(), Vec2(-0.3, 0.0));
  EXPECT_NEAR(f.covariance()(0, 0), 0.04 * 0.01 / 0.05, 1e-14);
  EXPECT_NEAR(f.covariance()(1, 1), 0.04 * (1.0 - ky), 1e-14);
  EXPECT_NEAR(f.covariance()(2, 2), 1.0, 1e-14);
}

TEST(GapPointFilter, UpdateWithAGivenRangeNoiseByHand) {
  // The scan's range noise replaces the config's: 0.2 m instead of 0.1, so the x gain is
  // 0.04 / (0.04 + 0.04) = 0.5; the bearing's part (y) is unchanged.
  GapPointFilter f = hand_filter();
  f.update({2.5, 0.0}, 0.2);
  const double ry = 2.5 * 2.5 * 0.02 * 0.02, ky = 0.04 / (0.04 + ry);
  EXPECT_NEAR(f.position().x(), 2.25, 1e-12);
  EXPECT_NEAR(f.covariance()(0, 0), 0.02, 1e-14);
  EXPECT_NEAR(f.covariance()(1, 1), 0.04 * (1.0 - ky), 1e-14);
  // The config's own value gives update(z) exactly.
  GapPointFilter a = hand_filter(), b = a;
  a.update({2.5, 0.1});
  b.update({2.5, 0.1}, 0.1);
  EXPECT_EQ(a.state(), b.state());
  EXPECT_EQ(a.covariance(), b.covariance());
}

TEST(GapPointFilter, NoiseFreeStaticWorldStaysExact) {
  // A correct prior and the exact model: a static point seen from a robot driving a circle
  // (1 m/s, 1.2 rad/s) keeps world velocity 0 and the measured position, to round-off.
  const SimRun run = simulate({3.0, 1.0}, Vec2::Zero(), {1.0, 0.0}, 1.2, 100, 25.0, {}, nullptr,
                           {1.0, 0.0});
  for (double e : run.error) EXPECT_LT(e, 1e-9);
  const Pose last = pose_at({1.0, 0.0}, 1.2, 99 / 25.0);
  EXPECT_LT((run.filter.position() - in_robot_frame(last, {3.0, 1.0})).norm(), 1e-9);
}

TEST(GapPointFilter, StaticWorldConvergesFromAWrongPrior) {
  // Robot translating (holonomic: 0.8 m/s forward, 0.3 m/s sideways) and rotating at
  // 0.6 rad/s; the filters start with a prior ego velocity of zero (world velocity error
  // 0.85 m/s) and noisy polar measurements (default noise) at 25 Hz. With process noise
  // 0.001 (a static world) every static point's world velocity is < 0.05 m/s after 50
  // scans. Measured over 400 runs: median 0.016, 95th percentile 0.032, max 0.042 m/s at
  // scan 50; it is below 0.1 m/s for good from scan 13 (median), 20 (95th percentile).
  EstimationConfig c;
  c.process_noise = 0.001;
  const Vec2 v(0.8, 0.3);
  const double w = 0.6;
  const std::vector<Vec2> points{{3.0, 1.0}, {-2.0, 2.5}, {1.0, -4.0}, {4.0, -0.5}};
  double sum = 0.0;
  int count = 0;
  for (int seed = 0; seed < 10; ++seed) {
    std::mt19937 rng(seed);
    for (const Vec2& q : points) {
      const SimRun run = simulate(q, Vec2::Zero(), v, w, 50, 25.0, c, &rng, Vec2::Zero());
      EXPECT_NEAR(run.error.front(), v.norm(), 1e-12);
      EXPECT_LT(run.error.back(), 0.05) << "seed " << seed << " point " << q.transpose();
      sum += run.error.back();
      ++count;
    }
  }
  EXPECT_LT(sum / count, 0.025);
}

TEST(GapPointFilter, StaticWorldHasNoVelocityBiasWithDefaults) {
  // With the default process noise (0.5, tuned for walking people) the velocity of a static
  // point wanders: measured median 0.145, 95th percentile 0.31 m/s per scan at 25 Hz. The
  // estimate must still be unbiased: averaged over scans 50..249 and 20 seeds, the world
  // velocity of a static point seen from a driving, turning robot is ~0 (measured 6e-4).
  const EstimationConfig c;
  const Vec2 v(0.8, 0.3);
  const double w = 0.6, dt = 0.04;
  Vec2 mean = Vec2::Zero();
  int count = 0;
  for (int seed = 0; seed < 20; ++seed) {
    std::mt19937 rng(100 + seed);
    std::normal_distribution<double> n01(0.0, 1.0);
    const Vec2 q(3.0, 1.0);
    auto measure = [&](double t) {
      const Vec2 z = in_robot_frame(pose_at(v, w, t), q);
      return polar_point(z.norm() + c.range_noise * n01(rng),
                         bearing_of(z) + c.bearing_noise * n01(rng));
    };
    GapPointFilter f(measure(0.0), Vec2::Zero(), c);
    for (int k = 1; k < 250; ++k) {
      f.predict(dt, w, Vec2(-w * v.y(), w * v.x()));
      f.update(measure(k * dt));
      // World velocity in world axes, so that averaging over a turning robot is meaningful.
      if (k >= 50) mean += rotation(w * k * dt) * f.world_velocity(v), ++count;
    }
  }
  mean /= count;
  EXPECT_LT(mean.norm(), 0.01) << mean.transpose();
}

TEST(GapPointFilter, MovingObstacleConvergesToItsVelocity) {
  // An obstacle walking at 1.0 m/s in the world (-0.6, 0.8), seen from a robot driving a
  // circle (0.5 m/s, -0.8 rad/s). Filters start with the static-world prior (error 1 m/s).
  EstimationConfig c;  // defaults: process_noise 0.1 suits walking people
  const Vec2 u(-0.6, 0.8), v(0.5, 0.0);
  const double w = -0.8;
  // Noise-free: the model is exact, the error decays to nothing (measured: < 0.05 m/s from
  // scan 6, < 0.01 from scan 8, 7e-8 at scan 50).
  const SimRun clean = simulate({4.0, -1.0}, u, v, w, 100, 25.0, c, nullptr, v);
  EXPECT_NEAR(clean.error.front(), 1.0, 1e-12);
  EXPECT_LT(clean.error[6], 0.05);
  EXPECT_LT(clean.error[12], 0.01);
  EXPECT_LT(clean.error.back(), 1e-9);
  // Noisy (default noise): measured median 0.14, 95th percentile 0.30 m/s per scan after 50
  // scans. Mean error over scans 50..99 and 20 seeds below 0.2 m/s, and the time-averaged
  // velocity (world axes) within 0.01 m/s of the truth (measured 0.16 and 7e-4).
  double sum = 0.0;
  Vec2 mean = Vec2::Zero();
  int count = 0;
  for (int seed = 0; seed < 20; ++seed) {
    std::mt19937 rng(seed);
    const SimRun run = simulate({4.0, -1.0}, u, v, w, 100, 25.0, c, &rng, v);
    for (int k = 50; k < 100; ++k, ++count) sum += run.error[k];
  }
  EXPECT_LT(sum / count, 0.2);
  count = 0;
  for (int seed = 0; seed < 20; ++seed) {
    std::mt19937 rng(50 + seed);
    std::normal_distribution<double> n01(0.0, 1.0);
    auto measure = [&](double t) {
      const Vec2 z = in_robot_frame(pose_at(v, w, t), Vec2(4.0, -1.0) + u * t);
      return polar_point(z.norm() + c.range_noise * n01(rng),
                         bearing_of(z) + c.bearing_noise * n01(rng));
    };
    GapPointFilter f(measure(0.0), v, c);
    for (int k = 1; k < 150; ++k) {
      f.predict(0.04, w, Vec2(-w * v.y(), w * v.x()));
      f.update(measure(k * 0.04));
      if (k >= 50) mean += rotation(w * k * 0.04) * f.world_velocity(v), ++count;
    }
  }
  mean /= count;
  EXPECT_LT((mean - u).norm(), 0.01) << mean.transpose();
}

TEST(GapPointFilter, WithEstimatedEgoAcceleration) {
  // The pipeline's way: a_e from EgoAccelerationEstimator fed the odometry twist. The robot
  // speeds up from rest along a left curve (v_b = (0.5 t, 0), omega = 0.8 rad/s); a static
  // point must keep world velocity ~0. Noise-free; the model holds a_e over each step, so
  // the residual error is the discretisation of a varying input (measured 5e-5 m/s).
  const double w = 0.8, k = 0.5, dt = 0.04;
  // World pose by RK4 on (x, y, theta) with v_b(t) = (k t, 0).
  auto deriv = [&](double t, const Eigen::Vector3d& s) {
    return Eigen::Vector3d(k * t * std::cos(s(2)), k * t * std::sin(s(2)), w);
  };
  std::vector<Pose> poses{{Vec2::Zero(), 0.0}};
  Eigen::Vector3d s = Eigen::Vector3d::Zero();
  const int sub = 100;
  for (int i = 0; i < 100; ++i) {
    for (int j = 0; j < sub; ++j) {
      const double t = i * dt + j * dt / sub, h = dt / sub;
      const Eigen::Vector3d k1 = deriv(t, s), k2 = deriv(t + h / 2, s + h / 2 * k1),
                            k3 = deriv(t + h / 2, s + h / 2 * k2), k4 = deriv(t + h, s + h * k3);
      s += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    }
    poses.push_back({s.head<2>(), s(2)});
  }
  const Vec2 q(2.0, 3.0);
  EgoAccelerationEstimator acc({0.0});
  acc.start(Vec2::Zero(), w);
  GapPointFilter f(in_robot_frame(poses[0], q), Vec2::Zero(), {});
  double worst = 0.0;
  for (int i = 1; i <= 100; ++i) {
    const Vec2 vb(k * i * dt, 0.0);
    const Vec2 a = acc.update(dt, vb, w);
    f.predict(dt, w, a);
    f.update(in_robot_frame(poses[i], q));
    worst = std::max(worst, f.world_velocity(vb).norm());
  }
  EXPECT_LT(worst, 1e-3);
  EXPECT_LT(f.world_velocity(Vec2(k * 100 * dt, 0.0)).norm(), 1e-3);
}

TEST(GapPointFilter, CovarianceStaysSymmetricPositiveDefinite) {
  std::mt19937 rng(123);
  std::uniform_real_distribution<double> dt(1e-3, 0.5), w(-3.0, 3.0), acc(-2.0, 2.0),
      range(0.05, 10.0), bearing(-kPi, kPi), coin(0.0, 1.0), logu(-4.0, 1.0);
  for (int trial = 0; trial < 50; ++trial) {
    EstimationConfig c;
    c.process_noise = trial % 5 == 0 ? 0.0 : std::pow(10.0, logu(rng));
    c.range_noise = std::pow(10.0, logu(rng) - 1.0);
    c.bearing_noise = std::pow(10.0, logu(rng) - 1.0);
    c.initial_position_std = std::pow(10.0, logu(rng));
    c.initial_velocity_std = std::pow(10.0, logu(rng));
    GapPointFilter f(polar_point(range(rng), bearing(rng)), {acc(rng), acc(rng)}, c);
    for (int step = 0; step < 400; ++step) {
      const double r = coin(rng);
      if (r < 0.8) f.predict(dt(rng), w(rng), {acc(rng), acc(rng)});
      if (r > 0.1) f.update(polar_point(range(rng), bearing(rng)));
      expect_spd(f.covariance(), "trial " + std::to_string(trial) + " step " +
                                     std::to_string(step));
      ASSERT_TRUE(f.state().allFinite());
    }
  }
}

TEST(GapPointFilter, InvalidConfigNamesFieldAndValue) {
  const std::vector<std::pair<double EstimationConfig::*, std::string>> fields{
      {&EstimationConfig::range_noise, "estimation.range_noise must be finite and > 0"},
      {&EstimationConfig::bearing_noise, "estimation.bearing_noise must be finite and > 0"},
      {&EstimationConfig::initial_position_std,
       "estimation.initial_position_std must be finite and > 0"},
      {&EstimationConfig::initial_velocity_std,
       "estimation.initial_velocity_std must be finite and > 0"},
      {&EstimationConfig::process_noise, "estimation.process_noise must be finite and >= 0"}};
  for (const auto& [field, prefix] : fields) {
    EstimationConfig c;
    c.*field = -1.0;
    try {
      GapPointFilter f(Vec2(1.0, 0.0), Vec2::Zero(), c);
      FAIL() << prefix;
    } catch (const InvalidConfig& e) {
      EXPECT_EQ(std::string(e.what()), prefix + " (got -1)");
    }
    c.*field = std::numeric_limits<double>::infinity();
    EXPECT_THROW(c.validate(), InvalidConfig) << prefix;
  }
  EstimationConfig c;
  c.range_noise = 0.0;
  EXPECT_THROW(c.validate(), InvalidConfig);
  c = EstimationConfig{};
  c.process_noise = 0.0;  // allowed: a perfectly constant-velocity world
  EXPECT_NO_THROW(c.validate());
}

TEST(GapPointFilter, InvalidInputs) {
  GapPointFilter f({1.0, 1.0}, Vec2::Zero(), {});
  for (double dt : {0.0, -0.04, std::numeric_limits<double>::quiet_NaN()}) {
    try {
      f.predict(dt, 0.0, Vec2::Zero());
      FAIL() << dt;
    } catch (const InvalidInput& e) {
      EXPECT_EQ(std::string(e.what()).rfind("dt must be finite and > 0", 0), 0u) << e.what();
    }
  }
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(f.update({nan, 0.0}), InvalidInput);
  for (double noise : {0.0, -0.03, nan, std::numeric_limits<double>::infinity()}) {
    try {
      f.update({1.0, 1.0}, noise);
      FAIL() << noise;
    } catch (const InvalidInput& e) {
      EXPECT_EQ(std::string(e.what()).rfind("range noise must be finite and > 0", 0), 0u)
          << e.what();
    }
  }
  EXPECT_THROW(f.predict(0.04, nan, Vec2::Zero()), InvalidInput);
  EXPECT_THROW(f.predict(0.04, 0.0, Vec2(nan, 0.0)), InvalidInput);
  EXPECT_THROW(GapPointFilter(Vec2(nan, 0.0), Vec2::Zero(), {}), InvalidInput);
  EXPECT_THROW(GapPointFilter(Vec2(1.0, 0.0), Vec2(0.0, nan), {}), InvalidInput);
  // A rejected call leaves the filter untouched.
  EXPECT_EQ(f.position(), Vec2(1.0, 1.0));
  EXPECT_TRUE(f.covariance().allFinite());
}
