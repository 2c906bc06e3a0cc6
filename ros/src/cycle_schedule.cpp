#include "dynamic_gap_ros/cycle_schedule.hpp"

#include <stdexcept>

namespace dynamic_gap_ros {

CycleSchedule::CycleSchedule(double period, double margin) : period_(period), margin_(margin) {
  if (!(period > 0.0)) throw std::invalid_argument("CycleSchedule period must be > 0");
  if (!(margin >= 0.0 && margin < 1.0)) throw std::invalid_argument("CycleSchedule margin must be in [0, 1)");
}

void CycleSchedule::scan_arrived(double now) { arrival_ = now; }

bool CycleSchedule::start(double now) {
  if (next_ && now < *next_ - 2.0 * period_) next_.reset();  // the clock jumped back
  if (next_) {
    const double window = margin_ * period_;
    const bool fresh_scan = arrival_ && *arrival_ >= *next_ - window;
    if (!fresh_scan && now < *next_ + window) return false;
  }
  next_ = (next_ && now < *next_ + period_) ? *next_ + period_ : now + period_;
  arrival_.reset();
  return true;
}

}  // namespace dynamic_gap_ros
