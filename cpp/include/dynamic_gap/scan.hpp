/// @file scan.hpp
/// @brief The laser scan with its real geometry, and the explicit rules that turn raw
///        ranges (NaN, +/-inf, out of limits) into a clean polar scan.
#pragma once

#include <cstddef>
#include <memory>
#include <vector>

#include "dynamic_gap/geometry.hpp"

namespace dynamic_gap {

/// @brief A laser scan as a driver delivers it (sensor_msgs/LaserScan without the header).
struct LaserScan {
  double angle_min = 0.0;        ///< bearing of beam 0 in the sensor frame (rad)
  double angle_increment = 0.0;  ///< bearing step between consecutive beams (rad, > 0)
  double range_min = 0.0;        ///< smallest valid range (m)
  double range_max = 0.0;        ///< largest valid range (m)
  std::vector<double> ranges;    ///< one range per beam (m); may hold NaN and +/-inf
};

/// @brief What one beam of a clean scan means.
enum class BeamKind {
  Hit,        ///< a valid return: an obstacle at the stored range
  NoReturn,   ///< +inf or >= range_max: free up to range_max (stored range = range_max)
  TooClose,   ///< -inf (REP 117): an obstacle closer than range_min (stored range_min)
  Filled,     ///< invalid reading in a short run: the nearer neighbouring range
  Blocked,    ///< invalid reading in a long run: unknown, kept as obstacle at range_min
};

/// @brief Rules for invalid readings (NaN, or finite values below range_min).
struct ScanConfig {
  /// Runs of at most this many invalid beams take the nearer of their two neighbours'
  /// ranges; longer runs are unknown space and are treated as obstacles at range_min.
  int max_fill_beams = 3;
  /// @brief Throws InvalidConfig naming the field and value.
  void validate() const;
};

/// @brief Bearing and unit axis of every beam of one scan geometry, computed once.
///
/// bearing[i] = wrap_angle(angle_min + i * angle_increment) and axis[i] = (cos, sin) of it:
/// the very expressions PolarScan::bearing and point used per call, so a point
/// range * axis[i] is bit for bit polar_point(range, bearing[i]) (1.0 * x == x).
struct BeamTable {
  double angle_min = 0.0, angle_increment = 0.0;
  std::vector<double> bearing;
  std::vector<Vec2> axis;
  /// @brief The table of a geometry. The last one made on this thread is reused while the
  ///        geometry is the same (a laser's never changes), so a scan costs no sin/cos.
  static std::shared_ptr<const BeamTable> of(double angle_min, double angle_increment,
                                             std::size_t beams);
};

/// @brief A validated scan: every range finite, every beam classified.
class PolarScan {
 public:
  /// @brief Validates geometry (throws InvalidInput naming the field) and cleans ranges.
  PolarScan(const LaserScan& scan, const ScanConfig& config = {});

  std::size_t size() const { return ranges_.size(); }
  double range(std::size_t i) const { return ranges_[i]; }
  BeamKind kind(std::size_t i) const { return kinds_[i]; }
  /// @brief True for beams with free space up to range_max.
  bool is_free(std::size_t i) const { return kinds_[i] == BeamKind::NoReturn; }
  /// @brief Bearing of beam i in the sensor frame, wrapped to [-pi, pi) (rad).
  double bearing(std::size_t i) const { return table_->bearing[i]; }
  /// @brief Unit vector along beam i (cos, sin of its bearing).
  const Vec2& axis(std::size_t i) const { return table_->axis[i]; }
  /// @brief Cartesian point of beam i at its clean range (m).
  Vec2 point(std::size_t i) const { return ranges_[i] * table_->axis[i]; }
  /// @brief The beam geometry (shared by scans of the same laser).
  const std::shared_ptr<const BeamTable>& table() const { return table_; }
  /// @brief True when the beams cover the full circle, so beam size()-1 neighbours beam 0.
  bool full_circle() const { return full_circle_; }
  /// @brief Beam whose bearing is nearest to a bearing; -1 outside a partial field of view.
  long beam_at(double bearing) const;

  double angle_min() const { return angle_min_; }
  double angle_increment() const { return angle_increment_; }
  double range_min() const { return range_min_; }
  double range_max() const { return range_max_; }
  const std::vector<double>& ranges() const { return ranges_; }
  /// @brief Number of beams of a kind (diagnostics).
  std::size_t count(BeamKind kind) const;

 private:
  void clean(const LaserScan& scan, const ScanConfig& config);

  double angle_min_, angle_increment_, range_min_, range_max_;
  bool full_circle_ = false;
  std::vector<double> ranges_;
  std::vector<BeamKind> kinds_;
  std::shared_ptr<const BeamTable> table_;
};

}  // namespace dynamic_gap
