#include "dynamic_gap/feasibility.hpp"

#include <cmath>
#include <algorithm>
#include <cstdio>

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

/// Writes a failure's reason into `reason`, reusing its capacity: printf's %g is what
/// `std::ostream << double` writes (precision 6), and no stream or temporary string is made,
/// so a tube that fails every cycle allocates nothing once its verdict has held a reason.
class Reason {
 public:
  explicit Reason(std::string& out) : out_(out) { out_.clear(); }
  template <typename... Args>
  Reason& add(const char* format, Args... args) {
    char buf[256];
    const int n = std::snprintf(buf, sizeof buf, format, args...);
    if (n > 0) out_.append(buf, std::min<std::size_t>(static_cast<std::size_t>(n), sizeof buf - 1));
    return *this;
  }
  Reason& add(const std::string& text) {
    out_ += text;
    return *this;
  }

 private:
  std::string& out_;
};

/// Whether the goal of the tube's segment k may be reached after the horizon: the last
/// segment of an untruncated tube whose gap outlives the horizon (static, or every gap when
/// the horizon is not to be treated as the gap's end).
bool beyond_horizon_allowed(const GapTube& tube, long k, const FeasibilityConfig& config) {
  if (k < 0 || k + 1 != static_cast<long>(tube.segments.size()) || tube.truncated) return false;
  if (!config.reject_beyond_horizon) return true;
  const Gap& g = tube.segments[static_cast<std::size_t>(k)].gap;
  return g.right().velocity.norm() < config.static_speed && g.left().velocity.norm() < config.static_speed;
}

/// A verdict to be written afresh, keeping the capacity of its strings.
void reset(FeasibilityResult& r) {
  r.feasible = false;
  r.failure = Infeasibility::NoAvailableSegment;
  r.reason.clear();
  r.segment = -1;
  r.start_time = 0.0;
  r.start_position = Vec2::Zero();
  r.goal = GapGoal{};
  r.interception.feasible = false;
  r.interception.reason.clear();
  r.interception.heading = r.interception.time = r.interception.theta_e = r.interception.theta_g = 0.0;
  r.interception.point = Vec2::Zero();
  r.reach_time.reset();
}

/// PN toward the goal of segment k from `robot`, into r (reset first).
/// @return whether the segment's goal is intercepted in time.
bool attempt(const GapTube& tube, std::size_t k, const Vec2& robot, double robot_speed,
             std::optional<Vec2> waypoint, const FeasibilityConfig& config, FeasibilityResult& r) {
  const TubeSegment& seg = tube.segments[k];
  reset(r);
  r.segment = static_cast<long>(k);
  r.start_time = seg.start;
  r.start_position = robot;
  // The reason is written only for a failure: formatting it (even constructing the stream)
  // for every feasible attempt cost a visible share of the feasibility stage.
  auto fail = [&](Infeasibility failure) {
    r.failure = failure;
    return Reason(r.reason).add("segment %zu (from t=%g s): ", k, seg.start);
  };
  const double span = seg.gap.angular_span();
  // goals.hpp needs a convex gap; manipulated gaps are, propagated ones may have widened.
  if (!(span > 0.0 && span < kPi)) {
    fail(Infeasibility::NotConvex).add("gap span %g rad is not in (0, pi)", span);
    return false;
  }
  r.goal = place_gap_goal(seg.gap, waypoint);
  // PN from the robot's position: the geometry relative to the robot, translated back after.
  parallel_navigation_into(r.goal.position - robot, r.goal.velocity, robot_speed, r.interception);
  r.interception.point += robot;
  if (!r.interception.feasible) {
    fail(Infeasibility::Kinematic).add(r.interception.reason);
    return false;
  }
  const bool last = k + 1 == tube.segments.size();
  // The last segment of an untruncated tube ends at the horizon, where the gap does not die:
  // no latency margin there.
  const bool open_ended = last && !tube.truncated;
  const double allowed = seg.lifespan - (open_ended ? 0.0 : config.lifespan_margin);
  if (!beyond_horizon_allowed(tube, static_cast<long>(k), config) && r.interception.time > allowed) {
    const char* what = last ? (tube.truncated ? "changes" : "reaches the horizon")
                            : (tube.segments[k + 1].available ? "is interrupted" : "closes");
    fail(Infeasibility::ClosesFirst)
        .add("the gap %s at t=%g s, before the robot intercepts its goal at t=%g s", what,
             seg.start + seg.lifespan, r.arrival_time());
    return false;
  }
  const GapPoint& pr = seg.gap.right();
  const GapPoint& pl = seg.gap.left();
  if (config.require_passing &&
      !passes_between(r.goal.position - robot, pr.position - robot, pr.velocity,
                      pl.position - robot, pl.velocity, r.interception.time)) {
    fail(Infeasibility::PassesOutside)
        .add("the PN course crosses the gap's line outside the gap before the goal");
    return false;
  }
  r.feasible = true;
  r.failure = Infeasibility::None;
  return true;
}

/// evaluate_tube (PN) into `out`; `first_failure` is scratch.
void evaluate_pn(const GapTube& tube, double robot_speed, std::optional<Vec2> waypoint,
                 const FeasibilityConfig& config, FeasibilityResult& out,
                 FeasibilityResult& first_failure) {
  config.validate();
  require_input(std::isfinite(robot_speed) && robot_speed > 0.0, "robot_speed", "finite and > 0",
                robot_speed);
  bool failed_before = false;
  std::size_t failures = 0;
  Vec2 robot = Vec2::Zero();  // held while a segment is closed
  for (std::size_t k = 0; k < tube.segments.size(); ++k) {
    const TubeSegment& seg = tube.segments[k];
    if (!seg.available) continue;
    if (attempt(tube, k, robot, robot_speed, waypoint, config, out)) return;
    if (out.failure != Infeasibility::ClosesFirst) {
      if (failed_before) {
        out.reason += " (after: ";
        out.reason += first_failure.reason;
        out.reason += ')';
      }
      return;
    }
    // The segment ended before the intercept: the robot flew the PN heading all along it.
    robot += polar_point(robot_speed * seg.lifespan, out.interception.heading);
    ++failures;
    // Copies, not swaps: each string keeps its own capacity across cycles.
    if (!failed_before) first_failure = out;
    failed_before = true;
  }
  if (!failed_before) {
    reset(out);
    out.failure = Infeasibility::NoAvailableSegment;
    out.reason.assign("the gap is closed over the whole horizon");
    return;
  }
  out = first_failure;
  if (failures > 1) {
    char buf[96];
    std::snprintf(buf, sizeof buf, " (and %zu later available segment(s) end first too)",
                  failures - 1);
    out.reason += buf;
  }
}

/// Whether the kinematic check must pass whatever the rollout does, for a tube whose PN
/// check passed on segment k: the robot can meet a goal only on an available segment, so when
/// the only one is the last segment of an untruncated tube (deadline: the horizon, which
/// bounds every arrival) and an arrival beyond the horizon is allowed there, no outcome of the
/// rollout is Unreachable. A start the rollout would reject is not decided here.
bool reach_cannot_fail(const GapTube& tube, long k, const StartMotion& start,
                       const FeasibilityConfig& config) {
  const std::size_t n = tube.segments.size();
  if (k + 1 != static_cast<long>(n) || !beyond_horizon_allowed(tube, k, config)) return false;
  for (std::size_t i = 0; i + 1 < n; ++i)
    if (tube.segments[i].available) return false;
  return start.velocity.allFinite() && std::isfinite(start.angular_velocity);
}

/// The kinematic evaluate_tube into `out`, the tube's goals placed into `goals`.
void evaluate_kinematic(const GapTube& tube, const RolloutConfig& robot, const StartMotion& start,
                        std::optional<Vec2> waypoint, const FeasibilityConfig& config,
                        std::vector<GapGoal>& goals, FeasibilityResult& out,
                        FeasibilityResult& scratch, bool skip_decided) {
  robot.validate();
  evaluate_pn(tube, robot.max_speed, waypoint, config, out, scratch);
  FeasibilityResult& r = out;
  if (!r.feasible) return;
  RolloutArrival limited;
  bool placed = false;
  try {
    placed = place_tube_goals(tube, waypoint, goals);
    if (placed && !(skip_decided && reach_cannot_fail(tube, r.segment, start, config)))
      limited = tube_arrival(tube, goals, robot, start);
  } catch (const InvalidInput&) {
    placed = false;
  }
  if (!placed) {
    // A segment the robot would still have to traverse has no goal (span >= pi).
    r.feasible = false;
    r.failure = Infeasibility::NotConvex;
    r.reason.assign("a segment of the tube is not convex: no goal to roll out toward");
    return;
  }
  r.reach_time = limited.time;  // empty also where the rollout was skipped
  if (!limited.time && beyond_horizon_allowed(tube, r.segment, config)) return;
  double deadline = 0.0;
  if (limited.time) {
    const std::size_t k = static_cast<std::size_t>(limited.segment);
    const TubeSegment& seg = tube.segments.at(k);
    const bool open_ended = k + 1 == tube.segments.size() && !tube.truncated;
    deadline = open_ended ? robot.horizon : seg.start + seg.lifespan - config.lifespan_margin;
    if (*limited.time <= deadline + 1e-9) return;
  }
  r.feasible = false;
  r.failure = Infeasibility::Unreachable;
  Reason why(r.reason);
  why.add("from its present speed %g m/s, at most %g m/s^2", start.velocity.norm(),
          robot.max_linear_acceleration);
  if (robot.model == RobotModel::DifferentialDrive)
    why.add(" and turning at most %g rad/s", robot.max_angular_velocity);
  if (!limited.time) {
    why.add(", the robot does not reach the goal within the horizon (%g s; PN at full speed from "
            "rest: t=%g s)", robot.horizon, r.arrival_time());
  } else {
    const std::size_t k = static_cast<std::size_t>(limited.segment);
    const TubeSegment& seg = tube.segments[k];
    why.add(", the robot reaches the goal of segment %zu at t=%g s, after t=%g s (the gap's end "
            "at t=%g s minus feasibility.lifespan_margin)", k, *limited.time, deadline,
            seg.start + seg.lifespan);
  }
}

}  // namespace

FeasibilityResult evaluate_tube(const GapTube& tube, double robot_speed,
                                std::optional<Vec2> waypoint, const FeasibilityConfig& config) {
  FeasibilityResult out, scratch;
  evaluate_pn(tube, robot_speed, waypoint, config, out, scratch);
  return out;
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
  FeasibilityResult out, scratch;
  std::vector<GapGoal> goals;
  evaluate_kinematic(tube, robot, start, waypoint, config, goals, out, scratch, false);
  return out;
}

bool arrives_by(const Trajectory& limited, double deadline) {
  return limited.arrival_time && *limited.arrival_time <= deadline + 1e-9;
}

std::vector<FeasibilityResult> evaluate_tubes(const std::vector<GapTube>& tubes,
                                              const RolloutConfig& robot, const StartMotion& start,
                                              std::optional<Vec2> waypoint,
                                              const FeasibilityConfig& config) {
  FeasibilityWorkspace workspace;
  std::vector<FeasibilityResult> out;
  evaluate_tubes(tubes, robot, start, waypoint, config, workspace, out);
  return out;
}

void evaluate_tubes(const std::vector<GapTube>& tubes, const RolloutConfig& robot,
                    const StartMotion& start, std::optional<Vec2> waypoint,
                    const FeasibilityConfig& config, FeasibilityWorkspace& workspace,
                    std::vector<FeasibilityResult>& out) {
  workspace.spare_results.resize(out, tubes.size());
  for (FeasibilityResult& r : out) {
    if (r.reason.capacity() < FeasibilityWorkspace::kReasonCapacity) r.reason.reserve(FeasibilityWorkspace::kReasonCapacity);
  }
  if (workspace.goals.size() < tubes.size()) workspace.goals.resize(tubes.size());
  for (std::size_t i = 0; i < tubes.size(); ++i) {
    workspace.goals[i].clear();
    evaluate_kinematic(tubes[i], robot, start, waypoint, config, workspace.goals[i], out[i],
                       workspace.scratch, workspace.skip_decided_rollouts);
  }
}

std::vector<FeasibleTube> prune_infeasible(const std::vector<GapTube>& tubes,
                                           const std::vector<FeasibilityResult>& results) {
  if (tubes.size() != results.size()) {
    require_input(false, "results", "one per tube (tubes: " + std::to_string(tubes.size()) + ")",
                  results.size());
  }
  std::vector<FeasibleTube> out;
  for (std::size_t i = 0; i < tubes.size(); ++i) {
    if (results[i].feasible) out.push_back({tubes[i], results[i]});
  }
  return out;
}

}  // namespace dynamic_gap
