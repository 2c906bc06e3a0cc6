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
  Blocked,    ///< invalid reading in a long run, nan_means = obstacle: obstacle at range_min
  Unknown,    ///< invalid reading in a long run, nan_means = unknown: free for gap detection
              ///< up to the stored range (max(unknown_range, nearer neighbour)), an obstacle
              ///< there for safety
};

/// @brief What a long run of invalid readings means (the driver decides: REP 117 makes NaN
///        an "erroneous measurement", depth cameras fill every beam without a return with it).
enum class NanMeaning {
  Obstacle,  ///< an obstacle at range_min (nothing is known, assume the worst; the default)
  Free,      ///< no return: free up to range_max, like +inf
  Unknown,   ///< free for gap detection up to unknown_range, an obstacle at unknown_range for
             ///< the safety filter, the scan propagation and the scoring (see BeamKind::Unknown)
};

/// @brief Rules for invalid readings (NaN, or finite values below range_min), for readings
///        that mean "no return", and for isolated returns. See docs/sensors.md.
struct ScanConfig {
  /// Runs of at most this many invalid beams take the nearer of their two neighbours'
  /// ranges (whatever nan_means: a short dropout inside a surface is most likely that
  /// surface); longer runs mean what nan_means says.
  int max_fill_beams = 3;
  /// What a run of more than max_fill_beams invalid beams means.
  NanMeaning nan_means = NanMeaning::Obstacle;
  /// nan_means = unknown: range (m) up to which an unknown beam is free for gap detection,
  /// and at which it is an obstacle for safety and scoring; a run whose nearer neighbouring
  /// return is farther takes that return's range (always capped at range_max).
  double unknown_range = 3.0;
  /// Readings within this of range_max (>= range_max - margin) are no return (m): drivers
  /// that report "nothing" as range_max minus a hair must not make a ring of obstacles.
  double no_return_margin = 0.0;
  /// An exact 0 is no return (drivers that report "nothing" as 0) rather than invalid.
  bool zero_means_no_return = false;
  /// A return whose neighbours are both farther (or no return), or both nearer, by more than
  /// this (m) is an isolated return, a spike: replaced like a one-beam invalid run (nearer
  /// neighbour's range; no return if both are). An object wider than the beam spacing at its
  /// range hits two beams and is never isolated. 0 = off.
  double isolated_jump = 0.3;
  /// Range noise: each return becomes the mean of a symmetric window of up to this many
  /// beams on either side that lie on its surface (within smoothing_jump of the window's
  /// median), so a surface edge, a thin object and a gap point stay where they are
  /// (scan_smoothing.cpp). Only on noisy scans (smoothing_min_noise) and only where the
  /// roughness is the noise's (a second difference within 3 of its sigmas). 0 = off. 1 by
  /// default: 5 cm of noise falls to 2.9 cm and no longer blocks a corridor the robot fits
  /// (bench faults' noise row), and a convex corner's apex moves away by at most 2/3 of the
  /// range step from one beam to the next.
  int smoothing_beams = 1;
  /// Neighbouring returns farther than this (m) from a return are another surface and are
  /// not averaged into it.
  double smoothing_jump = 0.15;
  /// Smoothing acts only on a scan whose own range noise (its median second difference,
  /// measured each scan) is above this (m): a sensor quiet enough that the nearest of its
  /// returns blocks nothing keeps every return as measured. 0 = every scan.
  double smoothing_min_noise = 0.02;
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
  /// @brief The same as constructing from `scan`, into this object's buffers (no heap
  ///        allocation once they have held a scan of this size). Throws as the constructor.
  void assign(const LaserScan& scan, const ScanConfig& config = {});

  std::size_t size() const { return ranges_.size(); }
  double range(std::size_t i) const { return ranges_[i]; }
  /// @brief A return's range before scan.smoothing_beams averaged it (range(i) when smoothing
  ///        is off): the sensor's own noise, which the range-noise estimate measures.
  double unsmoothed_range(std::size_t i) const { return unsmoothed_.empty() ? ranges_[i] : unsmoothed_[i]; }
  BeamKind kind(std::size_t i) const { return kinds_[i]; }
  /// @brief True for beams gap detection treats as free: no return (free up to range_max)
  ///        and unknown (free up to the stored range, unknown_range).
  bool is_free(std::size_t i) const {
    return kinds_[i] == BeamKind::NoReturn || kinds_[i] == BeamKind::Unknown;
  }
  /// @brief True for beams that hold an obstacle at their stored range for the safety
  ///        filter, the scan propagation and the scoring: everything but no return.
  bool is_obstacle(std::size_t i) const { return kinds_[i] != BeamKind::NoReturn; }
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
  /// Ranges and kinds from the raw readings; `invalid` marks the readings resolved later
  /// (1 per invalid beam). Returns how many there are.
  std::size_t classify(const LaserScan& scan, const ScanConfig& config, std::vector<char>& invalid);
  void replace_isolated_returns(const ScanConfig& config, const std::vector<char>& invalid);
  void smooth_surfaces(const ScanConfig& config);
  /// `neighbour`: the nearer range of the run's neighbouring returns (0 if there are none).
  void resolve_long_run(std::size_t i, const ScanConfig& config, double neighbour);

  double angle_min_ = 0.0, angle_increment_ = 0.0, range_min_ = 0.0, range_max_ = 0.0;
  bool full_circle_ = false;
  std::vector<double> ranges_;
  std::vector<double> unsmoothed_;  ///< ranges_ before smoothing; empty when it is off
  std::vector<BeamKind> kinds_;
  std::shared_ptr<const BeamTable> table_;
};

}  // namespace dynamic_gap
