/// @file ego_motion.hpp
/// @brief The robot's own motion: body-frame twist from odometry, its integration over a
///        time step, and its inertial acceleration derived from successive twists.
#pragma once

#include <optional>

#include "dynamic_gap/geometry.hpp"

namespace dynamic_gap {

/// @brief Ego motion at one instant, in the robot (body) frame.
struct EgoMotion {
  Vec2 linear_velocity = Vec2::Zero();  ///< m/s, body frame (odometry twist, child frame)
  double angular_velocity = 0.0;        ///< rad/s, about +z
  /// Inertial acceleration expressed in the body frame (m/s^2), when an IMU or other source
  /// gives it; otherwise it is derived from successive velocities.
  std::optional<Vec2> linear_acceleration;
  /// Odometry pose at the same instant, when known (any fixed odometry frame). Surface tracking
  /// takes the step between two scans as the difference of their poses, which is exact where
  /// integrating the twist is not: the midpoint of two twists 0.1 s apart was 0.01 rad off in
  /// a turn, and a wall 4 m away then moved 4 cm between the scans.
  std::optional<Pose2> pose;
  /// @brief Throws InvalidInput naming the field when a value is not finite.
  void validate() const;
};

/// @brief Rigid displacement of the robot over a step, expressed in the frame at its start.
struct Displacement {
  Vec2 translation = Vec2::Zero();  ///< m
  double rotation = 0.0;            ///< rad
};

/// @brief Exact displacement under a constant body twist (v, omega) held for dt seconds.
Displacement integrate_twist(const Vec2& velocity, double omega, double dt);

/// @brief The displacement from pose `from` to pose `to` (both in one fixed frame), in the
///        frame of `from`.
Displacement displacement_between(const Pose2& from, const Pose2& to);

/// @brief Expresses points given in the robot frame at the start of a step in the robot
///        frame at its end: p' = R(-dtheta) (p - dt).
Vec2 to_frame_after(const Displacement& d, const Vec2& p);

struct EgoAccelerationConfig {
  /// Time constant of the first-order low-pass on the differentiated velocity (s); 0 = none.
  double filter_time_constant = 0.1;
  /// @brief Throws InvalidConfig naming the field and value.
  void validate() const;
};

/// @brief Derives the inertial acceleration in the body frame from successive odometry
///        twists: a = dv_b/dt + omega x v_b (the second term is the centripetal part a
///        turning robot has even at constant speed), low-pass filtered.
class EgoAccelerationEstimator {
 public:
  explicit EgoAccelerationEstimator(const EgoAccelerationConfig& config = {});
  /// @brief Starts from a first twist; the guess is the steady-turn value omega x v.
  Vec2 start(const Vec2& velocity, double omega);
  /// @brief Feeds a twist sampled dt seconds after the previous one; returns the estimate.
  Vec2 update(double dt, const Vec2& velocity, double omega);
  void reset();
  const Vec2& acceleration() const { return filtered_; }

 private:
  EgoAccelerationConfig config_;
  bool has_previous_ = false;
  Vec2 previous_velocity_ = Vec2::Zero();
  double previous_omega_ = 0.0;
  Vec2 filtered_ = Vec2::Zero();
};

}  // namespace dynamic_gap
