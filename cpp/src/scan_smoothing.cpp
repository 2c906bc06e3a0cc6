// Range-noise smoothing of a PolarScan: an edge-preserving mean along each surface.
//
// Why: the collision test and the gaps take the nearest return, and the nearest of many
// noisy returns on a wall is well inside it (5 cm range noise: the nearest of 50 wall beams
// is ~12 cm nearer than the wall), so a 0.8 m corridor that a 0.4 m robot passes with 0.1 m
// to spare beyond its inflated radius looked blocked (bench faults scan_noise, the receding
// corridor: 0 of 10 trials against 10 of 10 without noise). Averaging the returns of one
// surface shrinks the noise by sqrt(beams); a return farther than smoothing_jump from a
// beam is another surface (a person in front of a wall, the far side of a gap edge) and is
// never mixed into it, and the window is symmetric, so edges, thin objects and gap points
// keep their range (a person's edge at grazing incidence too).
#include <algorithm>
#include <cmath>

#include "dynamic_gap/range_noise.hpp"
#include "dynamic_gap/scan.hpp"

namespace dynamic_gap {
namespace {

/// Second differences beyond this many of the noise's standard deviations are geometry.
constexpr double kNoiseGate = 3.0;

/// The median (the upper one of an even count) of a window; three values, the default
/// window, without a sort.
double median_of(std::vector<double>& window) {
  if (window.size() == 3) {
    const double a = window[0], b = window[1], c = window[2];
    return std::max(std::min(a, b), std::min(std::max(a, b), c));
  }
  const auto middle = window.begin() + static_cast<long>(window.size() / 2);
  std::nth_element(window.begin(), middle, window.end());
  return *middle;
}

}  // namespace

void PolarScan::smooth_surfaces(const ScanConfig& config) {
  if (config.smoothing_beams <= 0) {
    unsmoothed_.clear();
    return;
  }
  const long n = static_cast<long>(ranges_.size());
  const long k = std::min<long>(config.smoothing_beams, n / 2);
  const double jump = config.smoothing_jump;
  thread_local std::vector<double> window, roughness, scratch;  // reused
  window.reserve(static_cast<std::size_t>(2 * k + 1));
  // The returns as measured: ranges_ until the smoothing pass writes it, then the copy.
  const double* raw = ranges_.data();
  auto wrapped = [n](long j) { return static_cast<std::size_t>((j % n + n) % n); };
  auto averaged = [&](long j) {
    if (!full_circle_ && (j < 0 || j >= n)) return false;
    const BeamKind kind = kinds_[wrapped(j)];
    return kind == BeamKind::Hit || kind == BeamKind::Filled;
  };
  // |r(i-1) - 2 r(i) + r(i+1)| of beam i: noise, or geometry (a corner's apex, a person's
  // grazing edge).
  auto second_difference = [&](long i) {
    return std::abs(raw[wrapped(i - 1)] - 2.0 * raw[static_cast<std::size_t>(i)] + raw[wrapped(i + 1)]);
  };
  // Only roughness the scan's own noise explains is smoothed: a return whose second
  // difference exceeds kNoiseGate times that of the noise (sqrt 6 sigma) is geometry and
  // keeps its range. The noise is this scan's, measured as RangeNoiseEstimate does (the
  // median second difference). Averaged anyway, a box's corner seen from 3.5 m moved by up
  // to 3 cm as the beams slid over it, and surface tracking read the box as walking at
  // 0.5 m/s (test_surface_tracking.py, a static factory, exact scans). A scan quieter than
  // smoothing_min_noise is not smoothed at all: with 1 cm noise, smoothed returns made the
  // static room's surfaces estimated faster (test_surface_tracking.cpp: 0.088 m/s against
  // under 0.06), for nothing: the nearest of such returns is 2-3 cm off.
  // Quiet or not is a count: the median exceeds a value when more than half the samples do,
  // so a quiet scan (the usual one) needs no selection and no copy.
  const double quiet = config.smoothing_min_noise * std::sqrt(6.0) / RangeNoiseEstimate::kMadToStd;
  roughness.clear();
  roughness.reserve(static_cast<std::size_t>(n));
  std::size_t rough = 0;
  // Every scan passes here: neighbours by index, not by wrapped() (its divisions were most of
  // this loop's time).
  const auto measured = [&](std::size_t b) {
    return kinds_[b] == BeamKind::Hit || kinds_[b] == BeamKind::Filled;
  };
  const auto beams = static_cast<std::size_t>(n);
  for (std::size_t i = 0; i < beams; ++i) {
    if (kinds_[i] != BeamKind::Hit) continue;
    const bool first = i == 0, last = i + 1 == beams;
    if ((first || last) && !full_circle_) continue;
    const std::size_t before = first ? beams - 1 : i - 1, after = last ? 0 : i + 1;
    if (!measured(before) || !measured(after)) continue;
    const double a = raw[before], b = raw[i], c = raw[after];
    if (!(std::abs(a - b) < jump && std::abs(c - b) < jump)) continue;
    roughness.push_back(std::abs(a - 2.0 * b + c));
    rough += roughness.back() > quiet;
  }
  // Too few returns to tell noise from geometry, or a sensor quiet enough as it is (the
  // median, element size/2 of the sorted samples, is at most `quiet`).
  if (roughness.size() < RangeNoiseEstimate::kMinimumSamples || roughness.size() - rough > roughness.size() / 2) {
    unsmoothed_.clear();
    return;
  }
  const double sigma = std_of_second_differences(roughness, scratch, RangeNoiseEstimate::kMinimumSamples);
  unsmoothed_ = ranges_;  // kept capacity: no allocation once warm
  raw = unsmoothed_.data();
  const double gate = kNoiseGate * std::sqrt(6.0) * sigma;
  for (long i = 0; i < n; ++i) {
    if (kinds_[static_cast<std::size_t>(i)] != BeamKind::Hit) continue;
    if (averaged(i - 1) && averaged(i + 1) && second_difference(i) > gate) continue;
    const double r = raw[static_cast<std::size_t>(i)];
    // The surface is told by the window's median, not by the beam itself: a noisy return
    // 2-3 sigma off its wall would find its own neighbours "another surface", stay as it is,
    // and the nearest of such returns is the one the collision test sees.
    window.clear();
    for (long j = i - k; j <= i + k; ++j)
      if (averaged(j)) window.push_back(raw[wrapped(j)]);
    const double median = median_of(window);
    double sum = r;
    long count = 1;
    if (std::abs(r - median) <= jump) {
      // The window is symmetric: it grows a beam each side while both sides are on the
      // surface. A window cut off on one side only averages an edge seen at grazing
      // incidence with nearer returns on the other and pulls it (a gap point) 3-4 cm
      // nearer (a person 1.9 m away, k = 2); a symmetric mean departs from a smooth
      // surface only by its curvature over the window, and an edge beam keeps its range.
      for (long half = 1; half <= k; ++half) {
        const long left = i - half, right = i + half;
        if (!averaged(left) || !averaged(right) || std::abs(raw[wrapped(left)] - median) > jump ||
            std::abs(raw[wrapped(right)] - median) > jump)
          break;
        sum += raw[wrapped(left)] + raw[wrapped(right)];
        count += 2;
      }
    } else {
      // Off the surface around it: a thin object in front of it (its neighbours are all
      // another surface, so it keeps its range) or a return far in the noise's tail (the
      // mean of the neighbours within the jump of it).
      for (long j = i - k; j <= i + k; ++j) {
        if (j == i || !averaged(j) || std::abs(raw[wrapped(j)] - r) > jump) continue;
        sum += raw[wrapped(j)];
        ++count;
      }
    }
    ranges_[static_cast<std::size_t>(i)] = sum / static_cast<double>(count);
  }
}

}  // namespace dynamic_gap
