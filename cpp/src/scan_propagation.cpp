#include "dynamic_gap/scan_propagation.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "dynamic_gap/errors.hpp"

namespace dynamic_gap {

void ScanPropagationConfig::validate() const {
  require_config(std::isfinite(step) && step > 0.0, "scan_propagation.step", "finite and > 0",
                 step);
  require_config(std::isfinite(horizon) && horizon >= 0.0, "scan_propagation.horizon",
                 "finite and >= 0", horizon);
  require_config(std::isfinite(min_speed) && min_speed >= 0.0, "scan_propagation.min_speed",
                 "finite and >= 0", min_speed);
  require_config(std::isfinite(surface_jump) && surface_jump >= 0.0,
                 "scan_propagation.surface_jump", "finite and >= 0", surface_jump);
}

namespace {

/// Counter-clockwise offset of a bearing from the scan's first beam, in [0, 2pi): monotonic
/// in the beam index, so one sweep visits beams and gap points in the same order.
double offset_from(double bearing, double angle_min) {
  return wrap_angle(bearing - angle_min - kPi) + kPi;
}

bool has_point(BeamKind k) { return k == BeamKind::Hit || k == BeamKind::Filled; }
bool is_obstacle(BeamKind k) { return k != BeamKind::NoReturn; }

/// eq. isSimilar.
bool are_similar(const Vec2& vl, const Vec2& vr, double v_min) {
  return vl.norm() >= v_min && vr.norm() >= v_min && vl.dot(vr) > 0.0;
}

}  // namespace

std::vector<BeamDynamics> assign_scan_dynamics(const PolarScan& scan,
                                               const std::vector<GapPoint>& points,
                                               const ScanPropagationConfig& config) {
  config.validate();
  const std::size_t n = scan.size();
  std::vector<BeamDynamics> out(n);
  if (points.empty()) return out;
  const double a0 = scan.angle_min();
  // Gap points in counter-clockwise order from the scan's first beam. The bearing is taken
  // from the position (the paper's arctan(p_j)), which is what the velocity model moves.
  std::vector<double> off(points.size());
  for (std::size_t j = 0; j < points.size(); ++j) {
    off[j] = offset_from(bearing_of(points[j].position), a0);
  }
  std::vector<std::size_t> order(points.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return off[a] < off[b]; });
  // The gap point observed in each beam (the nearest, if several share one), see below.
  std::vector<long> own(n, -1);
  for (std::size_t j = 0; j < points.size(); ++j) {
    const long b = scan.beam_at(bearing_of(points[j].position));
    if (b < 0) continue;
    long& o = own[static_cast<std::size_t>(b)];
    const double r = points[j].position.norm();
    if (o < 0 || r < points[static_cast<std::size_t>(o)].position.norm()) o = static_cast<long>(j);
  }
  const std::size_t m = order.size();
  std::size_t next = 0;  // first sorted point with offset > the beam's
  for (std::size_t i = 0; i < n; ++i) {
    const double oi = static_cast<double>(i) * scan.angle_increment();
    while (next < m && off[order[next]] <= oi) ++next;
    long rhs = -1, lhs = -1;
    if (next > 0) rhs = static_cast<long>(order[next - 1]);
    else if (scan.full_circle()) rhs = static_cast<long>(order[m - 1]);
    if (next < m) lhs = static_cast<long>(order[next]);
    else if (scan.full_circle()) lhs = static_cast<long>(order[0]);
    BeamDynamics& d = out[i];
    d.right_neighbour = rhs;
    d.left_neighbour = lhs;
    if (!has_point(scan.kind(i))) continue;
    if (own[i] >= 0) {
      // Deviation: the beam of a gap point takes that point's own model (static if slower
      // than v_min). Algorithm 3's "<=" makes the point its own right neighbour and the next
      // gap point (often on another obstacle) its left one, which left the left edge beam
      // of every moving obstacle static whenever the next obstacle moved differently.
      const Vec2& vo = points[static_cast<std::size_t>(own[i])].velocity;
      if (vo.norm() < config.min_speed || vo.norm() == 0.0) continue;
      d.dynamic = true;
      d.velocity = vo;
    } else {
      if (rhs < 0 || lhs < 0) continue;
      const Vec2& vr = points[static_cast<std::size_t>(rhs)].velocity;
      const Vec2& vl = points[static_cast<std::size_t>(lhs)].velocity;
      if (!are_similar(vl, vr, config.min_speed)) continue;
      d.dynamic = true;
      d.velocity = 0.5 * (vl + vr);
    }
    const Vec2 p = scan.point(i);
    const double r2 = p.squaredNorm();
    if (r2 > 0.0) {
      d.range_rate = p.dot(d.velocity) / std::sqrt(r2);
      d.bearing_rate = cross(p, d.velocity) / r2;
    }
  }
  return out;
}

std::size_t PropagatedScans::index_at(double t) const {
  if (times_.size() <= 1 || !(t > 0.0)) return 0;
  const double k = std::round(t / step_);
  const std::size_t last = times_.size() - 1;
  return k >= static_cast<double>(last) ? last : static_cast<std::size_t>(k);
}

std::size_t PropagatedScans::dynamic_beams() const {
  return static_cast<std::size_t>(
      std::count_if(dynamics_.begin(), dynamics_.end(),
                    [](const BeamDynamics& d) { return d.dynamic; }));
}

long PropagatedScans::beam_at(double b) const {
  // Same rule as PolarScan::beam_at.
  long i = std::lround(offset_from(b, angle_min_) / angle_increment_);
  const long n = static_cast<long>(beam_count_);
  if (full_circle_) return ((i % n) + n) % n;
  return (i >= 0 && i < n) ? i : -1;
}

PropagatedScans propagate_scan(const PolarScan& scan, const std::vector<GapPoint>& points,
                               const ScanPropagationConfig& config) {
  config.validate();
  PropagatedScans out;
  const std::size_t n = scan.size();
  out.beam_count_ = n;
  out.angle_min_ = scan.angle_min();
  out.angle_increment_ = scan.angle_increment();
  out.range_max_ = scan.range_max();
  out.full_circle_ = scan.full_circle();
  out.table_ = scan.table();
  out.step_ = config.step;
  out.dynamics_ = assign_scan_dynamics(scan, points, config);
  const auto& dyn = out.dynamics_;

  const std::size_t steps =
      static_cast<std::size_t>(std::floor(config.horizon / config.step + 1e-9)) + 1;
  out.times_.resize(steps);
  for (std::size_t k = 0; k < steps; ++k) out.times_[k] = static_cast<double>(k) * config.step;

  // The static part of every L_k: static obstacle beams stay in their own beam. Built once
  // and appended K + 1 times (no zero-fill of the blocks first: it cost as much as the copy).
  std::vector<double> base_range(n, scan.range_max());
  std::vector<Vec2> base_point(n, Vec2::Zero());
  std::vector<std::int32_t> base_source(n, -1);
  std::vector<std::size_t> moving;
  for (std::size_t i = 0; i < n; ++i) {
    if (!is_obstacle(scan.kind(i))) continue;
    if (dyn[i].dynamic) {
      moving.push_back(i);
      continue;
    }
    base_range[i] = scan.range(i);
    base_point[i] = scan.point(i);
    base_source[i] = static_cast<std::int32_t>(i);
  }
  out.ranges_.reserve(steps * n);
  out.points_.reserve(steps * n);
  out.source_.reserve(steps * n);
  for (std::size_t k = 0; k < steps; ++k) {
    out.ranges_.insert(out.ranges_.end(), base_range.begin(), base_range.end());
    out.points_.insert(out.points_.end(), base_point.begin(), base_point.end());
    out.source_.insert(out.source_.end(), base_source.begin(), base_source.end());
  }
  // Consecutive moving beams of one surface (see surface_jump): (i, j = i + 1 circularly).
  std::vector<std::pair<std::size_t, std::size_t>> surfaces;
  for (std::size_t i : moving) {
    if (i + 1 == n && !scan.full_circle()) continue;
    const std::size_t j = (i + 1) % n;
    if (j == i || !dyn[j].dynamic) continue;
    if (std::abs(scan.range(i) - scan.range(j)) >= config.surface_jump) continue;
    if ((dyn[i].velocity - dyn[j].velocity).norm() > config.min_speed) continue;
    surfaces.emplace_back(i, j);
  }
  std::vector<bool> in_surface(n, false);
  for (const auto& [i, j] : surfaces) in_surface[i] = in_surface[j] = true;

  const long max_fill = std::max<long>(1, static_cast<long>(n) / 4);
  struct Landing {
    Vec2 at = Vec2::Zero();  // where a moving beam's point is at t_k
    long beam = -1;          // the beam it lands in; -1 outside the field of view or range
  };
  std::vector<Landing> land(n);
  for (std::size_t k = 0; k < steps; ++k) {
    double* const rng = out.ranges_.data() + k * n;
    Vec2* const pts = out.points_.data() + k * n;
    std::int32_t* const src = out.source_.data() + k * n;
    const double t = out.times_[k];
    // The point's velocity is its source beam's model: PropagatedScans::velocity.
    auto deposit = [&](long beam, const Vec2& p, double r, long source) {
      const auto b = static_cast<std::size_t>(beam);
      if (src[b] != -1 && r >= rng[b]) return;  // the nearest point of the beam wins
      rng[b] = std::min(r, out.range_max_);
      pts[b] = p;
      src[b] = static_cast<std::int32_t>(source);
    };
    if (k == 0) {
      // L_0 is the input scan, bit for bit: every moving point is still in its own beam.
      for (std::size_t i : moving) {
        const auto b = static_cast<long>(i);
        deposit(b, scan.point(i), scan.range(i), b);
      }
      continue;
    }
    for (std::size_t i : moving) {
      land[i].at = scan.point(i) + dyn[i].velocity * t;
      land[i].beam = land[i].at.norm() < out.range_max_ ? out.beam_at(bearing_of(land[i].at)) : -1;
    }
    // Surfaces first: every beam whose axis crosses a segment between two propagated
    // neighbours gets the crossing point, so ranges are read on the beam's axis (an off-axis
    // point near a disc's limb is centimetres off the ray-cast) and spread-out points leave
    // no holes.
    const long nn = static_cast<long>(n);
    for (const auto& [i, j] : surfaces) {
      const long bi = land[i].beam, bj = land[j].beam;
      if (bi < 0 || bj < 0) continue;
      long span = bj - bi;  // the short way round
      if (out.full_circle_) span = ((span % nn) + nn + nn / 2) % nn - nn / 2;
      if (std::abs(span) > max_fill) continue;
      const long dir = span >= 0 ? 1 : -1;
      const Vec2& a = land[i].at;
      const Vec2 e = land[j].at - a;
      for (long s = 0; s <= std::abs(span); ++s) {
        long b = bi + dir * s;  // within (-n, 2n): |span| <= n / 4
        if (out.full_circle_) b += b < 0 ? nn : (b >= nn ? -nn : 0);
        if (b < 0 || b >= nn) break;
        const Vec2& u = scan.axis(static_cast<std::size_t>(b));
        const double den = cross(u, e);
        if (std::abs(den) < 1e-12) continue;
        const double along = cross(a, e) / den;  // ray parameter
        const double on = cross(a, u) / den;     // segment parameter
        if (on < -1e-9 || on > 1.0 + 1e-9 || !(along > 0.0) || along >= out.range_max_) continue;
        const std::size_t src_beam = on <= 0.5 ? i : j;
        deposit(b, along * u, along, static_cast<long>(src_beam));
      }
    }
    // Then the points themselves, where no surface crossed their beam (isolated points, run
    // ends): off-axis by at most half a beam.
    for (std::size_t i : moving) {
      if (land[i].beam < 0) continue;  // left the field of view or the range
      const auto b = static_cast<std::size_t>(land[i].beam);
      if (in_surface[i] && src[b] != base_source[b]) continue;
      deposit(land[i].beam, land[i].at, land[i].at.norm(), static_cast<long>(i));
    }
  }
  return out;
}

}  // namespace dynamic_gap
