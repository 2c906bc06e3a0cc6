// Assignment part of Algorithm 3: which returns move, and with which tracked point.
#include <algorithm>
#include <cmath>
#include <numeric>

#include "dynamic_gap/errors.hpp"
#include "dynamic_gap/scan_propagation.hpp"
#include "dynamic_gap/scan_surfaces.hpp"

namespace dynamic_gap {

namespace {

/// eq. isSimilar, on the speeds |vl|, |vr| taken once per gap point.
bool are_similar(const Vec2& vl, double speed_l, const Vec2& vr, double speed_r, double v_min) {
  return speed_l >= v_min && speed_r >= v_min && vl.dot(vr) > 0.0;
}

/// A gap point in beam b is evidence of its surface's motion unless b is an occlusion edge
/// (see assign_scan_dynamics): on each side where the surface ends, the beam beside it must
/// be farther, or free while b is clearly within range.
bool is_motion_evidence(const PolarScan& scan, const ScanSurfaces& surfaces, std::size_t b,
                        double jump) {
  for (int side = 0; side < 2; ++side) {
    if (side == 0 ? surfaces.joined_prev(b) : surfaces.joined_next(b)) continue;
    const long nb = side == 0 ? surfaces.prev(b) : surfaces.next(b);
    if (nb < 0) return false;  // the edge of a partial field of view
    const auto u = static_cast<std::size_t>(nb);
    if (scan.kind(u) == BeamKind::NoReturn) {
      if (scan.range(b) >= scan.range_max() - jump) return false;
    } else if (scan.range(u) < scan.range(b)) {
      return false;  // occluded on that side by a nearer obstacle
    }
  }
  return true;
}

using Candidate = ScanPropagationWorkspace::Nearest;

/// For every beam, the nearest marked point of its surface at or before it in the sweep's
/// direction (forward: increasing index, i.e. clockwise of the beam). A full circle is swept
/// from a beam where a surface starts (in the sweep's direction), so one pass sees every
/// surface whole, including one across the scan's start; only a single surface all round
/// (no such beam) needs two passes. The candidate at a beam depends only on the beams since
/// the last surface start, so this is the two-pass sweep's result bit for bit (the arcs are
/// the same sums in the same order) at half the cost.
void nearest_along(const PolarScan& scan, const ScanSurfaces& surfaces,
                   const std::vector<long>& mark, bool forward, std::vector<Candidate>& out) {
  const std::size_t n = scan.size();
  out.resize(n);  // every entry is written by the (last) pass
  if (n == 0) return;
  std::size_t start = forward ? 0 : n - 1, passes = 1;
  if (scan.full_circle()) {
    // Beams j and j + 1 on two surfaces: the forward sweep starts a surface at j + 1, the
    // backward one at j.
    std::size_t j = 0;
    while (j < n && surfaces.joined_next(j)) ++j;
    if (j == n) {
      passes = 2;
    } else {
      start = forward ? static_cast<std::size_t>(surfaces.next(j)) : j;
    }
  }
  Candidate cur;
  std::size_t i = start, prev = start;
  for (std::size_t s = 0; s < passes * n; ++s) {
    if (s > 0) {
      // joined_prev(i) is joined_next(prev) here (prev is the beam before i), and cheaper.
      const bool joined = surfaces.joined_next(forward ? prev : i);
      if (!joined) {
        cur = Candidate{};
      } else if (cur.point >= 0) {
        cur.arc += (scan.point(i) - scan.point(prev)).norm();
      }
    }
    if (mark[i] >= 0) cur = Candidate{mark[i], 0.0};
    if (s + n >= passes * n) out[i] = cur;
    prev = i;
    if (forward) {
      i = i + 1 == n ? 0 : i + 1;
    } else {
      i = i == 0 ? n - 1 : i - 1;
    }
  }
}


/// Sorts `order` by increasing off, stably (insertion): the result of std::stable_sort,
/// which allocates a buffer, for the few gap points of a cycle.
void sort_by_offset(std::vector<std::size_t>& order, const std::vector<double>& off) {
  for (std::size_t i = 1; i < order.size(); ++i) {
    const std::size_t v = order[i];
    std::size_t j = i;
    for (; j > 0 && off[v] < off[order[j - 1]]; --j) order[j] = order[j - 1];
    order[j] = v;
  }
}

void assign_gap_dynamics(const PolarScan& scan, const ScanSurfaces& surfaces,
                         const std::vector<GapPoint>& points, const ScanPropagationConfig& config,
                         ScanPropagationWorkspace& workspace, std::vector<BeamDynamics>& out);

/// A return of a moving surface takes its surface's motion where the gap-point model is static
/// or less certain (see assign_scan_dynamics). Its velocity_std is the surface filter's.
void add_surface_motion(const PolarScan& scan, const std::vector<SurfaceMotion>& motion,
                        std::vector<BeamDynamics>& out) {
  for (std::size_t i = 0; i < out.size(); ++i) {
    const SurfaceMotion& m = motion[i];
    BeamDynamics& d = out[i];
    if (!m.moving || !returns_point(scan.kind(i))) continue;
    if (d.dynamic && !(m.velocity_std < d.velocity_std)) continue;
    d.dynamic = true;
    d.velocity = m.velocity;
    d.velocity_std = m.velocity_std;
    const Vec2 p = scan.point(i);
    const double r2 = p.squaredNorm();
    d.range_rate = r2 > 0.0 ? p.dot(d.velocity) / std::sqrt(r2) : 0.0;
    d.bearing_rate = r2 > 0.0 ? cross(p, d.velocity) / r2 : 0.0;
  }
}

}  // namespace

std::vector<BeamDynamics> assign_scan_dynamics(const PolarScan& scan,
                                               const std::vector<GapPoint>& points,
                                               const ScanPropagationConfig& config) {
  ScanPropagationWorkspace workspace;
  std::vector<BeamDynamics> out;
  assign_scan_dynamics(scan, points, config, workspace, out);
  return out;
}

void assign_scan_dynamics(const PolarScan& scan, const std::vector<GapPoint>& points,
                          const ScanPropagationConfig& config,
                          ScanPropagationWorkspace& workspace, std::vector<BeamDynamics>& out,
                          const std::vector<SurfaceMotion>* surface_motion) {
  config.validate();
  const ScanSurfaces surfaces(scan, config.surface_jump, workspace.joined);
  assign_scan_dynamics(scan, surfaces, points, config, workspace, out, surface_motion);
}

void assign_scan_dynamics(const PolarScan& scan, const ScanSurfaces& surfaces,
                          const std::vector<GapPoint>& points, const ScanPropagationConfig& config,
                          ScanPropagationWorkspace& workspace, std::vector<BeamDynamics>& out,
                          const std::vector<SurfaceMotion>* surface_motion) {
  config.validate();
  const std::size_t n = scan.size();
  require_input(surface_motion == nullptr || surface_motion->size() == n, "surface motion",
                "one entry per beam of the scan", surface_motion ? surface_motion->size() : 0);
  if (points.empty()) {
    out.assign(n, BeamDynamics{});
  } else {
    assign_gap_dynamics(scan, surfaces, points, config, workspace, out);
  }
  if (surface_motion) add_surface_motion(scan, *surface_motion, out);
}

namespace {

void assign_gap_dynamics(const PolarScan& scan, const ScanSurfaces& surfaces,
                         const std::vector<GapPoint>& points, const ScanPropagationConfig& config,
                         ScanPropagationWorkspace& workspace, std::vector<BeamDynamics>& out) {
  const std::size_t n = scan.size();
  // Every entry is written whole by the last loop below: the dynamics are 72 bytes a beam,
  // and each pass over them (a fill, a separate loop for the neighbours) cost a microsecond.
  out.resize(n);
  const double a0 = scan.angle_min();
  // Gap points in counter-clockwise order from the scan's first beam. The bearing is taken
  // from the position (the paper's arctan(p_j)), which is what the velocity model moves.
  std::vector<double>& off = workspace.offsets;
  off.resize(points.size());
  for (std::size_t j = 0; j < points.size(); ++j) {
    off[j] = bearing_offset(bearing_of(points[j].position), a0);
  }
  std::vector<std::size_t>& order = workspace.order;
  order.resize(points.size());
  std::iota(order.begin(), order.end(), 0);
  sort_by_offset(order, off);
  // The gap point observed in each beam (the nearest, if several share one), see below.
  std::vector<long>& own = workspace.own;
  own.assign(n, -1);
  for (std::size_t j = 0; j < points.size(); ++j) {
    const long b = scan.beam_at(bearing_of(points[j].position));
    if (b < 0) continue;
    long& o = own[static_cast<std::size_t>(b)];
    if (o < 0) {
      o = static_cast<long>(j);
      continue;
    }
    // The nearest; among points at one range (the two gap ends of a single-beam return,
    // tracked by two filters), the slower, then the less certain: a rule that does not
    // depend on the order of the list, which a mirrored scene reverses.
    const GapPoint& a = points[j];
    const GapPoint& c = points[static_cast<std::size_t>(o)];
    const double ra = a.position.norm(), rc = c.position.norm();
    const double sa = a.velocity.norm(), sc = c.velocity.norm();
    if (ra < rc - 1e-9 ||
        (ra <= rc + 1e-9 &&
         (sa < sc || (sa == sc && a.velocity_std.maxCoeff() > c.velocity_std.maxCoeff())))) {
      o = static_cast<long>(j);
    }
  }
  // Which gap points say that their surface moves, and the nearest of them each way along
  // every surface (see the header).
  std::vector<long>& mark = workspace.mark;
  mark.assign(n, -1);
  for (std::size_t i = 0; i < n; ++i) {
    if (own[i] >= 0 && returns_point(scan.kind(i)) &&
        is_motion_evidence(scan, surfaces, i, config.surface_jump)) {
      mark[i] = own[i];
    }
  }
  nearest_along(scan, surfaces, mark, true, workspace.right);
  nearest_along(scan, surfaces, mark, false, workspace.left);
  const std::vector<Candidate>& right = workspace.right;
  const std::vector<Candidate>& left = workspace.left;
  auto velocity_of = [&](long j) -> const Vec2& {
    return points[static_cast<std::size_t>(j)].velocity;
  };
  // Each gap point's speed and sigma_v, once: the loop over the beams took them per beam (up
  // to five square roots a beam on a surface with tracked points).
  std::vector<double>& speed = workspace.speed;
  std::vector<double>& sigma_v = workspace.sigma_v;
  speed.resize(points.size());
  sigma_v.resize(points.size());
  for (std::size_t j = 0; j < points.size(); ++j) {
    speed[j] = points[j].velocity.norm();
    const Vec2& sd = points[j].velocity_std;
    // A NaN or negative sigma (a broken input) counts as unknown: the initial 1 m/s is not
    // known here, so the largest finite reach is taken through the cap.
    sigma_v[j] = sd.allFinite() && sd.minCoeff() >= 0.0 ? sd.maxCoeff() : kUnknownVelocityStd;
  }
  auto speed_of = [&](long j) { return speed[static_cast<std::size_t>(j)]; };
  auto std_of = [&](long j) { return sigma_v[static_cast<std::size_t>(j)]; };
  auto is_moving = [&](long j) {
    const double s = speed_of(j);
    return s >= config.min_speed && s > 0.0;
  };
  const std::size_t m = order.size();
  std::size_t next = 0;  // first sorted point with offset > the beam's
  for (std::size_t i = 0; i < n; ++i) {
    // The gap points either side of the beam's bearing.
    const double oi = static_cast<double>(i) * scan.angle_increment();
    while (next < m && off[order[next]] <= oi) ++next;
    long rhs = -1, lhs = -1;
    if (next > 0) rhs = static_cast<long>(order[next - 1]);
    else if (scan.full_circle()) rhs = static_cast<long>(order[m - 1]);
    if (next < m) lhs = static_cast<long>(order[next]);
    else if (scan.full_circle()) lhs = static_cast<long>(order[0]);
    BeamDynamics& d = out[i];
    d = BeamDynamics{};
    d.right_neighbour = rhs;
    d.left_neighbour = lhs;
    if (!returns_point(scan.kind(i))) continue;
    const Candidate& r = right[i];
    const Candidate& l = left[i];
    if (r.point >= 0 && l.point >= 0 && r.point != l.point &&
        are_similar(velocity_of(l.point), speed_of(l.point), velocity_of(r.point),
                    speed_of(r.point), config.min_speed)) {
      d.model_point = r.arc <= l.arc ? r.point : l.point;  // diagnostics only
      d.velocity_std = std::max(std_of(r.point), std_of(l.point));
      d.dynamic = true;
      d.velocity = 0.5 * (velocity_of(l.point) + velocity_of(r.point));
    } else {
      // The nearer along the surface (the beam's own point has arc 0). Arcs within 1e-6 m
      // are a tie (sums of chords in opposite directions round apart, and a mirrored scan
      // rounds the other way): it goes to the slower, with the larger sigma_v of the two, and
      // with equal speeds to neither (static), so the mirrored scene gives the mirrored
      // assignment.
      Candidate c = r.point >= 0 ? r : l;
      double sigma = c.point >= 0 ? std_of(c.point) : 0.0;
      bool still = false;
      if (r.point >= 0 && l.point >= 0 && r.point != l.point) {
        const double sr = speed_of(r.point), sl = speed_of(l.point);
        if (l.arc < r.arc - 1e-6) {
          c = l;
          sigma = std_of(l.point);
        } else if (l.arc <= r.arc + 1e-6) {
          c = sl < sr ? l : r;
          sigma = std::max(std_of(l.point), std_of(r.point));
          still = sl == sr;
        }
      }
      if (c.point < 0 || c.arc > config.moving_extent) continue;
      d.model_point = c.point;
      d.velocity_std = sigma;
      if (still || !is_moving(c.point)) continue;
      d.dynamic = true;
      d.velocity = velocity_of(c.point);
    }
    const Vec2 p = scan.point(i);
    const double r2 = p.squaredNorm();
    if (r2 > 0.0) {
      d.range_rate = p.dot(d.velocity) / std::sqrt(r2);
      d.bearing_rate = cross(p, d.velocity) / r2;
    }
  }
}

}  // namespace

}  // namespace dynamic_gap
