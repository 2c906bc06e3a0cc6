#include "dynamic_gap/status.hpp"

namespace dynamic_gap {

std::string to_string(Status s) {
  switch (s) {
    case Status::Ok: return "ok";
    case Status::InvalidScan: return "invalid_scan";
    case Status::InvalidEgoMotion: return "invalid_ego_motion";
    case Status::InvalidTime: return "invalid_time";
    case Status::NoPath: return "no_path";
    case Status::GoalReached: return "goal_reached";
    case Status::NoSafeTrajectory: return "no_safe_trajectory";
  }
  return "unknown";
}

}  // namespace dynamic_gap
