#include "dynamic_gap/goals.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "dynamic_gap/errors.hpp"

namespace dynamic_gap {

namespace {
double ccw_span(const Vec2& right, const Vec2& left) {
  const double d = wrap_angle(bearing_of(left) - bearing_of(right));
  return d < 0.0 ? d + kTwoPi : d;
}

/// goal_kappa's rule; `span_out` is set to NaN when the points are unusable, or to the span
/// when it is not in (0, pi): goal_kappa throws for both, try_place_gap_goal declines.
std::optional<double> kappa_of(const GapPoint& right, const GapPoint& left, std::optional<Vec2> waypoint,
                               double& span_out) {
  const Vec2& pr = right.position;
  const Vec2& pl = left.position;
  span_out = std::numeric_limits<double>::quiet_NaN();
  if (!(pr.allFinite() && pl.allFinite() && pr.norm() > 0.0 && pl.norm() > 0.0)) return std::nullopt;
  const double span = ccw_span(pr, pl);
  span_out = span;
  if (!(span > 0.0 && span < kPi)) return std::nullopt;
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

GapGoal combined(const Gap& gap, double kappa) {
  GapGoal g;
  g.kappa = kappa;
  g.position = g.kappa * gap.left().position + (1.0 - g.kappa) * gap.right().position;
  g.velocity = g.kappa * gap.left().velocity + (1.0 - g.kappa) * gap.right().velocity;
  return g;
}

}  // namespace

double goal_kappa(const GapPoint& right, const GapPoint& left, std::optional<Vec2> waypoint) {
  double span = 0.0;
  const std::optional<double> kappa = kappa_of(right, left, waypoint, span);
  if (kappa) return *kappa;
  require_input(!std::isnan(span), "gap points", "finite and away from the robot",
                right.position.norm());
  require_input(false, "gap span", "in (0, pi) (reduce it first)", span);
  return 0.5;  // not reached
}

GapGoal place_gap_goal(const Gap& gap, std::optional<Vec2> waypoint) {
  return combined(gap, goal_kappa(gap.right(), gap.left(), waypoint));
}

std::optional<GapGoal> try_place_gap_goal(const Gap& gap, std::optional<Vec2> waypoint) {
  double span = 0.0;
  const std::optional<double> kappa = kappa_of(gap.right(), gap.left(), waypoint, span);
  if (!kappa) return std::nullopt;
  return combined(gap, *kappa);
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
