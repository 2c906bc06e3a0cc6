// Range-noise smoothing of a PolarScan: an edge-preserving mean along each surface.
//
// Why: the collision test and the gaps take the nearest return, and the nearest of many
// noisy returns on a wall is well inside it (5 cm range noise: the nearest of 50 wall beams
// is ~12 cm nearer than the wall), so a 0.8 m corridor that a 0.4 m robot passes with 0.1 m
// to spare beyond its inflated radius looked blocked (bench faults scan_noise, the receding
// corridor: 0 of 10 trials against 10 of 10 without noise). Averaging the returns of one
// surface shrinks the noise by sqrt(beams); a return farther than smoothing_jump from a
// beam is another surface (a person in front of a wall, the far side of a gap edge) and is
// never mixed into it, so edges, thin objects and gap points keep their range.
#include <algorithm>
#include <cmath>

#include "dynamic_gap/scan.hpp"

namespace dynamic_gap {

void PolarScan::smooth_surfaces(const ScanConfig& config) {
  if (config.smoothing_beams <= 0) return;
  const long n = static_cast<long>(ranges_.size());
  const long k = std::min<long>(config.smoothing_beams, n / 2);
  thread_local std::vector<double> raw;  // scratch, reused (no allocation once warm)
  raw = ranges_;
  auto averaged = [&](long j) {
    if (!full_circle_ && (j < 0 || j >= n)) return false;
    const BeamKind kind = kinds_[static_cast<std::size_t>((j % n + n) % n)];
    return kind == BeamKind::Hit || kind == BeamKind::Filled;
  };
  for (long i = 0; i < n; ++i) {
    if (kinds_[static_cast<std::size_t>(i)] != BeamKind::Hit) continue;
    const double r = raw[static_cast<std::size_t>(i)];
    double sum = 0.0;
    int count = 0;
    for (long j = i - k; j <= i + k; ++j) {
      if (!averaged(j)) continue;
      const double rj = raw[static_cast<std::size_t>((j % n + n) % n)];
      if (std::abs(rj - r) > config.smoothing_jump) continue;
      sum += rj;
      ++count;
    }
    ranges_[static_cast<std::size_t>(i)] = sum / count;  // count >= 1: beam i itself
  }
}

}  // namespace dynamic_gap
