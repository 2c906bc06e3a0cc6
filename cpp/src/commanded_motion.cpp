#include "dynamic_gap/commanded_motion.hpp"

#include <algorithm>
#include <cmath>

namespace dynamic_gap {

namespace {

/// `from` moved toward `to` by at most `step` (a vector norm, as the holonomic limit).
Vec2 toward(const Vec2& from, const Vec2& to, double step) {
  const Vec2 d = to - from;
  const double n = d.norm();
  return n <= step ? to : Vec2(from + d * (step / n));
}

double toward(double from, double to, double step) { return from + std::clamp(to - from, -step, step); }

}  // namespace

EgoMotion CommandedMotion::estimate(const EgoMotion& reported, double period, bool continuing,
                                    const ControlConfig& config) {
  const bool finite = reported.linear_velocity.allFinite() && std::isfinite(reported.angular_velocity);
  if (!finite || !continuing || !estimate_) {
    estimate_ = finite ? std::optional<EgoMotion>(reported) : std::nullopt;
    return reported;
  }
  const double a = config.max_linear_acceleration, alpha = config.max_angular_acceleration;
  const Vec2 followed = toward(estimate_->linear_velocity, command_.linear_velocity, a * period);
  const double turned = toward(estimate_->angular_velocity, command_.angular_velocity, alpha * period);
  EgoMotion e = reported;
  e.linear_velocity = toward(reported.linear_velocity, followed, a * config.odometry_latency);
  e.angular_velocity = toward(reported.angular_velocity, turned, alpha * config.odometry_latency);
  estimate_ = e;
  return e;
}

}  // namespace dynamic_gap
