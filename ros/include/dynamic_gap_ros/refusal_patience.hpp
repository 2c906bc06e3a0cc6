/// @file refusal_patience.hpp
/// @brief How long the plugin keeps control through a refusal before it hands the robot to
///        move_base's recovery, free of ROS.
///
/// When computeVelocityCommands returns false, move_base stops, waits for a new global plan
/// and after controller_patience clears costmaps: seconds without a fresh command while, in
/// the typical case, a person walks past and the way opens again. Within `patience` seconds
/// of the first refusal of a run the plugin keeps sending its own stop command (the planner
/// re-plans every cycle and drives off as soon as a safe trajectory exists), saying so in
/// ~status; after that it returns false every cycle until a cycle succeeds again.
#pragma once

#include <optional>
#include <string>

namespace dynamic_gap_ros {

struct PatienceVerdict {
  bool hold = false;   ///< true: return true with the stop command; false: return false
  std::string status;  ///< for ~status and the log
};

class RefusalPatience {
 public:
  /// @param patience  s; 0 hands every refusal to move_base at once
  explicit RefusalPatience(double patience) : patience_(patience) {}

  /// @brief A refused cycle at `now` (s) for `reason`.
  PatienceVerdict refuse(double now, const std::string& reason);
  /// @brief A cycle with a safe command: the next refusal starts a new run.
  void succeed() { since_.reset(); }
  void set_patience(double patience) { patience_ = patience; }

 private:
  double patience_;
  std::optional<double> since_;  ///< first refusal of the current run (s)
};

}  // namespace dynamic_gap_ros
