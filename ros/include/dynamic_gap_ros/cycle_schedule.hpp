/// @file cycle_schedule.hpp
/// @brief When dynamic_gap_node starts a planning cycle, free of ROS: right after a scan, on
///        a nominal schedule of one cycle per period (ROS time).
///
/// A cycle starts as soon as a scan arrives within `margin` periods of the nominal start,
/// before or after it; without such a scan, at the nominal start + `margin` periods, on
/// whatever was received (a silent laser still yields a zero command and a reason). The
/// schedule then advances by one period from the nominal start, so on average there are
/// never more than one cycle per period. With margin 0.5, any laser at least as fast as the
/// planning rate has a scan inside every window: a cycle starts on a scan at its arrival and
/// never holds one for the schedule. (The node started a cycle on a scan at most a fifth of a
/// period early and otherwise at the nominal start: every other cycle of a 25 Hz laser at
/// 10 Hz planning held its scan 20 ms; benchmarks/node_latency.py, docs/benchmarks.md.)
#pragma once

#include <optional>

namespace dynamic_gap_ros {

class CycleSchedule {
 public:
  /// @param period  s between nominal starts (1 / plan_rate), > 0
  /// @param margin  the window around each nominal start, in periods, in [0, 1)
  CycleSchedule(double period, double margin);
  /// @brief A scan arrived at `now` (s).
  void scan_arrived(double now);
  /// @brief Whether a cycle starts at `now` (s); when it does, the schedule advances. The
  ///        first call starts one (under use_sim_time the clock may wait for a command). A
  ///        clock that jumps back by more than two periods (a restarted bag) restarts it.
  bool start(double now);

 private:
  double period_, margin_;
  std::optional<double> next_;     ///< nominal start of the next cycle
  std::optional<double> arrival_;  ///< the newest scan's arrival since the last start
};

}  // namespace dynamic_gap_ros
