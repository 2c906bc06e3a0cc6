#include "dynamic_gap/control.hpp"

#include <algorithm>
#include <cmath>

#include "dynamic_gap/errors.hpp"

namespace dynamic_gap {

void ControlConfig::validate() const {
  auto positive = [](double x) { return std::isfinite(x) && x > 0.0; };
  auto non_negative = [](double x) { return std::isfinite(x) && x >= 0.0; };
  require_config(positive(max_linear_velocity), "control.max_linear_velocity", "> 0",
                 max_linear_velocity);
  require_config(positive(max_angular_velocity), "control.max_angular_velocity", "> 0",
                 max_angular_velocity);
  require_config(non_negative(max_reverse_velocity), "control.max_reverse_velocity", ">= 0",
                 max_reverse_velocity);
  require_config(positive(max_linear_acceleration), "control.max_linear_acceleration", "> 0",
                 max_linear_acceleration);
  require_config(positive(max_angular_acceleration), "control.max_angular_acceleration", "> 0",
                 max_angular_acceleration);
  require_config(positive(control_period), "control.control_period", "> 0", control_period);
  require_config(non_negative(odometry_latency), "control.odometry_latency", ">= 0", odometry_latency);
  require_config(odometry_jump_distance > 0.0, "control.odometry_jump_distance", "> 0", odometry_jump_distance);
  require_config(odometry_jump_angle > 0.0, "control.odometry_jump_angle", "> 0", odometry_jump_angle);
  require_config(non_negative(position_gain), "control.position_gain", ">= 0", position_gain);
  require_config(non_negative(heading_gain), "control.heading_gain", ">= 0", heading_gain);
  require_config(non_negative(gain_x), "control.gain_x", ">= 0", gain_x);
  require_config(non_negative(gain_y), "control.gain_y", ">= 0", gain_y);
  require_config(non_negative(gain_theta), "control.gain_theta", ">= 0", gain_theta);
  require_config(non_negative(look_ahead), "control.look_ahead", ">= 0", look_ahead);
  require_config(std::isfinite(rotate_in_place_angle) && rotate_in_place_angle > 0.0 &&
                     rotate_in_place_angle <= kPi,
                 "control.rotate_in_place_angle", "in (0, pi]", rotate_in_place_angle);
  require_config(non_negative(position_tolerance), "control.position_tolerance", ">= 0",
                 position_tolerance);
}

Reference reference_at(const Trajectory& trajectory, double time) {
  require_input(!trajectory.empty(), "trajectory", "non-empty", "an empty trajectory");
  require_input(std::isfinite(time), "time", "finite", time);
  const auto& pts = trajectory.points;
  Reference ref;
  if (time < pts.front().time || pts.size() == 1 || time >= pts.back().time) {
    const TrajectoryPoint& p = time < pts.front().time ? pts.front() : pts.back();
    ref.position = p.position;
    ref.heading = p.heading;
    return ref;
  }
  // The interval [t_k, t_k+1) containing time.
  const auto next = std::upper_bound(pts.begin(), pts.end(), time,
                                     [](double t, const TrajectoryPoint& p) { return t < p.time; });
  const TrajectoryPoint& b = *next;
  const TrajectoryPoint& a = *(next - 1);
  const double dt = b.time - a.time;
  if (!(dt > 0.0)) {  // duplicate time stamps: take the later point, at rest
    ref.position = b.position;
    ref.heading = b.heading;
    return ref;
  }
  const double s = (time - a.time) / dt;
  const double turn = wrap_angle(b.heading - a.heading);
  ref.position = a.position + s * (b.position - a.position);
  ref.velocity = (b.position - a.position) / dt;
  ref.heading = wrap_angle(a.heading + s * turn);
  ref.yaw_rate = turn / dt;
  return ref;
}

Trajectory remaining_in_robot_frame(const Trajectory& planned, double elapsed, const Vec2& position,
                                    double yaw) {
  Trajectory out;
  remaining_in_robot_frame(planned, elapsed, position, yaw, out);
  return out;
}

void remaining_in_robot_frame(const Trajectory& planned, double elapsed, const Vec2& position, double yaw,
                              Trajectory& out) {
  out.points.clear();
  out.arrival_time.reset();
  out.arrival_segment = -1;
  out.source = planned.source;
  out.index = planned.index;
  if (planned.empty()) return;
  const Mat2 to_robot = rotation(-yaw);
  const auto in_robot = [&](double time, const Vec2& p, double heading, const Vec2& v) {
    return TrajectoryPoint{time, to_robot * (p - position), wrap_angle(heading - yaw), to_robot * v};
  };
  // A sample less than this after now is the reference itself: elapsed = 0.1 + 0.2 + 0.2
  // lands a rounding error before the sample at 0.5 s, and a 1e-17 s interval to it would
  // make its chord velocity (and yaw rate) the rounding error over 1e-17 s.
  constexpr double kSameTime = 1e-9;  // s
  const Reference now = reference_at(planned, elapsed);
  out.points.push_back(in_robot(0.0, now.position, now.heading, now.velocity));
  for (const TrajectoryPoint& p : planned.points) {
    if (p.time > elapsed + kSameTime)
      out.points.push_back(in_robot(p.time - elapsed, p.position, p.heading, p.velocity));
  }
}

namespace {

/// Whether a velocity points more than 120 degrees away from a heading: driven tail-first.
/// (Not merely > 90 degrees: a forward unicycle plan's chord velocity and interpolated
/// heading differ by up to half a sample's turn, and are never that far apart.)
bool backward(const Vec2& velocity, double heading) {
  const double speed = velocity.norm();
  return speed > 1e-9 && velocity.dot(Vec2(std::cos(heading), std::sin(heading))) < -0.5 * speed;
}

/// The heading half-way through the interval from a to b (along the shorter arc).
double mid_heading(const TrajectoryPoint& a, const TrajectoryPoint& b) {
  return wrap_angle(a.heading + 0.5 * wrap_angle(b.heading - a.heading));
}

}  // namespace

bool plan_drives_backward(const Trajectory& trajectory, double time) {
  const auto& pts = trajectory.points;
  int found = 0;  // +1 forward, -1 backward, 0 none yet
  int first_after = 0;
  for (std::size_t k = 1; k < pts.size(); ++k) {
    const TrajectoryPoint& a = pts[k - 1];
    const TrajectoryPoint& b = pts[k];
    const double dt = b.time - a.time;
    if (!(dt > 0.0)) continue;
    const Vec2 chord = (b.position - a.position) / dt;
    if (!(chord.norm() > 1e-6)) continue;  // standing or turning in place
    const int sign = backward(chord, mid_heading(a, b)) ? -1 : 1;
    if (a.time <= time) {
      found = sign;
    } else if (first_after == 0) {
      first_after = sign;
      break;
    }
  }
  return (found != 0 ? found : first_after) < 0;
}

namespace {

/// The holonomic law before acceleration limits: body velocity and yaw rate.
Command holonomic(const Reference& ref, const RobotState& x, const ControlConfig& c) {
  Command cmd;
  const double omega = ref.yaw_rate + c.heading_gain * wrap_angle(ref.heading - x.yaw);
  const double dw_max = c.max_angular_acceleration * c.control_period;
  cmd.angular_velocity = std::clamp(std::clamp(omega, -c.max_angular_velocity, c.max_angular_velocity),
                                    x.angular_velocity - dw_max, x.angular_velocity + dw_max);
  Vec2 v = ref.velocity + c.position_gain * (ref.position - x.position);
  if (v.norm() > c.max_linear_velocity) v *= c.max_linear_velocity / v.norm();
  // The body velocity is held for a period while the robot turns: rotate the world velocity
  // into the body frame at the yaw expected half-way through the period.
  const double mid_yaw = x.yaw + 0.5 * cmd.angular_velocity * c.control_period;
  cmd.linear_velocity = rotation(-mid_yaw) * v;
  return cmd;
}

/// The differential-drive law before acceleration limits.
Command differential(const Trajectory& traj, double time, const Reference& ref,
                     const RobotState& x, const ControlConfig& c) {
  Command cmd;
  const Mat2 to_body = rotation(-x.yaw);
  // A plan driven tail-first (a reverse escape) is tracked backwards: the look-ahead point's
  // bearing is taken from the tail and the reference speed is negative.
  const bool reversing =
      c.max_reverse_velocity > 0.0 && plan_drives_backward(traj, time + c.look_ahead);
  // Rotate in place toward a reference far off the nose (or, reversing, the tail).
  const Vec2 ahead = to_body * (reference_at(traj, time + c.look_ahead).position - x.position);
  const double ahead_bearing = reversing ? wrap_angle(bearing_of(ahead) + kPi) : bearing_of(ahead);
  if (ahead.norm() > c.position_tolerance && std::abs(ahead_bearing) > c.rotate_in_place_angle) {
    cmd.angular_velocity = std::copysign(c.max_angular_velocity, ahead_bearing);
    return cmd;
  }
  const Vec2 e = to_body * (ref.position - x.position);
  const double e_th = wrap_angle(ref.heading - x.yaw);
  const double speed_r = ref.velocity.norm();
  const double v_r = reversing && backward(ref.velocity, ref.heading) ? -speed_r : speed_r;
  double v = v_r * std::cos(e_th) + c.gain_x * e.x();
  // |v_r| on the heading term: with v_r < 0 it still pulls the heading error to zero.
  double omega =
      v_r >= 0.0
          ? ref.yaw_rate + v_r * (c.gain_y * e.y() + c.gain_theta * std::sin(e_th))
          : ref.yaw_rate + v_r * c.gain_y * e.y() + speed_r * c.gain_theta * std::sin(e_th);
  v = std::clamp(v, reversing ? -c.max_reverse_velocity : 0.0, c.max_linear_velocity);
  if (std::abs(omega) > c.max_angular_velocity) {
    // Keep the curvature omega / v: slow down while turning hard.
    v *= c.max_angular_velocity / std::abs(omega);
    omega = std::copysign(c.max_angular_velocity, omega);
  }
  cmd.linear_velocity = Vec2(v, 0.0);
  cmd.angular_velocity = omega;
  return cmd;
}

}  // namespace

Command track(const Trajectory& trajectory, double time, const RobotState& state,
              const ControlConfig& config) {
  config.validate();
  require_input(state.position.allFinite() && std::isfinite(state.yaw), "state.pose", "finite",
                state.position.transpose());
  require_input(state.velocity.allFinite() && std::isfinite(state.angular_velocity),
                "state.velocity", "finite", state.velocity.transpose());
  Command cmd;
  if (!trajectory.empty()) {
    const Reference ref = reference_at(trajectory, time);
    cmd = config.model == RobotModel::Holonomic
              ? holonomic(ref, state, config)
              : differential(trajectory, time, ref, state, config);
  }
  // Acceleration limits relative to the measured velocity.
  const double dv_max = config.max_linear_acceleration * config.control_period;
  const double dw_max = config.max_angular_acceleration * config.control_period;
  Vec2 current = state.velocity;
  if (config.model == RobotModel::DifferentialDrive) current.y() = 0.0;
  const Vec2 dv = cmd.linear_velocity - current;
  if (dv.norm() > dv_max) cmd.linear_velocity = current + dv * (dv_max / dv.norm());
  cmd.angular_velocity = std::clamp(cmd.angular_velocity, state.angular_velocity - dw_max,
                                    state.angular_velocity + dw_max);
  // The speed limits win over the acceleration limits when the robot is already too fast.
  const double speed = cmd.linear_velocity.norm();
  if (speed > config.max_linear_velocity)
    cmd.linear_velocity *= config.max_linear_velocity / speed;
  if (config.model == RobotModel::DifferentialDrive)
    cmd.linear_velocity.x() = std::max(cmd.linear_velocity.x(), -config.max_reverse_velocity);
  cmd.angular_velocity =
      std::clamp(cmd.angular_velocity, -config.max_angular_velocity, config.max_angular_velocity);
  return cmd;
}

}  // namespace dynamic_gap
