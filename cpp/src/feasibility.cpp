#include "dynamic_gap/feasibility.hpp"

#include <cmath>
#include <sstream>

#include "dynamic_gap/errors.hpp"

namespace dynamic_gap {

void FeasibilityConfig::validate() const {
  require_config(std::isfinite(lifespan_margin) && lifespan_margin >= 0.0,
                 "feasibility.lifespan_margin", "finite and >= 0", lifespan_margin);
  require_config(std::isfinite(static_speed) && static_speed >= 0.0, "feasibility.static_speed",
                 "finite and >= 0", static_speed);
}

const char* to_string(Infeasibility reason) {
  switch (reason) {
    case Infeasibility::None: return "none";
    case Infeasibility::NoAvailableSegment: return "no_available_segment";
    case Infeasibility::NotConvex: return "not_convex";
    case Infeasibility::Kinematic: return "kinematic";
    case Infeasibility::ClosesFirst: return "closes_first";
    case Infeasibility::PassesOutside: return "passes_outside";
    case Infeasibility::Unreachable: return "unreachable";
  }
  return "unknown";
}

namespace {

/// A time as `os << t` writes it.
std::string format_seconds(double t) {
  std::ostringstream os;
  os << t;
  return os.str();
}

/// Whether the goal of the tube's segment k may be reached after the horizon: the last
/// segment of an untruncated tube whose gap outlives the horizon (static, or every gap when
/// the horizon is not to be treated as the gap's end).
bool beyond_horizon_allowed(const GapTube& tube, long k, const FeasibilityConfig& config) {
  if (k < 0 || k + 1 != static_cast<long>(tube.segments.size()) || tube.truncated) return false;
  if (!config.reject_beyond_horizon) return true;
  const Gap& g = tube.segments[static_cast<std::size_t>(k)].gap;
  return g.right().velocity.norm() < config.static_speed && g.left().velocity.norm() < config.static_speed;
}

FeasibilityResult attempt(const GapTube& tube, std::size_t k, const Vec2& robot, double robot_speed,
                          std::optional<Vec2> waypoint, const FeasibilityConfig& config) {
  const TubeSegment& seg = tube.segments[k];
  FeasibilityResult r;
  r.segment = static_cast<long>(k);
  r.start_time = seg.start;
  r.start_position = robot;
  // The reason is written only for a failure: formatting it for every feasible attempt cost
  // a visible share of the feasibility stage.
  std::ostringstream why;
  auto fail = [&](Infeasibility failure) {
    r.failure = failure;
    r.reason = "segment " + std::to_string(k) + " (from t=" + format_seconds(seg.start) + " s): " + why.str();
    return r;
  };
  const double span = seg.gap.angular_span();
  // goals.hpp needs a convex gap; manipulated gaps are, propagated ones may have widened.
  if (!(span > 0.0 && span < kPi)) {
    why << "gap span " << span << " rad is not in (0, pi)";
    return fail(Infeasibility::NotConvex);
  }
  r.goal = place_gap_goal(seg.gap, waypoint);
  // PN from the robot's position: the geometry relative to the robot, translated back after.
  r.interception = parallel_navigation(r.goal.position - robot, r.goal.velocity, robot_speed);
  r.interception.point += robot;
  if (!r.interception.feasible) {
    why << r.interception.reason;
    return fail(Infeasibility::Kinematic);
  }
  const bool last = k + 1 == tube.segments.size();
  // The last segment of an untruncated tube ends at the horizon, where the gap does not die:
  // no latency margin there.
  const bool open_ended = last && !tube.truncated;
  const double allowed = seg.lifespan - (open_ended ? 0.0 : config.lifespan_margin);
  if (!beyond_horizon_allowed(tube, static_cast<long>(k), config) && r.interception.time > allowed) {
    const char* what = last ? (tube.truncated ? "changes" : "reaches the horizon")
                            : (tube.segments[k + 1].available ? "is interrupted" : "closes");
    why << "the gap " << what << " at t=" << seg.start + seg.lifespan
        << " s, before the robot intercepts its goal at t=" << r.arrival_time() << " s";
    return fail(Infeasibility::ClosesFirst);
  }
  const GapPoint& pr = seg.gap.right();
  const GapPoint& pl = seg.gap.left();
  if (config.require_passing &&
      !passes_between(r.goal.position - robot, pr.position - robot, pr.velocity,
                      pl.position - robot, pl.velocity, r.interception.time)) {
    why << "the PN course crosses the gap's line outside the gap before the goal";
    return fail(Infeasibility::PassesOutside);
  }
  r.feasible = true;
  r.failure = Infeasibility::None;
  return r;
}

}  // namespace

FeasibilityResult evaluate_tube(const GapTube& tube, double robot_speed,
                                std::optional<Vec2> waypoint, const FeasibilityConfig& config) {
  config.validate();
  require_input(std::isfinite(robot_speed) && robot_speed > 0.0, "robot_speed", "finite and > 0",
                robot_speed);
  std::optional<FeasibilityResult> first_failure;
  std::size_t failures = 0;
  Vec2 robot = Vec2::Zero();  // held while a segment is closed
  for (std::size_t k = 0; k < tube.segments.size(); ++k) {
    const TubeSegment& seg = tube.segments[k];
    if (!seg.available) continue;
    FeasibilityResult r = attempt(tube, k, robot, robot_speed, waypoint, config);
    if (r.feasible) return r;
    if (r.failure != Infeasibility::ClosesFirst) {
      if (first_failure) r.reason += " (after: " + first_failure->reason + ")";
      return r;
    }
    // The segment ended before the intercept: the robot flew the PN heading all along it.
    robot += polar_point(robot_speed * seg.lifespan, r.interception.heading);
    ++failures;
    if (!first_failure) first_failure = std::move(r);
  }
  if (!first_failure) {
    FeasibilityResult r;
    r.failure = Infeasibility::NoAvailableSegment;
    r.reason = "the gap is closed over the whole horizon";
    return r;
  }
  if (failures > 1) {
    first_failure->reason +=
        " (and " + std::to_string(failures - 1) + " later available segment(s) end first too)";
  }
  return *first_failure;
}

std::vector<FeasibilityResult> evaluate_tubes(const std::vector<GapTube>& tubes,
                                              double robot_speed, std::optional<Vec2> waypoint,
                                              const FeasibilityConfig& config) {
  std::vector<FeasibilityResult> out;
  out.reserve(tubes.size());
  for (const GapTube& t : tubes) out.push_back(evaluate_tube(t, robot_speed, waypoint, config));
  return out;
}

FeasibilityResult evaluate_tube(const GapTube& tube, const RolloutConfig& robot,
                                const StartMotion& start, std::optional<Vec2> waypoint,
                                const FeasibilityConfig& config) {
  robot.validate();
  FeasibilityResult r = evaluate_tube(tube, robot.max_speed, waypoint, config);
  if (!r.feasible) return r;
  Trajectory limited;
  try {
    limited = rollout_tube_to_goal(tube, robot, waypoint, start);
  } catch (const InvalidInput&) {
    // A segment the robot would still have to traverse has no goal (span >= pi).
    r.feasible = false;
    r.failure = Infeasibility::NotConvex;
    r.reason = "a segment of the tube is not convex: no goal to roll out toward";
    return r;
  }
  r.reach_time = limited.arrival_time;
  if (!limited.arrival_time && beyond_horizon_allowed(tube, r.segment, config)) return r;
  std::ostringstream why;
  if (!limited.arrival_time) {
    why << ", the robot does not reach the goal within the horizon (" << robot.horizon
        << " s; PN at full speed from rest: t=" << r.arrival_time() << " s)";
  } else {
    const std::size_t k = static_cast<std::size_t>(limited.arrival_segment);
    const TubeSegment& seg = tube.segments.at(k);
    const bool open_ended = k + 1 == tube.segments.size() && !tube.truncated;
    const double deadline =
        open_ended ? robot.horizon : seg.start + seg.lifespan - config.lifespan_margin;
    if (*limited.arrival_time <= deadline + 1e-9) return r;
    why << ", the robot reaches the goal of segment " << k << " at t=" << *limited.arrival_time
        << " s, after t=" << deadline << " s (the gap's end at t=" << seg.start + seg.lifespan
        << " s minus feasibility.lifespan_margin)";
  }
  std::ostringstream limits;
  limits << "from its present speed " << start.velocity.norm() << " m/s, at most "
         << robot.max_linear_acceleration << " m/s^2";
  if (robot.model == RobotModel::DifferentialDrive)
    limits << " and turning at most " << robot.max_angular_velocity << " rad/s";
  r.feasible = false;
  r.failure = Infeasibility::Unreachable;
  r.reason = limits.str() + why.str();
  return r;
}

bool arrives_by(const Trajectory& limited, double deadline) {
  return limited.arrival_time && *limited.arrival_time <= deadline + 1e-9;
}

std::vector<FeasibilityResult> evaluate_tubes(const std::vector<GapTube>& tubes,
                                              const RolloutConfig& robot, const StartMotion& start,
                                              std::optional<Vec2> waypoint,
                                              const FeasibilityConfig& config) {
  std::vector<FeasibilityResult> out;
  out.reserve(tubes.size());
  for (const GapTube& t : tubes) out.push_back(evaluate_tube(t, robot, start, waypoint, config));
  return out;
}

std::vector<FeasibleTube> prune_infeasible(const std::vector<GapTube>& tubes,
                                           const std::vector<FeasibilityResult>& results) {
  require_input(tubes.size() == results.size(), "results", "one per tube (tubes: " +
                std::to_string(tubes.size()) + ")", results.size());
  std::vector<FeasibleTube> out;
  for (std::size_t i = 0; i < tubes.size(); ++i) {
    if (results[i].feasible) out.push_back({tubes[i], results[i]});
  }
  return out;
}

}  // namespace dynamic_gap
