// Range noise from the scans themselves (see range_noise.hpp).
#include "dynamic_gap/range_noise.hpp"

#include <cmath>

#include "dynamic_gap/order_statistic.hpp"
#include "dynamic_gap/scan_surfaces.hpp"

namespace dynamic_gap {

double RangeNoiseEstimate::scan_variance(const PolarScan& scan, const std::vector<long>& surface_of,
                                         double jump) {
  const std::size_t n = scan.size();
  samples_.reserve(n);  // once per scan size: no allocation in steady state
  samples_.clear();
  const auto measured = [&](std::size_t b) {
    return scan.kind(b) == BeamKind::Hit && surface_of[b] >= 0;
  };
  for (std::size_t i = 1; i + 1 < n; ++i) {
    if (!measured(i - 1) || !measured(i) || !measured(i + 1)) continue;
    // As measured: smoothing (scan.smoothing_beams) shrinks the noise of the returns it
    // averages, but not of the ones it leaves, the edges that make gap points.
    const double a = scan.unsmoothed_range(i - 1), b = scan.unsmoothed_range(i), c = scan.unsmoothed_range(i + 1);
    if (!(std::abs(b - a) < jump && std::abs(c - b) < jump)) continue;
    samples_.push_back(std::abs(a - 2.0 * b + c));
  }
  scratch_.reserve(n);  // as samples_
  const double sigma = std_of_second_differences(samples_, scratch_, kMinimumSamples);
  return sigma * sigma;  // NaN stays NaN (kNone)
}

double std_of_second_differences(std::vector<double>& samples, std::vector<double>& scratch,
                                 std::size_t minimum) {
  if (samples.size() < minimum || samples.empty()) return RangeNoiseEstimate::kNone;
  const double median = kth_smallest(samples, samples.size() / 2, scratch);
  return RangeNoiseEstimate::kMadToStd * median / std::sqrt(6.0);
}

double RangeNoiseEstimate::blended(double variance) const {
  if (std::isnan(variance)) return variance_;
  return measured_ ? (1.0 - kScanWeight) * variance_ + kScanWeight * variance : variance;
}

double RangeNoiseEstimate::std_with(double variance) const { return std::sqrt(blended(variance)); }

void RangeNoiseEstimate::include(double variance) {
  if (std::isnan(variance)) return;
  variance_ = blended(variance);
  measured_ = true;
}

void RangeNoiseEstimate::reset() {
  variance_ = 0.0;
  measured_ = false;
}

}  // namespace dynamic_gap
