#include "dynamic_gap_ros/refusal_patience.hpp"

#include <cstdio>

namespace dynamic_gap_ros {

PatienceVerdict RefusalPatience::refuse(double now, const std::string& reason) {
  // A clock that jumped back (a restarted bag, sim time reset) starts a new run.
  if (!since_ || now < *since_) since_ = now;
  const double waited = now - *since_;
  char head[160];
  PatienceVerdict v;
  v.hold = waited < patience_;
  if (v.hold) {
    std::snprintf(head, sizeof head, "stopping, %.1f of %.1f s of refusal_patience: ", waited, patience_);
  } else {
    std::snprintf(head, sizeof head, "refused for %.1f s (refusal_patience %.1f s), handed to move_base: ", waited,
                  patience_);
  }
  v.status = head + reason;
  return v;
}

}  // namespace dynamic_gap_ros
