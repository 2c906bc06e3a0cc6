#include "dynamic_gap/manipulation.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

#include "dynamic_gap/errors.hpp"

namespace dynamic_gap {

namespace {

/// Moves a gap point to a new position, keeping range and bearing consistent with it.
void place(GapPoint& p, const Vec2& position) {
  p.position = position;
  p.range = position.norm();
  p.bearing = bearing_of(position);
}

/// Rotates a gap point's state (position and velocities) rigidly about the robot by a (rad).
void rotate_state(GapPoint& p, double a) {
  const Mat2 r = rotation(a);
  place(p, r * p.position);
  p.velocity = r * p.velocity;
  p.relative_velocity = r * p.relative_velocity;
}

/// Counter-clockwise angle from bearing a to bearing b, in [0, 2pi).
double ccw_angle(double from, double to) {
  const double d = wrap_angle(to - from);
  return d < 0.0 ? d + kTwoPi : d;
}

}  // namespace

void ManipulationConfig::validate() const {
  require_config(std::isfinite(robot_radius) && robot_radius > 0.0, "manipulation.robot_radius",
                 "finite and > 0", robot_radius);
  require_config(std::isfinite(inflation_ratio) && inflation_ratio >= 1.0,
                 "manipulation.inflation_ratio", "finite and >= 1", inflation_ratio);
  require_config(std::isfinite(radial_conversion_angle) && radial_conversion_angle >= 0.0 &&
                     radial_conversion_angle < kPi,
                 "manipulation.radial_conversion_angle", "in [0, pi)", radial_conversion_angle);
  require_config(std::isfinite(max_convex_span) && max_convex_span > 0.0 &&
                     max_convex_span < kPi,
                 "manipulation.max_convex_span", "in (0, pi)", max_convex_span);
  require_config(std::isfinite(max_inflation_angle) && max_inflation_angle > 0.0 &&
                     max_inflation_angle < kPi / 2.0,
                 "manipulation.max_inflation_angle", "in (0, pi/2)", max_inflation_angle);
}

const char* to_string(DropReason reason) {
  switch (reason) {
    case DropReason::PointTooClose:
      return "point_too_close";
    case DropReason::SidesCross:
      return "sides_cross";
    case DropReason::InflationDegenerate:
      return "inflation_degenerate";
  }
  return "unknown";
}

bool convert_radial_gap(Gap& gap, const ManipulationConfig& config, const PolarScan* scan) {
  if (gap.kind != GapKind::Radial) return false;
  const Side near = gap.near_side();
  const Side far = opposite(near);
  const GapPoint& pivot = gap.point(near);
  GapPoint& moved = gap.point(far);
  const double turn = side_sign(far) * config.radial_conversion_angle;
  Vec2 position = pivot.position + rotation(turn) * (moved.position - pivot.position);
  long new_beam = -1;
  if (scan != nullptr && scan->size() > 0) {
    const long from = scan->beam_at(bearing_of(moved.position));
    new_beam = scan->beam_at(bearing_of(position));
    if (from < 0 || new_beam < 0) return false;  // the pivoted point would leave the view
    // Beams run counter-clockwise: walk from the old far beam toward the new one.
    const long n = static_cast<long>(scan->size());
    const long step = far == Side::Left ? 1 : -1;
    double nearest = position.norm();
    for (long i = from, count = 0; i != new_beam && count < n; ++count) {
      i += step;
      if (i < 0 || i >= n) {
        if (!scan->full_circle()) return false;
        i = (i + n) % n;
      }
      nearest = std::min(nearest, scan->range(static_cast<std::size_t>(i)));
    }
    position = position.normalized() * nearest;
  }
  place(moved, position);
  if (new_beam >= 0) moved.beam = static_cast<std::size_t>(new_beam);
  moved.velocity = pivot.velocity;
  moved.relative_velocity = pivot.relative_velocity;
  moved.velocity_std = pivot.velocity_std;
  moved.fov_edge = false;
  gap.kind = GapKind::Swept;
  return true;
}

GapPoint inflate_point(const GapPoint& point, Side side, double inflated_radius) {
  const double r = point.position.norm();
  if (!(std::isfinite(r) && r > inflated_radius)) {  // the rule's text is built only to throw
    require_input(false, "gap point range", "> r_infl = " + std::to_string(inflated_radius), r);
  }
  const double alpha = std::asin(inflated_radius / r);
  const double beta = kPi / 2.0 - alpha;
  const double h = inflated_radius / std::sin(beta);
  // Inward normal of the line of sight: counter-clockwise for Right, clockwise for Left.
  const Vec2 inward = rotation(-side_sign(side) * kPi / 2.0) * (point.position / r);
  GapPoint out = point;
  place(out, point.position + h * inward);
  return out;
}

std::optional<DropReason> inflate_gap(const Gap& gap, const ManipulationConfig& config,
                                      ManipulatedGap& out,
                                      std::optional<double> preferred_bearing) {
  const double r_infl = config.inflated_radius();
  std::array<double, 2> alpha{};
  for (Side s : kSides) {
    const double r = gap.point(s).position.norm();
    if (!(r > r_infl)) return DropReason::PointTooClose;
    alpha[static_cast<int>(s)] = std::asin(r_infl / r);
  }
  // Checked after both sides: a point within r_infl is the more basic reason.
  for (Side s : kSides) {
    if (alpha[static_cast<int>(s)] > config.max_inflation_angle) {
      return DropReason::InflationDegenerate;
    }
  }
  const double a_r = alpha[0], a_l = alpha[1];
  // Span from the positions: they are the truth, range/bearing may be stale in hand-made gaps.
  const double raw = ccw_angle(bearing_of(gap.right().position), bearing_of(gap.left().position));
  const double span = raw > 0.0 ? raw : kTwoPi;  // equal bearings: all the way round
  const double left_after = span - a_r - a_l;
  if (!(left_after > 0.0)) return DropReason::SidesCross;

  out.gap = gap;
  out.inflation_angle = alpha;
  out.reduction_angle = {0.0, 0.0};
  out.reduced = false;
  for (Side s : kSides) out.gap.point(s) = inflate_point(gap.point(s), s, r_infl);

  // Bearings measured counter-clockwise from the inflated right point. A reflex gap can
  // reach round onto the other side of an inflated point's angular extent
  // [beta_s - alpha_s, beta_s + alpha_s]: the clear window is [lo, hi].
  const double lo = std::max(0.0, left_after + 2.0 * a_l - kTwoPi);
  const double hi = std::min(left_after, kTwoPi - 2.0 * a_r);
  if (lo == 0.0 && hi == left_after && left_after <= config.max_convex_span) return std::nullopt;

  const double width = std::min(config.max_convex_span, hi - lo);
  const double right_bearing = out.gap.right().bearing;
  double centre = 0.5 * (lo + hi);
  if (preferred_bearing) {
    const double c = ccw_angle(right_bearing, *preferred_bearing);
    if (c >= lo && c <= hi) {
      centre = c;
    } else {  // outside the clear window: the nearer end, measured both ways round
      const double past_hi = c > hi ? c - hi : c + kTwoPi - hi;
      const double before_lo = c < lo ? lo - c : lo + kTwoPi - c;
      centre = past_hi < before_lo ? hi : lo;
    }
  }
  const double w0 = std::clamp(centre - 0.5 * width, lo, hi - width);
  const double w1 = w0 + width;
  out.reduction_angle = {w0, left_after - w1};
  for (Side s : kSides) {
    rotate_state(out.gap.point(s), -side_sign(s) * out.reduction_angle[static_cast<int>(s)]);
  }
  out.reduced = true;
  return std::nullopt;
}

ManipulationResult manipulate_gaps(const std::vector<Gap>& gaps,
                                   const std::vector<Ungap>& ungaps,
                                   const ManipulationConfig& config, const PolarScan* scan,
                                   std::optional<Vec2> waypoint) {
  ManipulationResult result;
  manipulate_gaps(gaps, ungaps, config, scan, waypoint, result.gaps, result.dropped);
  return result;
}

namespace {
/// "gap i: reason (r_infl ..., ranges ... / ... m, span ... rad)" into `detail`, whose capacity
/// is reused (dropped gaps are routine: a cycle must not allocate for their text).
void describe_drop(std::string& detail, std::size_t i, DropReason why, double inflated_radius,
                   const Gap& g) {
  char text[192];
  const int n = std::snprintf(text, sizeof text, "gap %zu: %s (r_infl %g m, ranges %g / %g m, span %g rad)", i,
                              to_string(why), inflated_radius, g.right().position.norm(),
                              g.left().position.norm(), g.angular_span());
  detail.assign(text, static_cast<std::size_t>(std::clamp(n, 0, static_cast<int>(sizeof text) - 1)));
}

bool on_an_ungap(const std::vector<Ungap>& ungaps, std::size_t gap, Side side) {
  return std::any_of(ungaps.begin(), ungaps.end(), [&](const Ungap& u) {
    return std::any_of(kSides.begin(), kSides.end(), [&](Side s) {
      return u.point(s).gap == gap && u.point(s).side == side;
    });
  });
}
}  // namespace

void manipulate_gaps(const std::vector<Gap>& gaps, const std::vector<Ungap>& ungaps,
                     const ManipulationConfig& config, const PolarScan* scan,
                     std::optional<Vec2> waypoint, std::vector<ManipulatedGap>& manipulated,
                     std::vector<DroppedGap>& dropped, SparePool<DroppedGap>* spares) {
  config.validate();
  std::optional<double> preferred;
  if (waypoint && waypoint->allFinite() && waypoint->norm() > 0.0) preferred = bearing_of(*waypoint);

  manipulated.clear();
  if (spares != nullptr) {
    spares->reclaim(dropped);
  } else {
    dropped.clear();
  }
  for (std::size_t i = 0; i < gaps.size(); ++i) {
    Gap g = gaps[i];
    bool converted = false;
    if (g.kind == GapKind::Radial) {
      // Only points not attached to ungaps are moved, so that no dynamics are neglected.
      const Side far = opposite(g.near_side());
      if (!on_an_ungap(ungaps, i, far) && g.point(far).ungap_id < 0) {
        converted = convert_radial_gap(g, config, scan);
      }
    }
    ManipulatedGap m;
    const std::optional<DropReason> why = inflate_gap(g, config, m, preferred);
    if (why) {
      DroppedGap& d = spares != nullptr ? spares->append(dropped) : dropped.emplace_back();
      d.source = i;
      d.reason = *why;
      describe_drop(d.detail, i, *why, config.inflated_radius(), g);
      continue;
    }
    m.source = i;
    m.converted = converted;
    manipulated.push_back(std::move(m));
  }
}

}  // namespace dynamic_gap
