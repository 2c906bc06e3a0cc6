/// @file range_noise.hpp
/// @brief The range noise of a laser scanner, measured from its own scans.
///
/// A filter told the wrong measurement noise is wrong in a way nothing downstream can see: told
/// 3 cm by a sensor that has 5, the surface filters read the extra noise as velocity, and static
/// walls moved in the propagated scans (bench faults, 5 cm noise: 0.76 of the baseline row's
/// success, 0.92 with the true 5 cm configured). The configured value is therefore a floor, and
/// the scans say how much noisier the sensor is.
#pragma once

#include <cstddef>
#include <limits>
#include <vector>

#include "dynamic_gap/scan.hpp"

namespace dynamic_gap {

/// @brief The range noise (m) that |second differences| `samples` of one scan say: 1.4826
///        median / sqrt(6) (see RangeNoiseEstimate); NaN for fewer than `minimum` samples.
///        `samples` is left reordered; `scratch` is a reused buffer.
double std_of_second_differences(std::vector<double>& samples, std::vector<double>& scratch,
                                 std::size_t minimum);

/// @brief Running estimate of the range noise from the roughness of smooth surfaces.
///
/// Three consecutive returns r(i-1), r(i), r(i+1) of one surface (neighbours closer than the
/// surface jump, all measured returns: filled or missing beams excluded) give the second
/// difference d = r(i-1) - 2 r(i) + r(i+1). Independent noise of sigma makes its variance
/// 6 sigma^2; the geometry's share is the range's curvature times the beam spacing squared, under
/// 1 mm for a wall at 3 m seen within 60 degrees of its normal at 512 beams, or a person at 2 m,
/// and large only at grazing incidence. The median of |d| ignores those few (and corners, legs,
/// outliers): sigma = 1.4826 median|d| / sqrt(6), the median absolute deviation of a normal
/// distribution. Scans are averaged in the variance with weight kScanWeight, so that one scan's
/// sampling error (about 6 % of sigma with 300 samples) does not make the filters jitter.
class RangeNoiseEstimate {
 public:
  /// @brief `scan`'s roughness as a variance (m^2), NaN when it has fewer than kMinimumSamples
  ///        triples: `surface_of[b]` >= 0 when beam b's return belongs to a surface
  ///        (SurfaceTracker's segmentation), `jump` the surface jump (m). Changes no estimate.
  double scan_variance(const PolarScan& scan, const std::vector<long>& surface_of, double jump);
  /// @brief The standard deviation (m) the estimate would have with a scan of `variance`
  ///        included (NaN: as it is); 0 before any scan was measured.
  double std_with(double variance) const;
  /// @brief Includes a scan of `variance` (NaN: nothing).
  void include(double variance);
  /// @brief The estimated standard deviation of one range (m); 0 before any scan was measured.
  double std() const { return std_with(kNone); }
  /// @brief Forgets every scan.
  void reset();

  static constexpr std::size_t kMinimumSamples = 30;
  /// sigma = kMadToStd * median|d| / sqrt(6): the median absolute deviation of a normal.
  static constexpr double kMadToStd = 1.4826;
  static constexpr double kScanWeight = 0.2;
  static constexpr double kNone = std::numeric_limits<double>::quiet_NaN();

 private:
  double blended(double variance) const;
  std::vector<double> samples_;  ///< |second differences| of the latest scan (reused)
  std::vector<double> scratch_;  ///< kth_smallest's buffer (reused)
  double variance_ = 0.0;
  bool measured_ = false;
};

}  // namespace dynamic_gap
