#include "dynamic_gap/scan.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "dynamic_gap/errors.hpp"

namespace dynamic_gap {

void ScanConfig::validate() const {
  require_config(max_fill_beams >= 0, "scan.max_fill_beams", ">= 0", max_fill_beams);
}

PolarScan::PolarScan(const LaserScan& scan, const ScanConfig& config)
    : angle_min_(scan.angle_min),
      angle_increment_(scan.angle_increment),
      range_min_(scan.range_min),
      range_max_(scan.range_max) {
  config.validate();
  const std::size_t n = scan.ranges.size();
  require_input(n >= 2, "scan.ranges.size()", ">= 2", n);
  require_input(std::isfinite(scan.angle_min), "scan.angle_min", "finite", scan.angle_min);
  require_input(std::isfinite(angle_increment_) && angle_increment_ > 0.0,
                "scan.angle_increment", "finite and > 0", angle_increment_);
  require_input(std::isfinite(range_min_) && range_min_ >= 0.0, "scan.range_min",
                "finite and >= 0", range_min_);
  require_input(std::isfinite(range_max_) && range_max_ > range_min_, "scan.range_max",
                "finite and > range_min", range_max_);
  // The last beam may repeat the first (many 360 degree drivers do): allow up to one extra.
  const double span = static_cast<double>(n - 1) * angle_increment_;
  require_input(span <= kTwoPi + 1e-6, "scan field of view (ranges.size()-1)*angle_increment",
                "<= 2*pi", span);
  full_circle_ = static_cast<double>(n) * angle_increment_ >= kTwoPi - 0.5 * angle_increment_;
  table_ = BeamTable::of(angle_min_, angle_increment_, n);
  clean(scan, config);
}

std::shared_ptr<const BeamTable> BeamTable::of(double angle_min, double angle_increment,
                                               std::size_t beams) {
  // One entry per thread: no lock, and a planner per thread keeps its own.
  thread_local std::shared_ptr<const BeamTable> last;
  if (last && last->angle_min == angle_min && last->angle_increment == angle_increment &&
      last->bearing.size() == beams) {
    return last;
  }
  auto t = std::make_shared<BeamTable>();
  t->angle_min = angle_min;
  t->angle_increment = angle_increment;
  t->bearing.resize(beams);
  t->axis.resize(beams);
  for (std::size_t i = 0; i < beams; ++i) {
    t->bearing[i] = wrap_angle(angle_min + static_cast<double>(i) * angle_increment);
    t->axis[i] = polar_point(1.0, t->bearing[i]);
  }
  last = std::move(t);
  return last;
}

long PolarScan::beam_at(double b) const {
  const double offset = wrap_angle(b - angle_min_ - kPi) + kPi;  // in [0, 2pi)
  long i = std::lround(offset / angle_increment_);
  const long n = static_cast<long>(size());
  if (full_circle_) return ((i % n) + n) % n;
  return (i >= 0 && i < n) ? i : -1;
}

std::size_t PolarScan::count(BeamKind k) const {
  return static_cast<std::size_t>(std::count(kinds_.begin(), kinds_.end(), k));
}

void PolarScan::clean(const LaserScan& scan, const ScanConfig& config) {
  const std::size_t n = scan.ranges.size();
  ranges_.assign(n, 0.0);
  kinds_.assign(n, BeamKind::Hit);
  std::vector<bool> invalid(n, false);
  for (std::size_t i = 0; i < n; ++i) {
    const double r = scan.ranges[i];
    if (std::isnan(r) || (std::isfinite(r) && r < range_min_)) {
      // REP 117: NaN is an erroneous reading; drivers also used finite values below
      // range_min for errors. Both are resolved from the neighbours below.
      invalid[i] = true;
    } else if (r == -std::numeric_limits<double>::infinity()) {
      kinds_[i] = BeamKind::TooClose;
      ranges_[i] = range_min_;
    } else if (r >= range_max_) {  // includes +inf: nothing within range
      kinds_[i] = BeamKind::NoReturn;
      ranges_[i] = range_max_;
    } else {
      ranges_[i] = r;
    }
  }
  // Resolve each maximal run of invalid beams (circularly for a full scan).
  const auto valid_count = static_cast<std::size_t>(std::count(invalid.begin(), invalid.end(), false));
  if (valid_count == 0) {
    std::fill(ranges_.begin(), ranges_.end(), range_min_);
    std::fill(kinds_.begin(), kinds_.end(), BeamKind::Blocked);
    return;
  }
  const long nn = static_cast<long>(n);
  for (long i = 0; i < nn; ++i) {
    if (!invalid[i]) continue;
    if (i > 0 && invalid[i - 1]) continue;                       // not the start of a run
    if (i == 0 && full_circle_ && invalid[nn - 1]) continue;    // run started before wrap
    long end = i;  // last invalid index of the run (may exceed n-1 for wrap)
    while (end + 1 < nn + (full_circle_ ? i : 0) && invalid[(end + 1) % nn]) ++end;
    const long len = end - i + 1;
    const long before = i - 1, after = end + 1;
    double fill = range_max_;
    bool have = false;
    auto take = [&](long j) {
      if (!full_circle_ && (j < 0 || j >= nn)) return;
      const std::size_t k = static_cast<std::size_t>((j % nn + nn) % nn);
      fill = have ? std::min(fill, ranges_[k]) : ranges_[k];
      have = true;
    };
    take(before);
    take(after);
    const bool short_run = len <= config.max_fill_beams;
    for (long j = i; j <= end; ++j) {
      const std::size_t k = static_cast<std::size_t>(j % nn);
      if (short_run) {
        kinds_[k] = fill >= range_max_ ? BeamKind::NoReturn : BeamKind::Filled;
        ranges_[k] = fill;
      } else {
        kinds_[k] = BeamKind::Blocked;
        ranges_[k] = range_min_;
      }
    }
  }
}

}  // namespace dynamic_gap
