#include "dynamic_gap/projection.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

#include "dynamic_gap/errors.hpp"

namespace dynamic_gap {

void ProjectionConfig::validate() const {
  require_config(std::isfinite(unsafe_radius) && unsafe_radius > 0.0, "projection.unsafe_radius",
                 "> 0", unsafe_radius);
  require_config(std::isfinite(zero_radius) && zero_radius > unsafe_radius,
                 "projection.zero_radius", "> projection.unsafe_radius", zero_radius);
  require_config(std::isfinite(join_distance) && join_distance >= 0.0,
                 "projection.join_distance", ">= 0", join_distance);
  require_config(std::isfinite(check_time) && check_time >= 0.0, "projection.check_time", ">= 0",
                 check_time);
  require_config(std::isfinite(min_clearance) && min_clearance > 0.0, "projection.min_clearance",
                 "> 0", min_clearance);
}

double projection_potential(double distance, const ProjectionConfig& config) {
  if (!(distance > 0.0)) return std::numeric_limits<double>::infinity();
  const double ru = config.unsafe_radius, rz = config.zero_radius;
  return (ru / distance - ru / rz) / (1.0 - ru / rz);
}

namespace {

constexpr double kDistanceEps = 1e-9;
constexpr int kBisections = 20;

/// The point of the scan surface nearest to x (infinite coordinates without points).
Vec2 nearest_surface_point(const std::vector<Vec2>& pts, const Vec2& x, double join) {
  const double inf = std::numeric_limits<double>::infinity();
  Vec2 best(inf, inf);
  double best_d2 = inf;
  auto consider = [&](const Vec2& q) {
    const double d2 = (q - x).squaredNorm();
    if (d2 < best_d2) {
      best_d2 = d2;
      best = q;
    }
  };
  const std::size_t n = pts.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& a = pts[i];
    if (!a.allFinite()) continue;
    consider(a);
    if (n < 2) continue;
    const Vec2& b = pts[(i + 1) % n];
    if (!b.allFinite() || (b - a).norm() > join) continue;
    const Vec2 ab = b - a;
    const double len2 = ab.squaredNorm();
    if (len2 > 0.0) consider(a + std::clamp((x - a).dot(ab) / len2, 0.0, 1.0) * ab);
  }
  return best;
}

/// Whether the scan surface comes nearer to x than floor, i.e. whether
/// |nearest_surface_point(pts, x, join) - x| < floor, decided on the same candidates with the
/// same arithmetic (the norm of the nearest is the smallest norm), over the beams i of `near`
/// only: the caller lists every i whose point or segment to i + 1 can be within floor of x.
bool closer_than(const std::vector<Vec2>& pts, const std::uint32_t* near, std::size_t count,
                 const Vec2& x, double floor, double join) {
  const std::size_t n = pts.size();
  auto closer = [&](const Vec2& q) { return std::sqrt((q - x).squaredNorm()) < floor; };
  for (std::size_t s = 0; s < count; ++s) {
    const std::size_t i = near[s];
    const Vec2& a = pts[i];
    if (!a.allFinite()) continue;
    if (closer(a)) return true;
    if (n < 2) continue;
    const Vec2& b = pts[(i + 1) % n];
    if (!b.allFinite() || (b - a).norm() > join) continue;
    const Vec2 ab = b - a;
    const double len2 = ab.squaredNorm();
    if (len2 > 0.0 && closer(a + std::clamp((x - a).dot(ab) / len2, 0.0, 1.0) * ab)) return true;
  }
  return false;
}

/// Displacement over time t of a robot commanded with body velocity v and yaw rate w.
Vec2 displacement(const Vec2& v, double w, double t) {
  if (std::abs(w) < 1e-9) return v * t;
  const double s = std::sin(w * t) / w, c = (1.0 - std::cos(w * t)) / w;
  return {s * v.x() - c * v.y(), c * v.x() + s * v.y()};
}

}  // namespace

double scan_distance(const std::vector<Vec2>& scan_points, const Vec2& position,
                     const ProjectionConfig& config) {
  return (nearest_surface_point(scan_points, position, config.join_distance) - position).norm();
}

ProjectionResult project_command(const Command& command, const std::vector<Vec2>& scan_points,
                                 RobotModel model, const ProjectionConfig& config) {
  config.validate();
  require_input(command.linear_velocity.allFinite() && std::isfinite(command.angular_velocity),
                "command", "finite", command.linear_velocity.transpose());
  ProjectionResult out;
  out.command = command;
  if (!config.enabled) return out;
  const Vec2 q = nearest_surface_point(scan_points, Vec2::Zero(), config.join_distance);
  if (!q.allFinite()) return out;  // no points
  out.nearest_distance = q.norm();
  out.psi = projection_potential(out.nearest_distance, config);
  if (out.nearest_distance > 0.0) out.nearest_direction = q / out.nearest_distance;
  const double lambda = std::clamp(out.psi, 0.0, 1.0);
  const Vec2& n = out.nearest_direction;

  // 1. The projection operator for the nearest surface point.
  Vec2 v = command.linear_velocity;
  if (model == RobotModel::Holonomic) {
    const double c = v.dot(n);
    if (c > 0.0) v -= lambda * c * n;
  } else {
    if (v.x() * n.x() > 0.0) v.x() *= 1.0 - lambda * n.x() * n.x();
  }

  // 2. Over check_time, no closer than min(d_min, r_c).
  const double floor = std::min(out.nearest_distance, config.min_clearance) - kDistanceEps;
  // The check visits only the points that can come within floor of a displacement: it is at
  // most |v| check_time long (a chord of the arc), and a point or its segment (at most
  // join_distance long) farther than floor + join + that from the robot cannot (the bisection
  // below made step 2 cost 21 passes over the whole scan). Up to kNear of them are listed on
  // the stack; beyond that, all points are visited.
  constexpr std::size_t kNear = 1024;
  std::array<std::uint32_t, kNear> near;
  std::size_t near_count = 0;
  bool listed = false;
  auto safe = [&](double scale) {
    const Vec2 d = displacement(scale * v, command.angular_velocity, config.check_time);
    if (!listed) return scan_distance(scan_points, d, config) >= floor;
    return !closer_than(scan_points, near.data(), near_count, d, floor, config.join_distance);
  };
  if (config.check_time > 0.0 && v.norm() > 0.0) {
    const double reach = std::max(floor, 0.0) + config.join_distance +
                         v.norm() * config.check_time * (1.0 + 1e-9) + 1e-6;
    listed = scan_points.size() <= std::numeric_limits<std::uint32_t>::max();
    for (std::size_t i = 0; listed && i < scan_points.size(); ++i) {
      // A non-finite point is never a candidate, but its segment is not either: skip it too.
      if (!(scan_points[i].squaredNorm() <= reach * reach)) continue;
      if (near_count == kNear) listed = false;
      else near[near_count++] = static_cast<std::uint32_t>(i);
    }
  }
  if (config.check_time > 0.0 && v.norm() > 0.0 && !safe(1.0)) {
    double lo = 0.0, hi = 1.0;  // safe(lo) holds: standing still keeps d_min
    for (int k = 0; k < kBisections; ++k) {
      const double mid = 0.5 * (lo + hi);
      (safe(mid) ? lo : hi) = mid;
    }
    v *= lo;
  }
  out.command.linear_velocity = v;
  out.active = v != command.linear_velocity;
  return out;
}

}  // namespace dynamic_gap
