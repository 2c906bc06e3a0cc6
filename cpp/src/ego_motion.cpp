#include "dynamic_gap/ego_motion.hpp"

#include <cmath>

#include "dynamic_gap/errors.hpp"

namespace dynamic_gap {

void EgoMotion::validate() const {
  require_input(linear_velocity.allFinite(), "ego.linear_velocity", "finite",
                linear_velocity.transpose());
  require_input(std::isfinite(angular_velocity), "ego.angular_velocity", "finite",
                angular_velocity);
  if (linear_acceleration) {
    require_input(linear_acceleration->allFinite(), "ego.linear_acceleration", "finite",
                  linear_acceleration->transpose());
  }
  if (pose) {
    require_input(pose->position.allFinite(), "ego.pose.position", "finite", pose->position.transpose());
    require_input(std::isfinite(pose->yaw), "ego.pose.yaw", "finite", pose->yaw);
  }
}

Displacement displacement_between(const Pose2& from, const Pose2& to) {
  return {rotation(-from.yaw) * (to.position - from.position), wrap_angle(to.yaw - from.yaw)};
}

Displacement integrate_twist(const Vec2& velocity, double omega, double dt) {
  const double th = omega * dt;
  // V(th) = [[sin th / th, -(1 - cos th)/th], [(1 - cos th)/th, sin th / th]], the SE(2)
  // left Jacobian; its series is used near th = 0. 1 - cos th is written 2 sin^2(th/2):
  // the subtraction cancels catastrophically for small th (just above the series switch
  // it cost ~1e-10 m per step, see the ego-motion tests), the half-angle form does not.
  double a, b;
  if (std::abs(th) < 1e-6) {
    a = 1.0 - th * th / 6.0;
    b = th / 2.0;
  } else {
    const double h = std::sin(0.5 * th);
    a = std::sin(th) / th;
    b = 2.0 * h * h / th;
  }
  Mat2 v;
  v << a, -b, b, a;
  return {v * velocity * dt, th};
}

Vec2 to_frame_after(const Displacement& d, const Vec2& p) {
  return rotation(-d.rotation) * (p - d.translation);
}

void EgoAccelerationConfig::validate() const {
  require_config(std::isfinite(filter_time_constant) && filter_time_constant >= 0.0,
                 "ego_acceleration.filter_time_constant", "finite and >= 0",
                 filter_time_constant);
}

EgoAccelerationEstimator::EgoAccelerationEstimator(const EgoAccelerationConfig& config)
    : config_(config) {
  config_.validate();
}

void EgoAccelerationEstimator::reset() {
  has_previous_ = false;
  filtered_.setZero();
}

Vec2 EgoAccelerationEstimator::start(const Vec2& velocity, double omega) {
  filtered_ = cross_z(omega, velocity);
  previous_velocity_ = velocity;
  previous_omega_ = omega;
  has_previous_ = true;
  return filtered_;
}

Vec2 EgoAccelerationEstimator::update(double dt, const Vec2& velocity, double omega) {
  require_input(std::isfinite(dt) && dt > 0.0, "dt", "finite and > 0", dt);
  if (!has_previous_) return start(velocity, omega);
  {
    // Both twists are body-frame components; their difference is dv_b/dt and the midpoint
    // values give the transport term omega x v_b.
    const Vec2 mid_v = 0.5 * (velocity + previous_velocity_);
    const double mid_w = 0.5 * (omega + previous_omega_);
    const Vec2 raw = (velocity - previous_velocity_) / dt + cross_z(mid_w, mid_v);
    const double alpha = dt / (config_.filter_time_constant + dt);
    filtered_ += alpha * (raw - filtered_);
  }
  previous_velocity_ = velocity;
  previous_omega_ = omega;
  has_previous_ = true;
  return filtered_;
}

}  // namespace dynamic_gap
