#include "dynamic_gap/scan_propagation.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "dynamic_gap/errors.hpp"
#include "dynamic_gap/scan_surfaces.hpp"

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
  require_config(std::isfinite(moving_extent) && moving_extent >= 0.0,
                 "scan_propagation.moving_extent", "finite and >= 0", moving_extent);
  require_config(std::isfinite(unknown_depth) && unknown_depth >= 0.0,
                 "scan_propagation.unknown_depth", "finite and >= 0", unknown_depth);
  require_config(std::isfinite(uncertainty_gain) && uncertainty_gain >= 0.0,
                 "scan_propagation.uncertainty_gain", "finite and >= 0", uncertainty_gain);
  require_config(std::isfinite(converged_velocity_std) && converged_velocity_std >= 0.0,
                 "scan_propagation.converged_velocity_std", "finite and >= 0",
                 converged_velocity_std);
  require_config(std::isfinite(max_uncertainty_reach) && max_uncertainty_reach >= 0.0,
                 "scan_propagation.max_uncertainty_reach", "finite and >= 0",
                 max_uncertainty_reach);
}


namespace {

bool is_obstacle(BeamKind k) { return k != BeamKind::NoReturn; }

}  // namespace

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
  long i = std::lround(bearing_offset(b, angle_min_) / angle_increment_);
  const long n = static_cast<long>(beam_count_);
  if (full_circle_) return ((i % n) + n) % n;
  return (i >= 0 && i < n) ? i : -1;
}

namespace {

/// atan2(y, x) to about 1e-5 rad (an odd polynomial for atan on [0, 1], then the octant);
/// 0 at the origin.
double rough_bearing(const Vec2& p) {
  const double ax = std::abs(p.x()), ay = std::abs(p.y());
  const double hi = std::max(ax, ay);
  if (!(hi > 0.0)) return 0.0;
  const double z = std::min(ax, ay) / hi, z2 = z * z;
  double a = z * (0.99997726 + z2 * (-0.33262347 + z2 * (0.19354346 + z2 * (-0.11643287 +
                   z2 * (0.05265332 + z2 * -0.01172120)))));
  if (ay > ax) a = 0.5 * kPi - a;
  if (p.x() < 0.0) a = kPi - a;
  return p.y() < 0.0 ? -a : a;
}

/// ((span % n) + n + n / 2) % n - n / 2 for a span in (-n, n), without the two divisions
/// (per surface segment and step they were a tenth of propagate_scan's own time): the
/// index difference the short way round a full circle, in [-n / 2, n - n / 2).
long short_way(long span, long n) {
  long x = span + n + n / 2;  // in [n / 2 + 1, 2 n + n / 2): at most two turns too many
  if (x >= n) x -= n;
  if (x >= n) x -= n;
  return x - n / 2;
}

}  // namespace

long PropagatedScans::beam_of(const Vec2& p, double norm) const {
  const long n = static_cast<long>(beam_count_);
  if (table_ && full_circle_ && n > 2 && p.allFinite()) {
    const double margin = 1e-9 * norm;  // |cross(unit, p)| = |p| sin(angle)
    const double c = half_cos_, s = half_sin_;
    // The guess needs no care: the walk below decides. rough_bearing - angle_min is within
    // (-2 pi, 2 pi); no library rounding, modulo or division (they cost as much as the atan2).
    double off = rough_bearing(p) - angle_min_;
    if (off < 0.0) off += kTwoPi;
    long j = static_cast<long>(off * inverse_increment_ + 0.5);
    if (j >= n) j -= n;
    for (int walk = 0; walk < 4 && j >= 1 && j + 1 < n; ++walk) {
      const Vec2& u = table_->axis[static_cast<std::size_t>(j)];
      if (!(u.dot(p) > margin)) break;  // the signs below mean small angles in this half-plane
      const Vec2 lo(c * u.x() + s * u.y(), c * u.y() - s * u.x());  // u turned by -half a beam
      const Vec2 hi(c * u.x() - s * u.y(), c * u.y() + s * u.x());  // and by +half a beam
      const double above_lo = cross(lo, p), above_hi = cross(hi, p);
      if (above_lo > margin && above_hi < -margin) return j;
      if (above_hi > margin) {
        ++j;
      } else if (above_lo < -margin) {
        --j;
      } else {
        break;  // on a bisector, within the margin
      }
    }
  }
  return beam_at(bearing_of(p));
}

std::vector<Background> vacated_background(const PolarScan& scan,
                                           const std::vector<BeamDynamics>& dyn,
                                           const ScanPropagationConfig& config) {
  ScanPropagationWorkspace workspace;
  std::vector<Background> out;
  vacated_background(scan, dyn, config, workspace, out);
  return out;
}

namespace {

/// vacated_background on the scan's surfaces (built with config.surface_jump), for the
/// dynamic beams listed in increasing order: writes out[i] of those only (the caller sizes
/// `out`; propagate_scan reads no other entry, so it skips the fill).
void vacated_background_of(const PolarScan& scan, const ScanSurfaces& surfaces,
                           const std::vector<BeamDynamics>& dyn,
                           const std::vector<std::size_t>& dynamic_beams,
                           const ScanPropagationConfig& config, std::vector<char>& done,
                           std::vector<Background>& out) {
  const std::size_t n = scan.size();
  auto is_static_return = [&](long b) {
    return b >= 0 && returns_point(scan.kind(static_cast<std::size_t>(b))) &&
           !dyn[static_cast<std::size_t>(b)].dynamic;
  };
  // The beam beside a run's end if it is background (see the header), else -1.
  auto beside = [&](std::size_t end, long nb) -> long {
    if (!is_static_return(nb)) return -1;
    const double r = scan.range(static_cast<std::size_t>(nb));
    return r >= scan.range(end) - config.surface_jump ? nb : -1;
  };
  // Where beam i's axis crosses the line (or, if segment, the segment) through q and q + e.
  auto crossing = [&](std::size_t i, const Vec2& q, const Vec2& e, bool segment) {
    const Vec2& u = scan.axis(i);
    const double den = cross(u, e);
    if (std::abs(den) < 1e-12) return -1.0;
    const double on = cross(q, u) / den;
    if (segment && (on < -1e-9 || on > 1.0 + 1e-9)) return -1.0;
    return cross(q, e) / den;
  };
  done.assign(n, 0);
  for (std::size_t i0 : dynamic_beams) {
    if (done[i0]) continue;
    // The run through i0: back to its first beam, then forward to its last.
    std::size_t a = i0, b = i0, len = 1;
    auto dynamic_at = [&](long j) { return j >= 0 && dyn[static_cast<std::size_t>(j)].dynamic; };
    while (len < n && surfaces.joined_prev(a) && dynamic_at(surfaces.prev(a))) {
      a = static_cast<std::size_t>(surfaces.prev(a));
      ++len;
    }
    while (len < n && surfaces.joined_next(b) && dynamic_at(surfaces.next(b))) {
      b = static_cast<std::size_t>(surfaces.next(b));
      ++len;
    }
    const long right = len < n ? beside(a, surfaces.prev(a)) : -1;
    const long left = len < n ? beside(b, surfaces.next(b)) : -1;
    // One side seen: its surface continued straight, through its two beams next to the run.
    long one = right >= 0 ? right : left, further = -1;
    if ((right >= 0) != (left >= 0)) {
      const auto o = static_cast<std::size_t>(one);
      const bool joined = right >= 0 ? surfaces.joined_prev(o) : surfaces.joined_next(o);
      const long f = right >= 0 ? surfaces.prev(o) : surfaces.next(o);
      if (joined && is_static_return(f)) further = f;
    }
    std::size_t i = a;
    for (std::size_t s = 0; s < len; ++s) {
      done[i] = 1;
      const double old = scan.range(i);
      Background& g = out[i];
      g = Background{};
      g.range = old + config.unknown_depth;  // unknown: behind where the moving surface was
      if (right >= 0 && left >= 0) {
        const auto r = static_cast<std::size_t>(right), l = static_cast<std::size_t>(left);
        const double far = std::max(scan.range(r), scan.range(l));
        const double along = crossing(i, scan.point(r), scan.point(l) - scan.point(r), true);
        g.range = std::max(old, along > 0.0 ? std::min(along, far) : far);
        g.seen = true;
      } else if (one >= 0) {
        const auto o = static_cast<std::size_t>(one);
        double along = -1.0;
        if (further >= 0) {
          const Vec2& q = scan.point(o);
          along = crossing(i, q, scan.point(static_cast<std::size_t>(further)) - q, false);
        }
        g.range = std::max(old, along > 0.0 ? along : scan.range(o));
        g.seen = true;
      }
      g.range = std::min(g.range, scan.range_max());
      if (s + 1 == len) break;
      i = static_cast<std::size_t>(surfaces.next(i));
    }
  }
}

}  // namespace

void vacated_background(const PolarScan& scan, const std::vector<BeamDynamics>& dyn,
                        const ScanPropagationConfig& config, ScanPropagationWorkspace& workspace,
                        std::vector<Background>& out) {
  const std::size_t n = scan.size();
  out.assign(n, Background{});
  const ScanSurfaces surfaces(scan, config.surface_jump, workspace.joined);
  std::vector<std::size_t>& dynamic = workspace.moving;
  dynamic.clear();
  for (std::size_t i = 0; i < n; ++i) {
    if (dyn[i].dynamic) dynamic.push_back(i);
  }
  vacated_background_of(scan, surfaces, dyn, dynamic, config, workspace.done, out);
}

PropagatedScans propagate_scan(const PolarScan& scan, const std::vector<GapPoint>& points,
                               const ScanPropagationConfig& config) {
  ScanPropagationWorkspace workspace;
  PropagatedScans out;
  propagate_scan(scan, points, config, workspace, out);
  return out;
}

void propagate_scan(const PolarScan& scan, const std::vector<GapPoint>& points,
                    const ScanPropagationConfig& config, ScanPropagationWorkspace& ws,
                    PropagatedScans& out, const std::vector<SurfaceMotion>* surface_motion) {
  config.validate();
  const std::size_t n = scan.size();
  out.beam_count_ = n;
  out.angle_min_ = scan.angle_min();
  out.angle_increment_ = scan.angle_increment();
  out.range_max_ = scan.range_max();
  out.full_circle_ = scan.full_circle();
  out.table_ = scan.table();
  out.step_ = config.step;
  out.half_cos_ = std::cos(0.5 * scan.angle_increment());
  out.half_sin_ = std::sin(0.5 * scan.angle_increment());
  out.inverse_increment_ = 1.0 / scan.angle_increment();
  // The scan's surfaces, built once for the assignment and the background.
  const ScanSurfaces surfaces(scan, config.surface_jump, ws.joined);
  assign_scan_dynamics(scan, surfaces, points, config, ws, out.dynamics_, surface_motion);
  const auto& dyn = out.dynamics_;
  const std::size_t steps =
      static_cast<std::size_t>(std::floor(config.horizon / config.step + 1e-9)) + 1;
  out.times_.resize(steps);
  for (std::size_t k = 0; k < steps; ++k) out.times_[k] = static_cast<double>(k) * config.step;

  // One pass over the beams for the reach rates and the static part of every L_k (each pass
  // over the dynamics, 72 bytes a beam, costs about a microsecond).
  //  - Track uncertainty (ScanPropagationConfig::uncertainty_gain): each beam's reach rate.
  //  - Static obstacle beams stay in their own beam: written into L_0's block and copied to
  //    the others below (the blocks are overwritten whole, so a reused output needs no
  //    clearing).
  out.reach_rate_.resize(n);
  out.max_reach_rate_ = 0.0;
  out.reach_cap_ = config.max_uncertainty_reach;
  out.ranges_.resize(steps * n);
  out.points_.resize(steps * n);
  out.source_.resize(steps * n);
  std::vector<std::int32_t>& base_source = ws.base_source;
  base_source.resize(n);
  // Every per-beam list at its bound (a beam moves once; a step hides at most one static point
  // per beam and one background per moving beam), once per scan size: a cycle with more
  // moving returns than any before allocates nothing.
  std::vector<std::size_t>& moving = ws.moving;
  moving.reserve(n);
  ws.surfaces.reserve(n);
  out.hidden_.reserve(2 * n * steps);
  moving.clear();
  for (std::size_t i = 0; i < n; ++i) {
    out.reach_rate_[i] = 0.0;
    const double excess = dyn[i].velocity_std - config.converged_velocity_std;
    if (excess > 0.0 && config.uncertainty_gain > 0.0) {
      out.reach_rate_[i] = std::min(kUnknownVelocityStd, config.uncertainty_gain * excess);
      out.max_reach_rate_ = std::max(out.max_reach_rate_, out.reach_rate_[i]);
    }
    out.ranges_[i] = scan.range_max();
    out.points_[i] = Vec2::Zero();
    base_source[i] = -1;
    if (!is_obstacle(scan.kind(i))) continue;
    if (dyn[i].dynamic) {
      moving.push_back(i);
      continue;
    }
    out.ranges_[i] = scan.range(i);
    out.points_[i] = scan.point(i);
    base_source[i] = static_cast<std::int32_t>(i);
  }
  std::copy(base_source.begin(), base_source.end(), out.source_.begin());
  // The points copied as the doubles they are made of: std::copy of Eigen vectors (not
  // trivially copyable) is an element loop, a memmove of doubles is not, and this copy of
  // the static part into every step was a third of propagate_scan's own time.
  static_assert(sizeof(Vec2) == 2 * sizeof(double), "Vec2 is two packed doubles");
  const double* const base_points = out.points_.data()->data();
  for (std::size_t k = 1; k < steps; ++k) {
    std::copy(out.ranges_.begin(), out.ranges_.begin() + n, out.ranges_.begin() + k * n);
    std::copy(base_points, base_points + 2 * n, out.points_[k * n].data());
    std::copy(base_source.begin(), base_source.end(), out.source_.begin() + k * n);
  }
  out.hidden_.clear();
  // Consecutive moving beams of one surface (see surface_jump): (i, j = i + 1 circularly).
  std::vector<std::pair<std::size_t, std::size_t>>& pairs = ws.surfaces;
  pairs.clear();
  for (std::size_t i : moving) {
    if (i + 1 == n && !scan.full_circle()) continue;
    const std::size_t j = (i + 1) % n;
    if (j == i || !dyn[j].dynamic) continue;
    if (std::abs(scan.range(i) - scan.range(j)) >= config.surface_jump) continue;
    if ((dyn[i].velocity - dyn[j].velocity).norm() > config.min_speed) continue;
    pairs.emplace_back(i, j);
  }
  std::vector<char>& in_surface = ws.in_surface;
  in_surface.assign(n, 0);
  for (const auto& [i, j] : pairs) in_surface[i] = in_surface[j] = 1;
  ws.background.resize(n);  // only the moving beams' entries are written and read
  vacated_background_of(scan, surfaces, dyn, moving, config, ws.done, ws.background);
  const std::vector<Background>& background = ws.background;
  out.hidden_begin_.assign(steps + 1, 0);
  out.moved_.assign(steps * n, 0);

  const long max_fill = std::max<long>(1, static_cast<long>(n) / 4);
  std::vector<ScanPropagationWorkspace::Landing>& land = ws.land;
  land.resize(n);  // only moving beams' entries are read, each after it is written
  for (std::size_t k = 0; k < steps; ++k) {
    double* const rng = out.ranges_.data() + k * n;
    Vec2* const pts = out.points_.data() + k * n;
    std::int32_t* const src = out.source_.data() + k * n;
    std::uint8_t* const moved = out.moved_.data() + k * n;
    const double t = out.times_[k];
    // The point's velocity is its source beam's model: PropagatedScans::velocity.
    auto deposit = [&](long beam, const Vec2& p, double r, long source) {
      const auto b = static_cast<std::size_t>(beam);
      if (src[b] != -1 && r >= rng[b]) return;  // the nearest point of the beam wins
      // A static point covered by a moving one is kept for scoring (hidden).
      if (src[b] != -1 && src[b] == base_source[b]) out.hidden_.push_back(pts[b]);
      rng[b] = std::min(r, out.range_max_);
      pts[b] = p;
      src[b] = static_cast<std::int32_t>(source);
      moved[b] = 1;
    };
    if (k == 0) {
      // L_0 is the input scan, bit for bit: every moving point is still in its own beam.
      for (std::size_t i : moving) {
        const auto b = static_cast<long>(i);
        deposit(b, scan.point(i), scan.range(i), b);
      }
      out.hidden_begin_[1] = out.hidden_.size();
      continue;
    }
    for (std::size_t i : moving) {
      land[i].at = scan.point(i) + dyn[i].velocity * t;
      land[i].range = land[i].at.norm();
      land[i].beam = land[i].range < out.range_max_ ? out.beam_of(land[i].at, land[i].range) : -1;
    }
    // Surfaces first: every beam whose axis crosses a segment between two propagated
    // neighbours gets the crossing point, so ranges are read on the beam's axis (an off-axis
    // point near a disc's limb is centimetres off the ray-cast) and spread-out points leave
    // no holes.
    const long nn = static_cast<long>(n);
    for (const auto& [i, j] : pairs) {
      const long bi = land[i].beam, bj = land[j].beam;
      if (bi < 0 || bj < 0) continue;
      long span = bj - bi;  // the short way round
      if (out.full_circle_) span = short_way(span, nn);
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
    // ends): off-axis by at most half a beam. Whether a surface crossed it is read before
    // any point goes in: read as they went in, a point deposited first made a later surface
    // point skip its beam, so the result depended on the beams' order, and a scene and its
    // mirror image were propagated differently (test_scan_propagation_mirror.py).
    for (std::size_t i : moving) land[i].crossed = land[i].beam >= 0 && moved[static_cast<std::size_t>(land[i].beam)];
    for (std::size_t i : moving) {
      if (land[i].beam < 0) continue;  // left the field of view or the range
      if (in_surface[i] && land[i].crossed) continue;
      deposit(land[i].beam, land[i].at, land[i].range, static_cast<long>(i));
    }
    // Last, the beams the moving surfaces vacated: their background (vacated_background).
    for (std::size_t i : moving) {
      const Background& g = background[i];
      const Vec2 at = g.range * scan.axis(i);
      if (src[i] == -1) {
        rng[i] = g.range;
        pts[i] = at;
        src[i] = static_cast<std::int32_t>(PropagatedScans::kBackground);
      } else if (g.seen && g.range > rng[i]) {
        out.hidden_.push_back(at);  // seen background behind a moving point
      }
    }
    out.hidden_begin_[k + 1] = out.hidden_.size();
  }
}


}  // namespace dynamic_gap
