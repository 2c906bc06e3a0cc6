/// @file synthetic_scene.hpp
/// @brief Test utility: exact ray casting of a 2D scene of discs and segments, in the
///        robot frame, to build LaserScans with known geometry.
#pragma once

#include <cmath>
#include <limits>
#include <vector>

#include "dynamic_gap/geometry.hpp"
#include "dynamic_gap/scan.hpp"

namespace dynamic_gap::testing {

struct Disc {
  Vec2 center;
  double radius;
};
struct Segment {
  Vec2 a, b;
};

struct Scene {
  std::vector<Disc> discs;
  std::vector<Segment> segments;

  /// Distance along the unit ray u from the origin to the first surface, or +inf.
  double cast(const Vec2& u) const {
    double best = std::numeric_limits<double>::infinity();
    for (const Disc& d : discs) {
      // |t u - c|^2 = r^2  ->  t^2 - 2 t (u.c) + |c|^2 - r^2 = 0
      const double b = u.dot(d.center);
      const double disc = b * b - (d.center.squaredNorm() - d.radius * d.radius);
      if (disc < 0.0) continue;
      const double s = std::sqrt(disc);
      const double t = (b - s > 0.0) ? b - s : b + s;
      if (t > 0.0) best = std::min(best, t);
    }
    for (const Segment& g : segments) {
      const Vec2 e = g.b - g.a;
      const double den = cross(u, e);
      if (std::abs(den) < 1e-12) continue;
      const double t = cross(g.a, e) / den;   // along the ray
      const double s = cross(g.a, u) / den;   // along the segment
      if (t > 0.0 && s >= 0.0 && s <= 1.0) best = std::min(best, t);
    }
    return best;
  }

  /// A scan of n beams from angle_min with the given increment; beyond range_max -> +inf.
  LaserScan scan(int n, double angle_min, double increment, double range_max = 5.0,
                 double range_min = 0.05) const {
    LaserScan s;
    s.angle_min = angle_min;
    s.angle_increment = increment;
    s.range_min = range_min;
    s.range_max = range_max;
    s.ranges.resize(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) {
      const double th = angle_min + i * increment;
      const double r = cast({std::cos(th), std::sin(th)});
      s.ranges[static_cast<std::size_t>(i)] =
          r > range_max ? std::numeric_limits<double>::infinity() : r;
    }
    return s;
  }

  /// A full 360 degree scan of n beams starting at -pi.
  LaserScan full_scan(int n, double range_max = 5.0) const {
    return scan(n, -kPi, kTwoPi / n, range_max);
  }

  /// The same scene seen from a robot at pose (x, y, yaw) in this scene's frame.
  Scene seen_from(const Vec2& position, double yaw) const {
    const Mat2 r = rotation(-yaw);
    Scene out;
    for (const Disc& d : discs) out.discs.push_back({r * (d.center - position), d.radius});
    for (const Segment& g : segments) out.segments.push_back({r * (g.a - position), r * (g.b - position)});
    return out;
  }

  /// Reflection about the x axis.
  Scene mirrored() const {
    Scene out;
    for (const Disc& d : discs) out.discs.push_back({{d.center.x(), -d.center.y()}, d.radius});
    for (const Segment& g : segments) out.segments.push_back({{g.a.x(), -g.a.y()}, {g.b.x(), -g.b.y()}});
    return out;
  }
};

/// A convex 5.5 x 4.4 m room with a 1 m doorway in the middle of every side and nothing
/// outside: every gap point is a wall end, a fixed world point, so every tracked velocity is
/// an error.
inline std::vector<Segment> doorway_room() {
  const double x0 = -2.5, x1 = 3.0, y0 = -2.2, y1 = 2.2, h = 0.5;
  const double xm = 0.5 * (x0 + x1), ym = 0.5 * (y0 + y1);
  return {{{x0, y0}, {xm - h, y0}}, {{xm + h, y0}, {x1, y0}}, {{x1, y0}, {x1, ym - h}},
          {{x1, ym + h}, {x1, y1}}, {{x1, y1}, {xm + h, y1}}, {{xm - h, y1}, {x0, y1}},
          {{x0, y1}, {x0, ym + h}}, {{x0, ym - h}, {x0, y0}}};
}

}  // namespace dynamic_gap::testing
