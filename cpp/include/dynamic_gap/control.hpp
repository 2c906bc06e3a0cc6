/// @file control.hpp
/// @brief Gap trajectory tracking [paper: Gap Trajectory Tracking] for a holonomic and a
///        differential-drive robot, within velocity and acceleration limits.
///
/// The paper says only "a simple state feedback control law"; the authors' code commanded
/// omega = 0 in holonomic mode and steered a look-ahead point in differential-drive mode.
/// Here: holonomic = feedforward + proportional position feedback plus a heading loop;
/// differential drive = Kanayama's unicycle tracking law with a rotate-in-place mode.
#pragma once

#include "dynamic_gap/geometry.hpp"
#include "dynamic_gap/rollout.hpp"
#include "dynamic_gap/trajectory.hpp"

namespace dynamic_gap {

struct ControlConfig {
  RobotModel model = RobotModel::Holonomic;
  /// Speed limit (m/s): the norm of the body velocity (holonomic) or |v| (differential drive).
  double max_linear_velocity = 0.4;
  /// Differential drive: speed limit driving backwards (m/s), for escapes driven tail-first
  /// (the rollout's max_reverse_speed is this). 0: never reverses. Reverse escapes are made
  /// only into directions the scan covers (Planner::add_evasive_candidates).
  double max_reverse_velocity = 0.2;
  /// Yaw-rate limit (rad/s).
  double max_angular_velocity = 0.8;
  /// Change of the body velocity per second, as a vector norm for the holonomic robot
  /// (m/s^2). Defaults: turtlebot_navigation's acc_lim_x / acc_lim_theta.
  double max_linear_acceleration = 1.0;
  /// Change of the yaw rate per second (rad/s^2).
  double max_angular_acceleration = 2.0;
  /// Time a command is held (s): the acceleration limits allow a change of a * period, and
  /// the holonomic law turns the world velocity into the body frame at mid-period. track()
  /// uses this value as given; the Planner passes the measured time between its planning
  /// cycles instead, at most this long, and this value itself on its first cycle, after
  /// reset() and after a longer pause (see Planner::plan()). So it is the longest hold the
  /// planner assumes: set it to the controller's period or longer.
  double control_period = 0.2;
  /// Largest age of the odometry twist when a cycle plans (s): the robot's velocity is taken
  /// from the commands it was given and kept within acceleration * this of the reported
  /// twist (CommandedMotion); 0 uses the reported twist as it is. 0.2 s: scans and
  /// odometry two cycles late at 10 Hz.
  double odometry_latency = 0.2;
  /// An odometry pose farther than this (m) or odometry_jump_angle (rad) from where the
  /// twist carries the previous one is a jump, not motion: the tracked plan is re-anchored
  /// instead of the difference being fed back (OdometryJumps). Infinite: never a jump.
  double odometry_jump_distance = 0.1;
  double odometry_jump_angle = 0.1;
  /// Holonomic: v = v_ref + position_gain (p_ref - p) (1/s).
  double position_gain = 1.0;
  /// Holonomic: omega = omega_ref + heading_gain wrap(theta_ref - theta) (1/s).
  double heading_gain = 1.0;
  /// Kanayama gains: v = v_r cos(e_th) + gain_x e_x (1/s);
  /// omega = omega_r + v_r (gain_y e_y + gain_theta sin(e_th)) (1/m^2, 1/m).
  /// gain_y = 6, gain_theta = 5 make the linearized lateral error critically damped with a
  /// natural frequency of ~1 rad/s at v_r = 0.4 m/s (s^2 + v_r k_th s + v_r^2 k_y).
  double gain_x = 1.0;
  double gain_y = 6.0;
  double gain_theta = 5.0;
  /// Differential drive: the trajectory point look_ahead seconds ahead decides whether to
  /// rotate in place (s).
  double look_ahead = 0.5;
  /// Rotate in place when that point's bearing in the body frame exceeds this (rad).
  double rotate_in_place_angle = 1.2;
  /// No rotation in place for a point nearer than this (m): a robot that overshot a
  /// stopping reference by a few centimetres waits instead of turning round.
  double position_tolerance = 0.1;
  /// @brief Throws InvalidConfig naming the field and value.
  void validate() const;
};

/// @brief The robot's state relative to the planning frame (the robot frame at the time the
///        trajectory was planned).
struct RobotState {
  Vec2 position = Vec2::Zero();  ///< m, planning frame
  double yaw = 0.0;              ///< rad, planning frame
  Vec2 velocity = Vec2::Zero();  ///< current body velocity (v_x, v_y), m/s (odometry)
  double angular_velocity = 0.0; ///< current yaw rate, rad/s
};

/// @brief A velocity command in the body frame.
struct Command {
  Vec2 linear_velocity = Vec2::Zero();  ///< (v_x, v_y), m/s; v_y = 0 for differential drive
  double angular_velocity = 0.0;        ///< rad/s
};

/// @brief The reference a trajectory gives at one time.
struct Reference {
  Vec2 position = Vec2::Zero();  ///< m, planning frame
  Vec2 velocity = Vec2::Zero();  ///< m/s, planning frame
  double heading = 0.0;          ///< rad
  double yaw_rate = 0.0;         ///< rad/s
};

/// @brief The trajectory as the piecewise-linear curve through its points: the position is
///        interpolated, the velocity is the chord velocity of the interval (so that it is the
///        derivative of that position; exact for the rollout's piecewise-constant pieces),
///        the heading is interpolated along the shorter arc and the yaw rate is its
///        derivative. Before the first point: the first point, at rest; after the last: the
///        last point, at rest. Throws InvalidInput for an empty trajectory.
Reference reference_at(const Trajectory& trajectory, double time);

/// @brief What the controller tracks `elapsed` seconds after `planned` was planned, for a
///        robot at (`position`, `yaw`) of the planning frame: the rest of the plan in the
///        robot's current frame, its times counted from now.
///
/// The first point is where the plan says the robot should be now, reference_at(planned,
/// elapsed), with its chord velocity; then every planned point after `elapsed`. Tracked at
/// time 0 from the origin, its position and heading errors are the robot's offset from the
/// plan (odometry drift, latency, slip), which the gains correct. (Making the robot's own
/// pose the first point, as before, left nothing to correct: the feedback never acted.)
/// After the plan's end: its last point alone, at rest. An empty plan gives an empty result.
Trajectory remaining_in_robot_frame(const Trajectory& planned, double elapsed, const Vec2& position,
                                    double yaw);
/// @brief remaining_in_robot_frame() into `out` (its points' capacity reused).
void remaining_in_robot_frame(const Trajectory& planned, double elapsed, const Vec2& position, double yaw,
                              Trajectory& out);

/// @brief The command that tracks `trajectory` `time` seconds after it was planned.
///
/// Holonomic: v = v_ref + k_p (p_ref - p), at most max_linear_velocity, turned into the body
/// frame at the mid-period yaw (so the world direction is right on average while the robot
/// turns); omega = omega_ref + k_h wrap(theta_ref - theta), theta_ref being the trajectory's
/// direction of travel, so the robot faces where it goes instead of holding omega = 0.
///
/// Differential drive (Kanayama et al. 1990), with e = R(-theta)(p_ref - p),
/// e_th = wrap(theta_ref - theta):
///   v = v_r cos(e_th) + k_x e_x,  omega = omega_r + v_r (k_y e_y + k_th sin(e_th)),
/// v clipped to [0, v_max], and omega clipped to +/- omega_max with v scaled by the same
/// factor so the commanded curvature is kept. When the reference look_ahead seconds ahead
/// lies more than rotate_in_place_angle off the nose (and farther than position_tolerance),
/// v = 0 and the robot turns toward it at omega_max: Kanayama's law has no pull at e_th = pi.
///
/// A plan driven tail-first (a reverse escape: its velocity points more than 120 degrees
/// away from its heading; plan_drives_backward()) is tracked with the signed reference speed
/// v_r = -|v_ref|: omega = omega_r + v_r k_y e_y + |v_r| k_th sin(e_th), which keeps
/// Kanayama's Lyapunov function V = (e_x^2 + e_y^2) / 2 + (1 - cos e_th) / k_y decreasing
/// (dV/dt = -k_x e_x^2 - |v_r| k_th sin^2(e_th) / k_y); v is clipped to
/// [-max_reverse_velocity, v_max]; and the rotate-in-place rule measures the look-ahead
/// point's bearing from the tail, so it turns the tail toward it instead of the nose. With
/// max_reverse_velocity = 0 every plan is tracked forward.
///
/// Then both models: the change from the current velocity is limited to acceleration *
/// control_period (as a vector for the holonomic body velocity). An empty trajectory is
/// tracked as standing still.
Command track(const Trajectory& trajectory, double time, const RobotState& state,
              const ControlConfig& config);

/// @brief Whether `trajectory` is driven tail-first around `time`: the velocity of its last
///        moving interval that starts at or before `time` (else of its first moving interval)
///        points more than 120 degrees away from the interval's heading. A plan at rest
///        throughout is driven forward.
bool plan_drives_backward(const Trajectory& trajectory, double time);

}  // namespace dynamic_gap
