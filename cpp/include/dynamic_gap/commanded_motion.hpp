/// @file commanded_motion.hpp
/// @brief The robot's velocity when a cycle's command takes effect: the commands the robot
///        was given, followed as fast as its acceleration limits allow, kept within what the
///        reported (possibly late) odometry twist permits.
#pragma once

#include <optional>

#include "dynamic_gap/control.hpp"
#include "dynamic_gap/ego_motion.hpp"

namespace dynamic_gap {

/// Odometry and scans reach the planner late (sensor and transport latency, a base that
/// filters its twist): a twist 0.2 s old, used as the robot's velocity, made the acceleration
/// step start two cycles back, so the commands accelerated and braked at a third of the
/// limits (from rest 0.1, 0.1, 0.1, 0.2 m/s at 10 Hz; bench faults `delayed_scans`: 13 of
/// 40 trials against 34 without the delay). The robot executes what it is told within its
/// limits, so its velocity now is the previous estimate moved toward the previous command
/// by at most a * (time since); that is the previous command itself when the command kept to
/// the limits, and less when it did not (a refusal's zero, a first cycle sized for
/// control_period). Taking the previous command itself was measured and dropped: after each
/// refusal it believed the robot stopped, and in stop-and-go traffic (bench faults
/// scan_outliers) the robot crept and was caught: 20 of 40 trials against 31. A robot that
/// does not follow (held by an obstacle, a slower base) is caught by the twist: the robot's
/// velocity differs from a twist `latency` old by at most a * latency, so the estimate is
/// kept within that of it (control.odometry_latency = 0: the twist as reported).
class CommandedMotion {
 public:
  /// The velocity to plan and control from. `continuing`: the previous cycle issued a
  /// command `period` seconds ago, at most control.control_period (false on the first
  /// cycle, after a pause or reset(): then the reported twist is all there is). A
  /// non-finite twist is returned as it is (the planner refuses it).
  EgoMotion estimate(const EgoMotion& reported, double period, bool continuing, const ControlConfig& config);
  /// The command issued on the latest estimate (a refusal's zero command too).
  void commanded(const Command& command) { command_ = command; }
  /// No command known: the next estimate is the reported twist.
  void reset() { estimate_.reset(); }

 private:
  std::optional<EgoMotion> estimate_;  ///< the latest estimate(), if it had a finite twist
  Command command_;                    ///< the command issued on it
};

}  // namespace dynamic_gap
