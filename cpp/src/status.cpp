#include "dynamic_gap/status.hpp"

namespace dynamic_gap {

std::string to_string(Status s) {
  switch (s) {
    case Status::Ok: return "ok";
    case Status::InvalidScan: return "invalid_scan";
    case Status::InvalidEgoMotion: return "invalid_ego_motion";
    case Status::InvalidTime: return "invalid_time";
  }
  return "unknown";
}

}  // namespace dynamic_gap
