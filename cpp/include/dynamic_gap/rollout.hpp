/// @file rollout.hpp
/// @brief Gap trajectory rollout [paper: Gap Trajectory Generation, Gap Trajectory Rollout]:
///        timed robot trajectories toward gap goals, through gap tubes and behind ungaps.
///
/// Every trajectory starts at the robot (origin, time 0, body yaw 0) and is expressed in the
/// fixed robot frame at planning time. Points are sampled every `step` seconds and, in
/// addition, at every event (intercept, change of tube segment, end), so that a piecewise
/// constant velocity is represented exactly by linear interpolation between points.
/// TrajectoryPoint::velocity is the velocity on the interval that starts at the point (the
/// last point keeps the final interval's velocity: the robot is still moving when the
/// trajectory ends unless it was holding).
#pragma once

#include <optional>
#include <vector>

#include "dynamic_gap/gap_tube.hpp"
#include "dynamic_gap/goals.hpp"
#include "dynamic_gap/trajectory.hpp"

namespace dynamic_gap {

/// @brief The kinematic model of the robot; shared by rollout, control and projection.
enum class RobotModel {
  Holonomic,          ///< first-order, omnidirectional: the paper's model (Theorem 1)
  DifferentialDrive,  ///< unicycle: forward speed and yaw rate only (TurtleBot2)
};

/// @brief Which way a differential-drive robot drives to a point: nose first, or tail first
///        (negative forward speed, at most RolloutConfig::max_reverse_speed). A holonomic
///        robot has no such choice: it drives forward only.
enum class Drive { Forward, Reverse };

struct RolloutConfig {
  /// Spacing of the trajectory samples (s); events add samples in between.
  double step = 0.5;
  /// Planning horizon T (s): no trajectory lasts longer.
  double horizon = 5.0;
  /// Robot speed v_e used for the PN course (m/s); the speed of the trajectories.
  double max_speed = 0.4;
  /// Holonomic: the paper's open-loop PN lines. DifferentialDrive: the unicycle-feasible
  /// variant (closed-loop PN from the unicycle's state, rate-limited heading).
  RobotModel model = RobotModel::Holonomic;
  /// Yaw-rate limit of the unicycle variant (rad/s).
  double max_angular_velocity = 0.8;
  /// Unicycle heading gain: omega = clamp(heading_gain * heading error) (1/s); the turn is
  /// at the rate limit until the error is below max_angular_velocity / heading_gain.
  double heading_gain = 4.0;
  /// Integration step of the unicycle variant (s); the holonomic rollout is exact.
  double integration_step = 0.05;
  /// Distance driven past the intercept point, through the gap, before the trajectory ends
  /// (m). The default is two TurtleBot2 inflated radii (2 * 1.25 * 0.2).
  double pass_distance = 0.5;
  /// Ungap trailing: commanded velocity v_g + trail_gain * (goal - robot) (1/s).
  double trail_gain = 1.0;
  /// Acceleration limit of a rollout from the robot's present motion (a StartMotion is
  /// given): the norm of the velocity change for the holonomic robot, of the forward speed's
  /// change for the unicycle (m/s^2). Default: ControlConfig's.
  double max_linear_acceleration = 1.0;
  /// Yaw-rate change limit of the unicycle from a StartMotion (rad/s^2).
  double max_angular_acceleration = 2.0;
  /// Speed limit of a unicycle driving tail-first (Drive::Reverse), m/s; its speed changes
  /// by max_linear_acceleration as forward. 0: it cannot reverse (a reverse rollout never
  /// moves). Default: ControlConfig::max_reverse_velocity.
  double max_reverse_speed = 0.2;
  /// @brief Throws InvalidConfig naming the field and value.
  void validate() const;
};

/// @brief The robot's motion at planning time, from which a rollout may start.
///
/// Without one, a rollout is the paper's first-order robot: it has any commanded velocity
/// the moment it is commanded (Theorem 1's assumption). With one, the robot starts with this
/// velocity and changes it at most by max_linear_acceleration (and, for the unicycle, its yaw
/// rate by max_angular_acceleration); an approach to a point where the robot must stop
/// (rollout_to_rest) brakes in time. Feasibility uses such rollouts to check that the robot
/// really arrives in time (reachability.hpp).
struct StartMotion {
  Vec2 velocity = Vec2::Zero();   ///< body velocity (v_x, v_y) at planning time, m/s
  double angular_velocity = 0.0;  ///< yaw rate, rad/s
};

/// @brief Parallel-navigation trajectory toward a gap goal moving with constant velocity.
///
/// Holonomic: drive from the origin along the intercept heading gamma_e at max_speed until
/// t_intercept (where the robot meets the goal at p_g + v_g t_intercept), then keep the same
/// velocity for pass_distance. Keeping the PN velocity is what carries the robot through the
/// gap: relative to the goal it moves along the fixed line of sight, so it crosses the gap's
/// chord at the goal and continues away from the chord on the far side. The trajectory ends
/// there (it is not padded to the horizon: a robot parked behind a gap would be scored
/// against obstacles it has nothing to do with) or at the horizon if that comes first.
/// Where PN has no solution the course is re-aimed at the goal's current position every
/// step (pure pursuit); feasibility analysis is expected to have rejected such goals.
Trajectory rollout_goal(const GapGoal& goal, const RolloutConfig& config,
                        const std::optional<StartMotion>& start = std::nullopt);

/// @brief rollout_goal into `out`, reusing its point storage (the *_into functions fill a
///        caller-owned Trajectory exactly as their namesakes return it, index -1).
void rollout_goal_into(const GapGoal& goal, const RolloutConfig& config, Trajectory& out,
                       const std::optional<StartMotion>& start = std::nullopt);

/// @brief Trajectory through a gap tube, chaining its segments (goals[i] is segment i's goal
///        at the segment's start time; ignored for unavailable segments).
///
/// While an available segment lasts the robot flies PN toward its goal, solved from where the
/// robot is when the segment begins, with the goal's state at that time; meeting the goal ends
/// the tube as in rollout_goal. When a segment is unavailable (the gap is closed) the robot
/// holds its position until the segment ends (the unicycle turns in place toward the goal of
/// the next available segment meanwhile), then continues toward the reopened gap's goal.
/// If no goal is met, the trajectory ends with the tube's last segment (the horizon, or
/// earlier for a truncated tube: nothing is known about the gap beyond it).
/// Throws InvalidInput when goals.size() != tube.segments.size().
Trajectory rollout_tube(const GapTube& tube, const std::vector<GapGoal>& goals,
                        const RolloutConfig& config,
                        const std::optional<StartMotion>& start = std::nullopt);

/// @brief rollout_tube with each available segment's goal placed by place_gap_goal (which
///        throws InvalidInput for a segment whose span is not in (0, pi)).
Trajectory rollout_tube(const GapTube& tube, const RolloutConfig& config,
                        std::optional<Vec2> waypoint = std::nullopt,
                        const std::optional<StartMotion>& start = std::nullopt);

/// @brief rollout_tube from the robot's present motion that ends where the robot meets a
///        segment's goal (no pass_distance beyond it): all the kinematic feasibility check
///        needs is when, and whether, that happens.
Trajectory rollout_tube_to_goal(const GapTube& tube, const RolloutConfig& config,
                                std::optional<Vec2> waypoint, const StartMotion& start);

/// @brief The goal of each available segment of `tube` (place_gap_goal), into `goals` (one per
///        segment, its capacity kept; unavailable segments get a default goal): what
///        rollout_tube(tube, config, waypoint) rolls out toward.
/// @return false where that rollout throws: an available segment's gap is not convex.
bool place_tube_goals(const GapTube& tube, std::optional<Vec2> waypoint,
                      std::vector<GapGoal>& goals);

/// @brief rollout_tube(tube, goals, config, start) written into `out`, whose point storage is
///        reused: no heap allocation once `out` has held a trajectory as long.
void rollout_tube_into(const GapTube& tube, const std::vector<GapGoal>& goals,
                       const RolloutConfig& config, Trajectory& out,
                       const std::optional<StartMotion>& start = std::nullopt);

/// @brief When and where a rollout met its goal: Trajectory::arrival_time and arrival_segment.
struct RolloutArrival {
  std::optional<double> time;
  long segment = -1;
  /// @brief arrives_by (feasibility.hpp) of the probed trajectory: met no later than
  ///        `deadline` (s).
  bool by(double deadline) const { return time && *time <= deadline + 1e-9; }
};

/// @brief The arrival of rollout_tube_to_goal (tube rolled out from `start` toward `goals`),
///        without recording the trajectory: exactly that trajectory's arrival, and no heap
///        allocation.
RolloutArrival tube_arrival(const GapTube& tube, const std::vector<GapGoal>& goals,
                            const RolloutConfig& config, const StartMotion& start);

/// @brief Trajectory trailing a receding obstacle inside an ungap: PN toward the (inward
///        inflated) ungap goal, then shadowing it with its velocity (clipped to max_speed)
///        until the horizon.
Trajectory rollout_ungap(const GapGoal& ungap_goal, const RolloutConfig& config,
                         const std::optional<StartMotion>& start = std::nullopt);

/// @brief rollout_ungap into `out`, reusing its point storage.
void rollout_ungap_into(const GapGoal& ungap_goal, const RolloutConfig& config, Trajectory& out,
                        const std::optional<StartMotion>& start = std::nullopt);

/// @brief The arrival of rollout_ungap(ungap_goal, config, start), without the trajectory.
RolloutArrival ungap_arrival(const GapGoal& ungap_goal, const RolloutConfig& config,
                             const StartMotion& start);

/// @brief Straight to a static point at max_speed, then standing there until the horizon
///        (source Evasive; the unicycle turns toward the point first, as in rollout_goal).
///        An escape that stops short of the walls: one that drives on to the horizon
///        leaves a corridor through its end wall, so every such escape would be unsafe.
///
/// With Drive::Reverse (differential drive only; InvalidInput otherwise) the unicycle turns
/// its tail toward the point, by the smaller angle, and backs to it at up to
/// max_reverse_speed: an escape behind the robot without turning round first.
Trajectory rollout_to_rest(const Vec2& point, const RolloutConfig& config,
                           const std::optional<StartMotion>& start = std::nullopt,
                           Drive drive = Drive::Forward);

/// @brief rollout_to_rest into `out`, reusing its point storage.
void rollout_to_rest_into(const Vec2& point, const RolloutConfig& config, Trajectory& out,
                          const std::optional<StartMotion>& start = std::nullopt,
                          Drive drive = Drive::Forward);

/// @brief The arrival of rollout_to_rest(point, config, start, drive), without the trajectory.
RolloutArrival rest_arrival(const Vec2& point, const RolloutConfig& config,
                            const StartMotion& start, Drive drive = Drive::Forward);

/// @brief The robot standing at the origin until the horizon (source Idle).
Trajectory idle_trajectory(const RolloutConfig& config);

/// @brief idle_trajectory into `out`, reusing its point storage.
void idle_trajectory_into(const RolloutConfig& config, Trajectory& out);

}  // namespace dynamic_gap
