#include "dynamic_gap/goals.hpp"

#include <algorithm>
#include <cmath>

#include "dynamic_gap/errors.hpp"

namespace dynamic_gap {

namespace {
double ccw_span(const Vec2& right, const Vec2& left) {
  const double d = wrap_angle(bearing_of(left) - bearing_of(right));
  return d < 0.0 ? d + kTwoPi : d;
}
}  // namespace

double goal_kappa(const GapPoint& right, const GapPoint& left, std::optional<Vec2> waypoint) {
  const Vec2& pr = right.position;
  const Vec2& pl = left.position;
  require_input(pr.allFinite() && pl.allFinite() && pr.norm() > 0.0 && pl.norm() > 0.0,
                "gap points", "finite and away from the robot", pr.norm());
  const double span = ccw_span(pr, pl);
  require_input(span > 0.0 && span < kPi, "gap span", "in (0, pi) (reduce it first)", span);
  if (!waypoint || !waypoint->allFinite() || waypoint->norm() == 0.0) return 0.5;
  const double c = ccw_span(pr, *waypoint);
  double offset = c;  // from the right point, counter-clockwise
  if (c > span) offset = (c - span) < (kTwoPi - c) ? span : 0.0;  // nearer side
  if (offset <= 0.0) return 0.0;
  if (offset >= span) return 1.0;
  const Vec2 u = polar_point(1.0, bearing_of(pr) + offset);
  const double cr = cross(pr, u), cl = cross(pl, u);  // cr > 0 > cl inside a convex gap
  return std::clamp(cr / (cr - cl), 0.0, 1.0);
}

GapGoal place_gap_goal(const Gap& gap, std::optional<Vec2> waypoint) {
  GapGoal g;
  g.kappa = goal_kappa(gap.right(), gap.left(), waypoint);
  g.position = g.kappa * gap.left().position + (1.0 - g.kappa) * gap.right().position;
  g.velocity = g.kappa * gap.left().velocity + (1.0 - g.kappa) * gap.right().velocity;
  return g;
}

std::optional<GapGoal> place_ungap_goal(const GapPoint& right_end, const GapPoint& left_end,
                                        double inflated_radius, std::optional<Vec2> waypoint) {
  require_input(std::isfinite(inflated_radius) && inflated_radius > 0.0, "inflated_radius",
                "finite and > 0", inflated_radius);
  const double span = ccw_span(right_end.position, left_end.position);
  if (!(span > 0.0 && span < kPi)) return std::nullopt;
  GapGoal g;
  g.kappa = goal_kappa(right_end, left_end, waypoint);
  const Vec2 chord_point = g.kappa * left_end.position + (1.0 - g.kappa) * right_end.position;
  const double back = inflated_radius + 0.5 * (left_end.position - right_end.position).norm();
  const double r = chord_point.norm();
  if (!(r > back)) return std::nullopt;
  g.position = chord_point * ((r - back) / r);
  g.velocity = g.kappa * left_end.velocity + (1.0 - g.kappa) * right_end.velocity;
  return g;
}

}  // namespace dynamic_gap
