/// @file odometry_jumps.hpp
/// @brief Tells an odometry jump (a wheel slip the encoders caught, an odometry reset, a
///        filter's correction) from motion: the pose change between two cycles against the
///        one the twist predicts.
#pragma once

#include <optional>

#include "dynamic_gap/control.hpp"
#include "dynamic_gap/ego_motion.hpp"
#include "dynamic_gap/geometry.hpp"

namespace dynamic_gap {

/// The tracked plan is anchored to the odometry pose it was made at; a jump of that pose is
/// not a tracking error, and fed back as one it made the robot swerve (0.3 m / 0.2 rad
/// jumps: the holonomic robot side-stepped 0.3 m; bench faults odometry_jumps, seeds 0-4,
/// 33 of 40 trials fed back, 35 re-anchored). A jump is a pose farther than
/// control.odometry_jump_distance or control.odometry_jump_angle from where the twist
/// (the mean of the two cycles' twists, held in between) carries the previous pose;
/// smaller differences are drift the feedback is there to correct.
class OdometryJumps {
 public:
  /// The jump since the previous call, as the rigid transform J of the odometry frame with
  /// pose = J * predicted (re-anchor a plan's origin o as J * o); none when the pose is
  /// within the thresholds, on the first call, when `time` does not advance or more than
  /// `max_interval` passed (the twist says nothing over a pause), or for non-finite input.
  std::optional<Pose2> update(const Pose2& pose, const EgoMotion& twist, double time, double max_interval,
                              const ControlConfig& config);
  void reset() { previous_.reset(); }

 private:
  struct Sample {
    Pose2 pose;
    EgoMotion twist;
    double time;
  };
  std::optional<Sample> previous_;
};

/// a * b (b expressed in a's frame, then in a's parent frame).
Pose2 compose(const Pose2& a, const Pose2& b);
/// The inverse of a rigid transform.
Pose2 inverse(const Pose2& a);

}  // namespace dynamic_gap
