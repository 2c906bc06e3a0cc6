#include "dynamic_gap/scan.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "dynamic_gap/errors.hpp"

namespace dynamic_gap {

void ScanConfig::validate() const {
  require_config(max_fill_beams >= 0, "scan.max_fill_beams", ">= 0", max_fill_beams);
  require_config(std::isfinite(unknown_range) && unknown_range > 0.0, "scan.unknown_range",
                 "finite and > 0", unknown_range);
  require_config(std::isfinite(no_return_margin) && no_return_margin >= 0.0, "scan.no_return_margin",
                 "finite and >= 0", no_return_margin);
  require_config(std::isfinite(isolated_jump) && isolated_jump >= 0.0, "scan.isolated_jump",
                 "finite and >= 0", isolated_jump);
  require_config(smoothing_beams >= 0, "scan.smoothing_beams", ">= 0", smoothing_beams);
  require_config(std::isfinite(smoothing_jump) && smoothing_jump > 0.0, "scan.smoothing_jump",
                 "finite and > 0", smoothing_jump);
  require_config(std::isfinite(smoothing_min_noise) && smoothing_min_noise >= 0.0, "scan.smoothing_min_noise",
                 "finite and >= 0", smoothing_min_noise);
}

PolarScan::PolarScan(const LaserScan& scan, const ScanConfig& config) { assign(scan, config); }

void PolarScan::assign(const LaserScan& scan, const ScanConfig& config) {
  angle_min_ = scan.angle_min;
  angle_increment_ = scan.angle_increment;
  range_min_ = scan.range_min;
  range_max_ = scan.range_max;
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

std::size_t PolarScan::classify(const LaserScan& scan, const ScanConfig& config,
                                std::vector<char>& invalid) {
  const std::size_t n = scan.ranges.size();
  // Every entry is written below (no fill first: the three fills were a pass each).
  ranges_.resize(n);
  kinds_.resize(n);
  invalid.resize(n);
  std::size_t invalid_count = 0;
  const double no_return_from = range_max_ - config.no_return_margin;
  for (std::size_t i = 0; i < n; ++i) {
    const double r = scan.ranges[i];
    BeamKind kind = BeamKind::Hit;
    double range = r;
    char bad = 0;
    if (r == 0.0 && config.zero_means_no_return) {
      kind = BeamKind::NoReturn;
      range = range_max_;
    } else if (std::isnan(r) || (std::isfinite(r) && r < range_min_)) {
      // REP 117: NaN is an erroneous reading; drivers also used finite values below
      // range_min for errors. Both are resolved from the neighbours below.
      range = 0.0;
      bad = 1;
      ++invalid_count;
    } else if (r == -std::numeric_limits<double>::infinity()) {
      kind = BeamKind::TooClose;
      range = range_min_;
    } else if (r >= no_return_from) {  // includes +inf: nothing within range
      kind = BeamKind::NoReturn;
      range = range_max_;
    }
    ranges_[i] = range;
    kinds_[i] = kind;
    invalid[i] = bad;
  }
  return invalid_count;
}

void PolarScan::replace_isolated_returns(const ScanConfig& config, const std::vector<char>& invalid) {
  if (config.isolated_jump <= 0.0) return;
  const std::size_t n = ranges_.size();
  // Decided on the classification as it came from the driver, so that removing one return
  // does not make its neighbour look isolated. Only beam i is rewritten at step i, so the
  // original of beam i - 1 is carried along and that of beam 0 (the last beam's neighbour on
  // a full circle) kept: no copy of the scan.
  struct Beam {
    BeamKind kind;
    double range;
  };
  const Beam first{kinds_[0], ranges_[0]};
  Beam previous{kinds_[n - 1], ranges_[n - 1]};  // beam 0's neighbour, not rewritten yet
  // +1: the neighbour is no return or a return more than the jump farther; -1: more than the
  // jump nearer; 0: close, or invalid (which says nothing about what is there). A spike has
  // both neighbours on the same side; a return between a nearer and a farther one (a wall
  // seen at a grazing angle, beam after beam) is not isolated.
  auto side = [&](const Beam& here, const Beam& other, bool other_invalid) {
    if (other_invalid) return 0;
    if (other.kind == BeamKind::NoReturn || other.range - here.range > config.isolated_jump) return 1;
    return here.range - other.range > config.isolated_jump ? -1 : 0;
  };
  for (std::size_t i = 0; i < n; ++i) {
    const Beam here{kinds_[i], ranges_[i]};
    const std::size_t before = i == 0 ? n - 1 : i - 1, after = i + 1 == n ? 0 : i + 1;
    const Beam next = after == 0 ? first : Beam{kinds_[after], ranges_[after]};
    const Beam last = previous;
    previous = here;
    if (here.kind != BeamKind::Hit || invalid[i]) continue;
    // The first and last beam of a partial scan have one neighbour: not enough evidence.
    if (!full_circle_ && (i == 0 || i + 1 == n)) continue;
    const int s = side(here, last, invalid[before]);
    if (s == 0 || side(here, next, invalid[after]) != s) continue;
    if (last.kind == BeamKind::NoReturn && next.kind == BeamKind::NoReturn) {
      kinds_[i] = BeamKind::NoReturn;
      ranges_[i] = range_max_;
      continue;
    }
    double fill = range_max_;
    for (const Beam& b : {last, next}) {
      if (b.kind != BeamKind::NoReturn) fill = std::min(fill, b.range);
    }
    kinds_[i] = BeamKind::Filled;
    ranges_[i] = fill;
  }
}

void PolarScan::resolve_long_run(std::size_t i, const ScanConfig& config, double neighbour) {
  switch (config.nan_means) {
    case NanMeaning::Obstacle:
      kinds_[i] = BeamKind::Blocked;
      ranges_[i] = range_min_;
      break;
    case NanMeaning::Free:
      kinds_[i] = BeamKind::NoReturn;
      ranges_[i] = range_max_;
      break;
    case NanMeaning::Unknown:
      // Never nearer than unknown_range (the robot may always plan that far into it), nor
      // nearer than the surface around it: NaN columns on a wall at 3 m are most likely that
      // wall, and an obstacle at 2 m in front of it would cut the robot off from the space it
      // does see. A run without a neighbouring return (neighbour = 0) is at unknown_range.
      kinds_[i] = BeamKind::Unknown;
      ranges_[i] = std::max(range_min_, std::min(std::max(config.unknown_range, neighbour), range_max_));
      break;
  }
}

void PolarScan::clean(const LaserScan& scan, const ScanConfig& config) {
  const std::size_t n = scan.ranges.size();
  // Scratch, kept per thread: no allocation once warm. A byte per beam, not vector<bool>:
  // its bit operations made the mask the slowest part of the cleaning.
  thread_local std::vector<char> invalid;
  const std::size_t invalid_count = classify(scan, config, invalid);
  replace_isolated_returns(config, invalid);
  smooth_surfaces(config);
  if (invalid_count == 0) return;  // no run to resolve (most scans)
  // Resolve each maximal run of invalid beams (circularly for a full scan).
  if (invalid_count == n) {
    for (std::size_t i = 0; i < n; ++i) resolve_long_run(i, config, 0.0);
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
    double surface = 0.0;  // nearer neighbouring return (0: none, both are no return or absent)
    bool have = false;
    auto take = [&](long j) {
      if (!full_circle_ && (j < 0 || j >= nn)) return;
      const std::size_t k = static_cast<std::size_t>((j % nn + nn) % nn);
      fill = have ? std::min(fill, ranges_[k]) : ranges_[k];
      have = true;
      if (kinds_[k] != BeamKind::NoReturn) surface = surface > 0.0 ? std::min(surface, ranges_[k]) : ranges_[k];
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
        resolve_long_run(k, config, surface);
      }
    }
  }
}

}  // namespace dynamic_gap
