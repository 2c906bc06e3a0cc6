/// @file snapshot_buffer.hpp
/// @brief The hand-over between message callbacks and the planning thread: scans waiting
///        for perception, a short odometry history, the path, all stamped; thread-safe.
///
/// Callbacks only copy converted data in under one short lock and never wait for planning.
/// The planning thread takes the waiting scans (in stamp order), the odometry at each scan's
/// stamp (interpolated) and the path, so every stage of one cycle sees the same data.
/// Stamps that do not advance (a bag looping, two publishers) are dropped and counted.
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "dynamic_gap/scan.hpp"
#include "dynamic_gap_ros/odometry.hpp"

namespace dynamic_gap_ros {

/// @brief A scan in the base frame with its stamp (s).
struct StampedScan {
  dynamic_gap::LaserScan scan;
  double stamp = 0.0;
};

/// @brief Odometry with its stamp (s).
struct StampedOdometry {
  OdometrySample odom;
  double stamp = 0.0;
};

/// @brief The goal or global path, in the odometry frame (m); the last point is the goal.
struct StampedPath {
  std::vector<dynamic_gap::Vec2> points;
  double stamp = 0.0;
};

/// @brief Either a value or the reason there is none.
template <typename T>
struct OrRefusal {
  std::optional<T> value;
  std::string refusal;  ///< why value is empty ("" when it is set)
};

class SnapshotBuffer {
 public:
  /// Longest odometry history kept (s): enough to look up a scan's stamp after a slow cycle.
  static constexpr double kOdometryHistory = 2.0;
  /// Scans waiting for perception beyond this are dropped, oldest first, and counted.
  static constexpr std::size_t kMaxPendingScans = 20;

  /// @param scan_timeout, odom_timeout  data older than this (s) is stale
  SnapshotBuffer(double scan_timeout, double odom_timeout);
  void set_timeouts(double scan_timeout, double odom_timeout);
  /// @brief Odometry is held (not interpolated, never extrapolated) for a scan stamped past
  ///        the newest sample or before the oldest by at most this much (s); the node and the
  ///        plugin set their transform_tolerance. Unset: odom_timeout.
  void set_pairing_tolerance(double seconds);

  /// @brief Queues a scan for perception; false (and counted) when its stamp does not
  ///        advance past the previous scan's.
  bool offer_scan(StampedScan scan);
  /// @brief Adds odometry; false (and counted) when its stamp does not advance.
  bool offer_odometry(StampedOdometry odom);
  void set_path(StampedPath path);
  void clear_path();
  /// @brief A scan that never reached the buffer (no transform, ...): staleness() names the
  ///        count and the last reason until a scan is accepted again.
  void note_dropped_scan(const std::string& why);

  /// @brief Moves out the scans waiting for perception, oldest first.
  std::vector<StampedScan> take_scans();
  /// @brief Waits (wall time) until a scan is waiting for perception or `timeout` passed;
  ///        true when one is waiting. Lets the planning thread start a cycle right after a
  ///        scan instead of on a fixed timer, which would add up to one period of latency.
  bool wait_for_scan(std::chrono::milliseconds timeout);
  /// @brief Scans accepted by offer_scan so far: a change tells the planning thread a scan
  ///        arrived (CycleSchedule::scan_arrived), whether or not older ones still wait.
  std::size_t scans_accepted() const;
  /// @brief Odometry at `stamp`: interpolated between the samples around it, or the newest
  ///        (oldest) sample when the stamp is newer (older), refused when that sample is
  ///        farther from the stamp than the pairing tolerance or none was received.
  OrRefusal<OdometrySample> odometry_at(double stamp) const;
  /// @brief The path, refused when no goal or path was received.
  OrRefusal<StampedPath> path() const;
  /// @brief "" when the newest scan and odometry are fresh at `now`, else why not
  ///        ("no scan received yet", "scan 0.8 s old (scan_timeout = 0.5 s)", ...), with the
  ///        scans dropped since the last accepted one and why.
  std::string staleness(double now) const;

  std::optional<double> latest_scan_stamp() const;
  std::uint64_t dropped_out_of_order() const;
  std::uint64_t dropped_overflow() const;

 private:
  mutable std::mutex mutex_;
  std::condition_variable scan_arrived_;
  double scan_timeout_, odom_timeout_;
  std::optional<double> pairing_tolerance_;
  std::deque<StampedScan> pending_;
  std::optional<double> last_scan_stamp_;
  std::deque<StampedOdometry> odometry_;
  std::optional<StampedPath> path_;
  std::uint64_t out_of_order_ = 0, overflow_ = 0;
  std::uint64_t dropped_since_accepted_ = 0;
  std::size_t accepted_ = 0;  ///< scans accepted by offer_scan
  std::string last_drop_reason_;
};

}  // namespace dynamic_gap_ros
