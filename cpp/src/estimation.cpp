#include "dynamic_gap/estimation.hpp"

#include <Eigen/LU>
#include <cmath>

#include "dynamic_gap/errors.hpp"

namespace dynamic_gap {
namespace {

void require_positive(double v, const char* field) {
  require_config(std::isfinite(v) && v > 0.0, field, "finite and > 0", v);
}

}  // namespace

void EstimationConfig::validate() const {
  require_config(std::isfinite(process_noise) && process_noise >= 0.0,
                 "estimation.process_noise", "finite and >= 0", process_noise);
  require_positive(range_noise, "estimation.range_noise");
  require_positive(bearing_noise, "estimation.bearing_noise");
  require_positive(initial_position_std, "estimation.initial_position_std");
  require_positive(initial_velocity_std, "estimation.initial_velocity_std");
}

Mat2 measurement_covariance(const Vec2& z, const EstimationConfig& c) {
  return measurement_covariance(z, c.range_noise, c);
}

Mat2 measurement_covariance(const Vec2& z, double range_noise, const EstimationConfig& c) {
  const double r = z.norm(), b = bearing_of(z);
  Mat2 j;  // d(x, y) / d(r, beta)
  j << std::cos(b), -r * std::sin(b), std::sin(b), r * std::cos(b);
  const Vec2 var(range_noise * range_noise, c.bearing_noise * c.bearing_noise);
  const Mat2 m = j * var.asDiagonal() * j.transpose();
  return 0.5 * (m + m.transpose());  // the product is symmetric only up to rounding
}

Mat4 transition(double dt, double omega, const Vec2& a, Vec4* input_effect) {
  // In coordinates that do not rotate with the robot (q = R(omega t) p) the model is a
  // double integrator driven by -R(omega t) a_e; rotating back gives, exactly,
  //   p(dt) = R(-w dt) (p0 + v0 dt - M2 a),  v(dt) = R(-w dt) (v0 - M1 a),
  // with M1 = int_0^dt R(w s) ds and M2 = int_0^dt (dt - s) R(w s) ds.
  const double th = omega * dt;
  double m1c, m1s, m2c, m2s;  // M = [[c, -s], [s, c]]
  if (std::abs(th) < 1e-4) {
    m1c = dt * (1.0 - th * th / 6.0);
    m1s = dt * th / 2.0;
    m2c = dt * dt * (0.5 - th * th / 24.0);
    m2s = dt * dt * th / 6.0;
  } else {
    const double w2 = omega * omega;
    m1c = std::sin(th) / omega;
    m1s = (1.0 - std::cos(th)) / omega;
    m2c = (1.0 - std::cos(th)) / w2;
    m2s = (th - std::sin(th)) / w2;
  }
  Mat2 m1, m2;
  m1 << m1c, -m1s, m1s, m1c;
  m2 << m2c, -m2s, m2s, m2c;
  const Mat2 back = rotation(-th);
  Mat4 f = Mat4::Zero();
  f.block<2, 2>(0, 0) = back;
  f.block<2, 2>(0, 2) = back * dt;
  f.block<2, 2>(2, 2) = back;
  if (input_effect) {
    input_effect->head<2>() = -back * m2 * a;
    input_effect->tail<2>() = -back * m1 * a;
  }
  return f;
}

GapPointFilter::GapPointFilter(const Vec2& z, const Vec2& ego_velocity, const EstimationConfig& c)
    : config_(c) {
  config_.validate();
  require_input(z.allFinite(), "measured position", "finite", z.transpose());
  require_input(ego_velocity.allFinite(), "ego velocity", "finite", ego_velocity.transpose());
  x_ << z, -ego_velocity;
  p_.setZero();
  p_.block<2, 2>(0, 0) = Mat2::Identity() * c.initial_position_std * c.initial_position_std;
  p_.block<2, 2>(2, 2) = Mat2::Identity() * c.initial_velocity_std * c.initial_velocity_std;
}

void GapPointFilter::predict(double dt, double omega, const Vec2& a) {
  require_input(std::isfinite(dt) && dt > 0.0, "dt", "finite and > 0", dt);
  require_input(std::isfinite(omega), "omega", "finite", omega);
  require_input(a.allFinite(), "ego acceleration", "finite", a.transpose());
  Vec4 u;
  const Mat4 f = transition(dt, omega, a, &u);
  // White acceleration noise: isotropic, so the rotation of the frame leaves it unchanged.
  const double q = config_.process_noise;
  Mat4 qd = Mat4::Zero();
  qd.block<2, 2>(0, 0) = Mat2::Identity() * q * dt * dt * dt / 3.0;
  qd.block<2, 2>(0, 2) = Mat2::Identity() * q * dt * dt / 2.0;
  qd.block<2, 2>(2, 0) = qd.block<2, 2>(0, 2);
  qd.block<2, 2>(2, 2) = Mat2::Identity() * q * dt;
  x_ = f * x_ + u;
  const Mat4 p = f * p_ * f.transpose() + qd;
  // Symmetrize from a copy: `p_ = 0.5 * (p_ + p_.transpose())` reads entries it has already
  // overwritten (Eigen aliasing) and left P asymmetric (see the covariance property test).
  p_ = 0.5 * (p + p.transpose());
}

void GapPointFilter::update(const Vec2& z) { update(z, config_.range_noise); }

void GapPointFilter::update(const Vec2& z, double range_noise) {
  require_input(z.allFinite(), "measured position", "finite", z.transpose());
  require_input(std::isfinite(range_noise) && range_noise > 0.0, "range noise", "finite and > 0",
                range_noise);
  const Mat2 r = measurement_covariance(z, range_noise, config_);
  // H = [I 0]: the gain is computed from this cycle's prior (the authors' code used the
  // previous cycle's gain).
  const Mat2 s = p_.block<2, 2>(0, 0) + r;
  const Eigen::Matrix<double, 4, 2> k = p_.block<4, 2>(0, 0) * s.inverse();
  x_ += k * (z - x_.head<2>());
  Eigen::Matrix<double, 4, 4> ikh = Mat4::Identity();
  ikh.block<4, 2>(0, 0) -= k;
  const Mat4 p = ikh * p_ * ikh.transpose() + k * r * k.transpose();
  p_ = 0.5 * (p + p.transpose());  // from a copy, as in predict
}

}  // namespace dynamic_gap
