/// @file cycle_statistics.hpp
/// @brief Median and max of the planning cycle's stage times over a reporting window, free
///        of ROS (the diagnostics publisher, cycle_diagnostics.hpp, turns a window into a
///        diagnostic_msgs/DiagnosticArray).
///
/// A deployer watches a planner's timing at a low rate (rqt_robot_monitor, the diagnostic
/// aggregator): one summary per window, not one message per cycle. The median says what a
/// cycle usually costs, the max whether any cycle of the window overran the planning period.
/// Windows are measured in ROS time (the caller's `now`), so use_sim_time works.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace dynamic_gap_ros {

/// @brief One quantity over a window.
struct StageSummary {
  std::string name;
  std::size_t count = 0;  ///< samples in the window
  double median = 0.0;    ///< of an even count, the mean of the two middle samples
  double max = 0.0;
};

/// @brief Everything one window saw.
struct WindowSummary {
  double start = 0.0, end = 0.0;  ///< s (ROS time)
  std::size_t cycles = 0;         ///< cycles recorded, planned or refused
  std::string last_status;        ///< of the last cycle recorded
  std::vector<StageSummary> stages;  ///< in the order the names were first recorded
};

/// @brief A named time (ms) of one cycle.
using StageSample = std::pair<std::string, double>;

class CycleStatistics {
 public:
  /// Samples kept per stage and window. Up to this many cycles (102 s at 10 Hz) the median is
  /// exact; beyond, it is the median of a uniform random sample of the window's samples
  /// (reservoir sampling), so memory does not grow with diagnostics_period x the cycle rate.
  /// Counts and maxima are always exact.
  static constexpr std::size_t kMaxSamplesPerStage = 1024;

  /// @param period  s between two summaries; must be > 0 (0 = off is the caller's switch)
  explicit CycleStatistics(double period);

  /// @brief One cycle at `now` (s): its stage times (a cycle that did not plan passes only
  ///        the stages it ran) and its status. Returns the finished window's summary when
  ///        `now` is a whole period past the window's start (the window then restarts at
  ///        `now`, this cycle counted in the finished one); nullopt otherwise. A clock that
  ///        jumps back (a restarted bag) restarts the window without a summary.
  std::optional<WindowSummary> record(double now, const std::vector<StageSample>& samples,
                                      const std::string& status);
  double period() const { return period_; }
  /// Samples held now, over every stage.
  std::size_t stored_samples() const;

 private:
  WindowSummary summarise(double now);

  double period_;
  std::optional<double> start_;  ///< of the current window (s); none before the first cycle
  std::size_t cycles_ = 0;
  std::string last_status_;
  struct Stage {
    std::string name;
    std::vector<double> kept;  ///< every sample, or a uniform sample of kMaxSamplesPerStage
    std::size_t seen = 0;      ///< samples in the window
    double max = 0.0;
  };
  std::vector<Stage> stages_;  ///< per name, first-seen order
  std::uint64_t random_ = 0x9E3779B97F4A7C15ull;  ///< xorshift state of the reservoir (deterministic)
};

/// @brief Median of `values` (reordered); of an even count the mean of the two middle ones.
///        Requires a non-empty vector.
double median(std::vector<double>& values);

}  // namespace dynamic_gap_ros
