#include "dynamic_gap/odometry_jumps.hpp"

#include <cmath>

namespace dynamic_gap {

Pose2 compose(const Pose2& a, const Pose2& b) {
  return {a.position + rotation(a.yaw) * b.position, wrap_angle(a.yaw + b.yaw)};
}

Pose2 inverse(const Pose2& a) { return {-(rotation(-a.yaw) * a.position), wrap_angle(-a.yaw)}; }

namespace {

/// The motion of holding body twist (v, w) for dt: the exact SE(2) exponential.
Pose2 held_motion(const Vec2& v, double w, double dt) {
  const double th = w * dt;
  const double a = std::abs(th) < 1e-9 ? 1.0 - th * th / 6.0 : std::sin(th) / th;
  const double b = std::abs(th) < 1e-9 ? th / 2.0 : (1.0 - std::cos(th)) / th;
  return {dt * Vec2(a * v.x() - b * v.y(), b * v.x() + a * v.y()), th};
}

bool finite(const Pose2& p) { return p.position.allFinite() && std::isfinite(p.yaw); }
bool finite(const EgoMotion& e) { return e.linear_velocity.allFinite() && std::isfinite(e.angular_velocity); }

}  // namespace

std::optional<Pose2> OdometryJumps::update(const Pose2& pose, const EgoMotion& twist, double time,
                                           double max_interval, const ControlConfig& config) {
  if (!finite(pose) || !finite(twist) || !std::isfinite(time)) {
    previous_.reset();
    return std::nullopt;
  }
  const std::optional<Sample> before = previous_;
  previous_ = Sample{pose, twist, time};
  if (!before) return std::nullopt;
  const double dt = time - before->time;
  if (!(dt > 0.0) || dt > max_interval) return std::nullopt;
  const Vec2 v = 0.5 * (before->twist.linear_velocity + twist.linear_velocity);
  const double w = 0.5 * (before->twist.angular_velocity + twist.angular_velocity);
  const Pose2 predicted = compose(before->pose, held_motion(v, w, dt));
  const Pose2 jump = compose(pose, inverse(predicted));
  const double moved = (pose.position - predicted.position).norm();
  const double turned = std::abs(wrap_angle(pose.yaw - predicted.yaw));
  if (moved <= config.odometry_jump_distance && turned <= config.odometry_jump_angle) return std::nullopt;
  return jump;
}

}  // namespace dynamic_gap
