#include "dynamic_gap/planner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <limits>
#include <sstream>
#include <utility>

#include "dynamic_gap/errors.hpp"
#include "dynamic_gap/goals.hpp"
#include "dynamic_gap/scan_surfaces.hpp"

namespace dynamic_gap {
namespace {

/// Track id pair that marks a trajectory straight to the waypoint (no gap behind it).
constexpr long kWaypointTrack = -2;
/// Track id pair that marks an evasive straight trajectory.
constexpr long kEvasiveTrack = -3;
/// Directions tried for an evasive trajectory.
constexpr int kEvasiveDirections = 16;
/// Where an escape stops, as fractions of the free run in its direction.
constexpr double kEvasiveStops[] = {0.25, 0.5, 1.0};
/// Candidate trajectories prepared at construction (tubes, receding ungaps, the waypoint and
/// the escapes a cycle takes on; more are made when a cycle needs them).
constexpr std::size_t kPreparedCandidates = 96;
/// Characters reserved for PlannerOutput::reason and the switch detail.
constexpr std::size_t kReasonCapacity = 256;
/// Track index of a reverse escape in direction k: k + kReverseIndexOffset (forward: k).
constexpr long kReverseIndexOffset = kEvasiveDirections;
/// Escapes shorter than this (m) are not worth a candidate.
constexpr double kMinEvasiveRun = 0.1;
/// How far short of r_infl from the return that ends its free run an escape stops (m). Run
/// to r_infl exactly, an escape beside a wall collided when re-scored against the next scan
/// (the wall sampled at other bearings, odometry noise: 1-8 mm nearer) and was dropped, and
/// the robot flipped between escapes cycle after cycle (corridor_approaching, holonomic).
constexpr double kEvasiveStopMargin = 0.05;
/// Farther than this a path point is a corrupt value, not a place (m): distances to it
/// overflow (a finite path point at 1e300 m made every terminal cost infinite).
constexpr double kMaxPathDistance = 1e6;

/// How far the tracking reference may run ahead of the robot's progress along the plan (s).
constexpr double kMaxReferenceLead = 0.2;

/// The ranking of escapes and of early-evasion alternatives: of the candidates i in
/// [first, kept.size()) with a clearance kept[i] (NaN: not a candidate), the cheapest of those
/// that keep within `tolerance` of the clearest; -1 when there is none. Clearances nearer
/// than the tolerance are alike (see SwitchingConfig::evasion_tolerance): ranked by
/// clearance alone, an escape that backed along the wall ahead of a person (keeping them
/// beyond the lookahead a little longer) beat standing aside, cycle after cycle.
long clearest_then_cheapest(const std::vector<double>& kept, const std::vector<TrajectoryCost>& costs,
                            std::size_t first, double tolerance) {
  double clearest = -std::numeric_limits<double>::infinity();
  for (std::size_t i = first; i < kept.size(); ++i) {
    if (kept[i] > clearest) clearest = kept[i];
  }
  long best = -1;
  for (std::size_t i = first; i < kept.size(); ++i) {
    if (!(kept[i] >= clearest - tolerance)) continue;
    if (best < 0 || costs[i].total < costs[static_cast<std::size_t>(best)].total) best = static_cast<long>(i);
  }
  return best;
}

/// Milliseconds since a start point; diagnostics only.
class Stopwatch {
 public:
  double lap() {
    const auto now = std::chrono::steady_clock::now();
    const double ms = std::chrono::duration<double, std::milli>(now - last_).count();
    last_ = now;
    return ms;
  }

 private:
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};

void require_positive(double v, const char* field) {
  require_config(std::isfinite(v) && v > 0.0, field, "finite and > 0", v);
}

/// p*: the first path point at least `distance` away, else the goal (the last point).
Vec2 local_waypoint(const std::vector<Vec2>& path, double distance) {
  for (const Vec2& p : path) {
    if (p.norm() >= distance) return p;
  }
  return path.back();
}

/// Points of every beam that sees something (robot frame): what the safety filter avoids.
void obstacle_points(const PolarScan& scan, std::vector<Vec2>& pts) {
  pts.clear();
  for (std::size_t i = 0; i < scan.size(); ++i) {
    if (scan.is_obstacle(i)) pts.push_back(scan.point(i));
  }
}

/// True when every return of the scan is more than `clearance` from the segment between the
/// robot and p: the corridor to p is free now.
bool corridor_clear(const PolarScan& scan, const Vec2& p, double clearance) {
  const double len2 = p.squaredNorm();
  for (std::size_t i = 0; i < scan.size(); ++i) {
    if (!scan.is_obstacle(i)) continue;
    const Vec2 q = scan.point(i);
    const double s = len2 > 0.0 ? std::clamp(q.dot(p) / len2, 0.0, 1.0) : 0.0;
    if ((q - s * p).norm() <= clearance) return false;
  }
  return true;
}

/// How far the robot can drive from the origin along the unit direction u before its centre
/// comes within `clearance` of a return of the scan (at most `limit`).
double free_run(const PolarScan& scan, const Vec2& u, double clearance, double limit) {
  double run = limit;
  for (std::size_t i = 0; i < scan.size(); ++i) {
    if (!scan.is_obstacle(i)) continue;
    const Vec2 q = scan.point(i);
    const double along = q.dot(u);
    const double lateral = std::abs(u.x() * q.y() - u.y() * q.x());
    if (along <= 0.0 || lateral >= clearance) continue;
    run = std::min(run, std::max(0.0, along - std::sqrt(clearance * clearance - lateral * lateral)));
  }
  return run;
}

/// Whether the disc of `radius` about `end` lies within the bearings `scan` covers: a scan
/// all round sees every direction; a partial one (a depth camera, a laser blocked behind)
/// says nothing about the space outside its field of view.
bool in_view(const PolarScan& scan, const Vec2& end, double radius) {
  if (scan.full_circle()) return true;
  if (scan.size() == 0) return false;
  const double span = scan.angle_increment() * static_cast<double>(scan.size() - 1);
  const double distance = end.norm();
  if (distance <= radius) return false;
  const double half = std::asin(radius / distance);
  const double first = bearing_offset(bearing_of(end) - half, scan.angle_min());
  return first + 2.0 * half <= span;
}

/// Whether beam `bearing` of the scan holds a reading: inside the field of view, and a return
/// or a measured free range (not a long run of invalid readings, which says nothing).
bool reads_at(const PolarScan& scan, double bearing) {
  const long i = scan.beam_at(bearing);
  if (i < 0) return false;
  const BeamKind k = scan.kind(static_cast<std::size_t>(i));
  return k != BeamKind::Unknown && k != BeamKind::Blocked;
}

/// Whether the scan saw where a straight run from the origin to `end` (unit direction u)
/// goes: the bearings of its end, and of the two sides of the robot's clearance (+- clearance
/// across u) half-way and at the end, hold readings (reads_at). A TurtleBot2's laser may not
/// see behind: a reverse escape backs only into what the scan shows, where free_run found
/// the returns that stop it. (Every escape, forward too, must end in view: in_view. This
/// asks more of a reverse one, which the robot drives without ever facing it.)
bool run_seen(const PolarScan& scan, const Vec2& end, const Vec2& u, double clearance) {
  const Vec2 side = clearance * Vec2(-u.y(), u.x());
  const Vec2 half = 0.5 * end;
  for (const Vec2& p : {end, Vec2(half + side), Vec2(half - side), Vec2(end + side), Vec2(end - side)})
    if (!reads_at(scan, bearing_of(p))) return false;
  return true;
}

/// The gaps with every velocity set to zero: the static-world planner's view.
/// `gaps` with every velocity zero (the static-gap mode), into `out`.
void freeze(const std::vector<Gap>& gaps, std::vector<Gap>& out) {
  out = gaps;
  for (Gap& g : out) {
    for (Side s : kSides) {
      g.point(s).velocity.setZero();
      g.point(s).relative_velocity.setZero();
    }
  }
}

void stop(PlannerOutput& out, Status status, const std::string& reason) {
  out.status = status;
  out.reason = reason;
  out.command = Command{};
}

/// stop() with a printf-formatted reason written into out.reason's own buffer: for the
/// outcomes that recur cycle after cycle (nothing safe, the goal reached), which must not
/// allocate.
template <typename... Args>
void stop_formatted(PlannerOutput& out, Status status, const char* format, Args... args) {
  char text[512];
  const int n = std::snprintf(text, sizeof text, format, args...);
  out.status = status;
  out.reason.assign(text, static_cast<std::size_t>(std::clamp(n, 0, static_cast<int>(sizeof text) - 1)));
  out.command = Command{};
}

}  // namespace

std::string mode_name(PlannerMode mode) {
  switch (mode) {
    case PlannerMode::DynamicGapPlus: return "dgap+";
    case PlannerMode::DynamicGap: return "dgap";
    case PlannerMode::StaticGap: return "static-gap";
  }
  return "unknown";
}

void RobotConfig::validate() const {
  require_positive(radius, "robot.radius");
  require_config(std::isfinite(inflation_ratio) && inflation_ratio >= 1.0, "robot.inflation_ratio",
                 "finite and >= 1", inflation_ratio);
  require_positive(max_linear_velocity, "robot.max_linear_velocity");
  require_positive(max_angular_velocity, "robot.max_angular_velocity");
}

void HorizonConfig::validate() const {
  require_positive(horizon, "horizon.horizon");
  require_positive(step, "horizon.step");
  require_config(step <= horizon, "horizon.step", "<= horizon.horizon", step);
}

void GoalConfig::validate() const {
  require_positive(waypoint_distance, "goal.waypoint_distance");
  require_positive(xy_tolerance, "goal.xy_tolerance");
}

PlannerConfig::PlannerConfig() {
  perception.detection.min_gap_width = 0.0;  // kMinGapWidthPerRadius * robot.radius
  rollout.pass_distance = 0.0;                // kPassDistancePerRadius * robot.radius
}

PlannerConfig PlannerConfig::resolved() const {
  PlannerConfig c = *this;
  // 0 = not set: follows the robot's size.
  if (c.perception.detection.min_gap_width == 0.0)
    c.perception.detection.min_gap_width = kMinGapWidthPerRadius * robot.radius;
  if (c.rollout.pass_distance == 0.0) c.rollout.pass_distance = kPassDistancePerRadius * robot.radius;
  c.manipulation.robot_radius = robot.radius;
  c.manipulation.inflation_ratio = robot.inflation_ratio;
  c.scoring.inflated_radius = c.projection.min_clearance = robot.radius * robot.inflation_ratio;
  c.rollout.model = c.control.model = robot.model;
  c.rollout.max_speed = c.control.max_linear_velocity = robot.max_linear_velocity;
  c.rollout.max_angular_velocity = c.control.max_angular_velocity = robot.max_angular_velocity;
  c.perception.surfaces.pose_jump_distance = c.control.odometry_jump_distance;
  c.perception.surfaces.pose_jump_angle = c.control.odometry_jump_angle;
  c.rollout.max_linear_acceleration = c.control.max_linear_acceleration;
  c.rollout.max_angular_acceleration = c.control.max_angular_acceleration;
  c.rollout.max_reverse_speed = c.control.max_reverse_velocity;
  c.rollout.horizon = c.propagation.horizon = c.scan_propagation.horizon = horizon.horizon;
  c.rollout.step = c.scan_propagation.step = horizon.step;
  // Propagation samples events finer than the trajectory (it bisects each change); it must
  // not be coarser than the trajectory step.
  c.propagation.step = std::min(c.propagation.step, horizon.step);
  c.propagation.truncate_at_first_change = mode == PlannerMode::DynamicGap;
  return c;
}

void PlannerConfig::validate() const {
  robot.validate();
  horizon.validate();
  goal.validate();
  const PlannerConfig c = resolved();
  // control.* first: rollout.* holds copies of its limits, and an error must name the
  // parameter the user set, not the copy.
  c.control.validate();
  c.perception.validate();
  c.manipulation.validate();
  c.propagation.validate();
  c.feasibility.validate();
  c.rollout.validate();
  c.scan_propagation.validate();
  c.scoring.validate();
  c.switching.validate();
  c.projection.validate();
  // An unknown beam is an obstacle at unknown_range for the scoring, and a trajectory through
  // a gap in unknown space drives toward it for the whole horizon: nearer than v_e * T + r_infl
  // every such trajectory collides with it and the robot refuses to move.
  const ScanConfig& scan = c.perception.scan;
  const double reach = robot.max_linear_velocity * horizon.horizon + c.scoring.inflated_radius;
  if (scan.nan_means == NanMeaning::Unknown && scan.unknown_range < reach) {
    std::ostringstream rule;
    rule << ">= robot.max_linear_velocity * horizon.horizon + robot.radius * robot.inflation_ratio = " << reach
         << " m when scan.nan_means is unknown";
    require_config(false, "perception.scan.unknown_range", rule.str(), scan.unknown_range);
  }
}

Planner::Planner(const PlannerConfig& config)
    : config_((config.validate(), config.resolved())),
      perception_(config_.perception),
      scorer_(config_.scoring) {
  // Rollouts that cannot change a feasibility verdict are skipped (FeasibilityWorkspace): the
  // verdicts are the same, and such a tube's reach_time is left empty ("not checked").
  scratch_.feasibility.skip_decided_rollouts = true;
  // The trajectory pools filled up front, as a real-time loop preallocates: the escapes are
  // at most kEvasiveDirections x kEvasiveStops and appear only in some cycles, so a pool
  // grown on demand allocated whenever a cycle needed more escapes than any before it.
  // Room per trajectory: four samples per horizon step (rollouts add event points).
  longest_trajectory_ = 4 * (static_cast<std::size_t>(std::ceil(config_.horizon.horizon / config_.horizon.step)) + 1);
  // At most one forward and one reverse escape per direction and stop.
  const std::size_t escapes = 2 * kEvasiveDirections * std::size(kEvasiveStops);
  for (auto [pool, count] : {std::pair{&evasive_pool_, escapes}, std::pair{&trajectories_, kPreparedCandidates}}) {
    std::vector<Trajectory> prepared(count);
    for (Trajectory& t : prepared) t.points.reserve(longest_trajectory_);
    pool->reclaim(prepared);
  }
}

void Planner::retune(const PlannerConfig& config) {
  PlannerConfig next = config;
  next.perception = config_.perception;
  next.validate();
  config_ = next.resolved();
  scorer_ = TrajectoryScorer(config_.scoring);
}

void Planner::reset() {
  perception_.reset();
  drop_tracked();
  perceived_.reset();
  last_plan_time_.reset();
  motion_.reset();
  odometry_.reset();
}

void Planner::make_candidates(const PerceptionOutput& perceived, PlannerOutput& out,
                              const Vec2& waypoint, bool waypoint_is_goal, const StartMotion& start) {
  Stopwatch watch;
  stages_written_ = true;
  const bool dynamic = config_.mode != PlannerMode::StaticGap;
  const bool with_ungaps = config_.mode == PlannerMode::DynamicGapPlus;
  if (!dynamic) freeze(perceived.gaps, scratch_.frozen);
  const std::vector<Gap>& gaps = dynamic ? perceived.gaps : scratch_.frozen;
  static const std::vector<Ungap> no_ungaps;
  const std::vector<Ungap>& ungaps = with_ungaps ? perceived.ungaps : no_ungaps;

  manipulate_gaps(gaps, ungaps, config_.manipulation, &*perceived.scan, waypoint, out.manipulated,
                  out.dropped, &dropped_pool_);
  std::vector<Gap>& manipulated = scratch_.manipulated;
  manipulated.clear();
  for (const ManipulatedGap& m : out.manipulated) manipulated.push_back(m.gap);
  out.timings.manipulation = watch.lap();

  propagate_gaps(manipulated, perceived.full_circle, config_.propagation, scratch_.propagation, out.tubes);
  out.timings.propagation = watch.lap();

  evaluate_tubes(out.tubes, config_.rollout, start, waypoint, config_.feasibility, scratch_.feasibility,
                 out.feasibility);
  out.timings.feasibility = watch.lap();

  std::vector<std::array<long, 2>>& ids = scratch_.ids;
  for (std::size_t i = 0; i < out.tubes.size(); ++i) {
    if (!out.feasibility[i].feasible) continue;
    // A feasible tube has its goals placed (a later segment without a goal on its chord,
    // span >= pi, makes it infeasible), so its rollout cannot fail.
    Trajectory& t = slot(trajectories_, out.candidates);
    rollout_tube_into(out.tubes[i], scratch_.feasibility.goals[i], config_.rollout, t);
    t.source = TrajectorySource::GapTube;
    t.index = static_cast<long>(i);
    const Gap& g = out.tubes[i].segments.front().gap;
    ids.push_back({g.right().track_id, g.left().track_id});
  }
  // Receding ungaps: trail the obstacle that makes them [paper: Ungap Detection].
  for (std::size_t u = 0; u < ungaps.size(); ++u) {
    if (!ungaps[u].receding) continue;
    const GapPointRef& r = ungaps[u].point(Side::Right);
    const GapPointRef& l = ungaps[u].point(Side::Left);
    const GapPoint& right_end = gaps[r.gap].point(r.side);
    const GapPoint& left_end = gaps[l.gap].point(l.side);
    const std::optional<GapGoal> goal = place_ungap_goal(
        right_end, left_end, config_.manipulation.inflated_radius(), waypoint);
    if (!goal) continue;
    // The same kinematic check as for tubes: reached from the present motion in the horizon.
    if (!ungap_arrival(*goal, config_.rollout, start).by(config_.horizon.horizon)) continue;
    Trajectory& t = slot(trajectories_, out.candidates);
    rollout_ungap_into(*goal, config_.rollout, t);
    t.source = TrajectorySource::Ungap;
    t.index = static_cast<long>(u);
    ids.push_back({right_end.track_id, left_end.track_id});
  }
  // The waypoint itself when nothing stands between it and the robot. A gap exists only at
  // an obstacle edge or at range_max, so a robot in a room whose walls are all in range has
  // no gap toward a goal inside the room; the authors' code hid this by counting the
  // farthest return of each scan as "free". Scoring still checks this candidate against the
  // propagated scans, so moving obstacles are accounted for.
  // When p* is the goal the trajectory stops there: driving pass_distance past it, as a gap
  // trajectory passes its gap, ran a goal 0.7 m before a dead end's wall into the wall, so
  // the candidate was never safe (test_trajectory_to_a_goal_near_a_wall_stops_at_the_goal).
  if (corridor_clear(*perceived.scan, waypoint, config_.manipulation.inflated_radius())) {
    Trajectory& t = slot(trajectories_, out.candidates);
    if (waypoint_is_goal) {
      rollout_to_rest_into(waypoint, config_.rollout, t);
    } else {
      rollout_goal_into(GapGoal{waypoint, Vec2::Zero(), 0.5}, config_.rollout, t);
    }
    t.source = TrajectorySource::Waypoint;
    t.index = -1;
    ids.push_back({kWaypointTrack, kWaypointTrack});
  }
  for (const Trajectory& t : out.candidates) longest_trajectory_ = std::max(longest_trajectory_, t.points.size());
  out.timings.rollout = watch.lap();
}

long Planner::add_evasive_candidates(const PolarScan& scan, PlannerOutput& out,
                                     const StartMotion& start,
                                     std::vector<std::array<long, 2>>& ids, bool early) {
  // When staying put is itself unsafe, or when the robot is boxed in: every candidate
  // collides at its first pose, i.e. the robot stands so close to something (a table
  // corner, inside r_infl of its inflated edge) that no trajectory can start, and would
  // wait there forever in a static scene (bench envs, 0 agents, diffdrive: 1-9 of 25
  // Factory/Hospital trials timed out so); or there is no candidate at all because the robot
  // stands too near a gap point for its gap to be inflated (manipulation drops it below
  // r_infl / sin(max_inflation_angle), while scoring lets a trajectory pass down to r_infl):
  // it waited at a doorway edge forever (test_robot_too_close_to_an_edge_to_inflate_its_gap).
  // Otherwise stopping is the safe choice in a static scene: escaping to nowhere in
  // particular while a gap is closed further ahead made a robot wander at a doorway.
  const bool every_candidate_starts_in_collision =
      !out.costs.empty() && std::all_of(out.costs.begin(), out.costs.end(), [](const TrajectoryCost& c) {
        return c.first_collision == 1;
      });
  const bool too_near_to_inflate =
      out.candidates.empty() &&
      std::any_of(out.dropped.begin(), out.dropped.end(), [](const DroppedGap& d) {
        return d.reason == DropReason::InflationDegenerate || d.reason == DropReason::PointTooClose;
      });
  const bool boxed_in = every_candidate_starts_in_collision || too_near_to_inflate;
  idle_trajectory_into(config_.rollout, scratch_.idle);
  const bool idle_safe = scored(scratch_.idle).safe();
  if (!early && !boxed_in && idle_safe) return -1;
  // Escapes drive straight and stop, short of the walls: straight runs to the horizon all
  // ended in a wall in a corridor, so none was safe and the robot stood in front of a
  // person walking down the corridor (corridor_approaching, holonomic: an agent contact);
  // stepping aside by half a metre and waiting lets the person pass.
  std::vector<Trajectory>& evasive = scratch_.evasive;
  evasive_pool_.reclaim(evasive);
  const double reach = config_.robot.max_linear_velocity * config_.horizon.horizon;
  const double clearance = config_.manipulation.inflated_radius();
  // A differential drive may back into a direction more than 90 degrees off its nose
  // (issue 12: turning round first spent the time a person walking at it left; bench
  // headon, 1.5 m: 27 of 200 trials touched though escapable): both the forward escape and
  // the tail-first one are scored there, each rolled out at its own speed limit.
  const bool may_reverse = config_.robot.model == RobotModel::DifferentialDrive &&
                           config_.control.max_reverse_velocity > 0.0;
  const auto add = [&](const Vec2& end, long index, Drive drive) {
    Trajectory& t = slot(evasive_pool_, evasive);
    // From the present motion within the acceleration limits, as the robot will drive it:
    // rolled out from rest at full speed at once, an escape looked safe that the robot,
    // still driving toward the person, could not make (head-on cases, bench headon).
    rollout_to_rest_into(end, config_.rollout, t, start, drive);
    // A holonomic robot escapes without turning: it need not face where it goes, and
    // turning away from the person it escapes from, with a sensor that does not see all
    // round, lost sight of them (bench faults, 180 degree field of view: the robot turned
    // its back on a person coming down the corridor, then chose escapes into them).
    if (config_.robot.model == RobotModel::Holonomic) {
      for (TrajectoryPoint& p : t.points) p.heading = 0.0;
    }
    // Reached (at rest) from the present motion within the horizon, as for tubes: the
    // arrival rest_arrival probes, read off the rollout instead of rolled out twice (the
    // probe was a third of an evasive cycle).
    // Where the rollout stops, in view too (see below): rolled out from the present motion,
    // a short escape can end a few centimetres off its aim, and that beside the edge of a
    // partial field of view was out of it (test_escape_in_view.py, with escapes 5 cm shorter).
    if (!RolloutArrival{t.arrival_time, t.arrival_segment}.by(config_.horizon.horizon) ||
        !in_view(scan, t.points.back().position, clearance)) {
      evasive_pool_.resize(evasive, evasive.size() - 1);
      return;
    }
    t.index = index;
  };
  for (int k = 0; k < kEvasiveDirections; ++k) {
    const Vec2 u = polar_point(1.0, kTwoPi * k / kEvasiveDirections);
    const double run = free_run(scan, u, clearance, reach);
    const bool behind = may_reverse && u.x() < -1e-9;  // strictly more than 90 degrees off
    for (double fraction : kEvasiveStops) {
      const double d = std::min(fraction * run, run - kEvasiveStopMargin);
      if (d < kMinEvasiveRun) continue;
      // Only into space the scan sees: free_run finds no return outside a partial field of
      // view, so an escape there looked free. Retreating so from a person, a robot with a
      // 180 degree sensor backed into a wall it no longer saw (bench faults, partial_fov).
      if (!in_view(scan, d * u, clearance)) continue;
      add(d * u, k, Drive::Forward);
      // Only into what the scan shows: never blind into a field of view's back.
      if (behind && run_seen(scan, d * u, u, clearance))
        add(d * u, k + kReverseIndexOffset, Drive::Reverse);
    }
  }
  for (const Trajectory& t : evasive) longest_trajectory_ = std::max(longest_trajectory_, t.points.size());
  std::vector<TrajectoryCost>& costs = scratch_.evasive_costs;
  scored(evasive, costs);
  long best = -1;
  const auto take = [&](std::size_t k) {
    const long index = static_cast<long>(out.candidates.size());
    slot(trajectories_, out.candidates) = evasive[k];  // copy-assigned into a spare's storage
    out.costs.push_back(costs[k]);
    ids.push_back({kEvasiveTrack, kEvasiveTrack});
    return index;
  };
  // Of the free escapes, the one that keeps farthest from everything (up to r_max, beyond
  // which every clearance is as good), then the cheapest: by cost alone the escape toward
  // the waypoint won, and with a person coming from there it ran toward the person
  // (Hospital, differential drive: forward at 0.5 m/s into a person walking at it). Kept
  // is also what it keeps standing at its end (rest_clearance): else the escape back
  // along a person's line, far from every wall, won over one out of the line beside a wall.
  // Early, the caller ranks them with the other candidates (by early evasion's clearance).
  if (early) {
    for (std::size_t k = 0; k < evasive.size(); ++k) {
      if (costs[k].safe()) take(k);
    }
    return -1;
  }
  const double enough = config_.scoring.max_distance;
  std::vector<double>& kept = scratch_.kept;
  kept.assign(out.candidates.size(), std::numeric_limits<double>::quiet_NaN());
  const std::size_t first = kept.size();
  for (std::size_t k = 0; k < evasive.size(); ++k) {
    if (!costs[k].safe()) continue;
    take(k);
    kept.push_back(std::min({costs[k].min_distance, rest_clearance(evasive[k]), enough}));
  }
  best = clearest_then_cheapest(kept, out.costs, first, 0.0);
  if (best >= 0 || idle_safe) return best;
  // Standing still collides with someone walking in and no escape is free of collision: the
  // escape that collides latest, and of those the one that comes least near, rather than a
  // stop. A stopped robot is walked into for certain (bench headon: the differential drive
  // stood for 2.4 s while a person walked into it); the escape gains time for the next cycle
  // to find a free one. Not when only static structure (or what a scan of unknown ranges
  // stands for) makes standing still collide: moving then is moving blind (the node drove
  // on a NaN-only scan, rostest node_bad_input).
  if (!(scratch_.moving.clearance(scratch_.idle) <= config_.scoring.inflated_radius)) return -1;
  long worst_best = -1;
  for (std::size_t k = 0; k < evasive.size(); ++k) {
    if (worst_best < 0) {
      worst_best = static_cast<long>(k);
      continue;
    }
    const TrajectoryCost& a = costs[k];
    const TrajectoryCost& b = costs[static_cast<std::size_t>(worst_best)];
    if (a.first_collision > b.first_collision ||
        (a.first_collision == b.first_collision && a.min_distance > b.min_distance)) {
      worst_best = static_cast<long>(k);
    }
  }
  return worst_best < 0 ? -1 : take(static_cast<std::size_t>(worst_best));
}

namespace {

/// Time of the point of `plan` nearest to `p`, among the points planned up to `until`; the
/// latest of equally near ones (a unicycle plan turning in place stays at one position).
double progress_along(const Trajectory& plan, const Vec2& p, double until) {
  const auto& pts = plan.points;
  double best_time = pts.front().time;
  double best = (pts.front().position - p).squaredNorm();
  for (std::size_t k = 1; k < pts.size() && pts[k - 1].time < until; ++k) {
    const TrajectoryPoint& a = pts[k - 1];
    const TrajectoryPoint& b = pts[k];
    const double t_end = std::min(b.time, until);
    const double dt = b.time - a.time;
    const Vec2 end = dt > 0.0 ? Vec2(a.position + (t_end - a.time) / dt * (b.position - a.position)) : b.position;
    const Vec2 d = end - a.position;
    const double len2 = d.squaredNorm();
    const double s = len2 > 0.0 ? std::clamp((p - a.position).dot(d) / len2, 0.0, 1.0) : 1.0;
    const double dist = (a.position + s * d - p).squaredNorm();
    if (dist <= best + 1e-12) {
      best = std::min(best, dist);
      best_time = a.time + s * (t_end - a.time);
    }
  }
  return best_time;
}

}  // namespace

void Planner::in_current_frame(const Tracked& t, const Pose2& now, double time, Trajectory& out) const {
  // Current robot pose in the planning frame of the tracked trajectory; the reference is the
  // plan at its own time since planning, so an offset from it is fed back by the controller.
  const Mat2 to_planning = rotation(-t.origin.yaw);
  const Vec2 position = to_planning * (now.position - t.origin.position);
  const double elapsed = time - t.planned_at;
  // ... but at most kMaxReferenceLead ahead of the robot's progress along it. The rollout
  // starts at full speed, which a robot under acceleration limits cannot: at 1 m/s and
  // 1 m/s^2 it falls 0.5 m (0.5 s) behind, the tracker (already at the speed limit) never
  // makes that up, and the remaining plan was re-scored as if the robot were 0.5 m further
  // on. Tracked on the clock alone, the canonical intersection (holonomic) timed out and
  // corridor_approaching collided; lateral and heading errors are fed back either way.
  const double progress = t.trajectory.empty() ? elapsed : progress_along(t.trajectory, position, elapsed);
  const double reference_time = std::min(elapsed, progress + kMaxReferenceLead);
  remaining_in_robot_frame(t.trajectory, reference_time, position, wrap_angle(now.yaw - t.origin.yaw), out);
}

Planner::CyclePeriod Planner::command_period(double time) {
  // The acceleration step is a * (time the command is held). That is the time to the next
  // cycle, unknown yet: the time since the previous cycle stands in for it (a loop at 10 Hz
  // with the fixed 0.2 s period accelerated at twice the limit). Bounded by control_period,
  // which is also the value without a measurement: the first cycle, after reset(), after
  // the clock went back, or after a pause longer than control_period (a stalled loop says
  // nothing about the next hold, and a * pause would allow any jump).
  const double nominal = config_.control.control_period;
  if (!std::isfinite(time)) return {nominal, false};
  const std::optional<double> previous = last_plan_time_;
  last_plan_time_ = time;
  if (!previous) return {nominal, false};
  const double measured = time - *previous;
  // A relative hair of tolerance: stamps summed at a rate whose period is control_period
  // (0.1 + 0.1 + 0.1 - 0.2 = 0.10000000000000003) are that period, not a pause.
  if (measured > 0.0 && measured <= nominal * (1.0 + 1e-9)) return {std::min(measured, nominal), true};
  return {nominal, false};
}

bool Planner::still_feasible(const Tracked& t, const PlannerOutput& out) const {
  if (t.track_ids[0] == kWaypointTrack) {
    return std::any_of(out.candidates.begin(), out.candidates.end(), [](const Trajectory& c) {
      return c.source == TrajectorySource::Waypoint;
    });
  }
  // The tracked trajectory's gap is identified by the tracks of its two points; it is still
  // feasible when a feasible tube (or receding ungap) of this cycle has both of them.
  for (std::size_t i = 0; i < out.tubes.size(); ++i) {
    if (!out.feasibility[i].feasible) continue;
    const Gap& g = out.tubes[i].segments.front().gap;
    if (g.right().track_id == t.track_ids[0] && g.left().track_id == t.track_ids[1]) return true;
  }
  for (const Ungap& u : out.ungaps) {
    if (!u.receding) continue;
    const GapPointRef& r = u.point(Side::Right);
    const GapPointRef& l = u.point(Side::Left);
    if (out.gaps[r.gap].point(r.side).track_id == t.track_ids[0] &&
        out.gaps[l.gap].point(l.side).track_id == t.track_ids[1]) {
      return true;
    }
  }
  return false;
}

PlannerOutput Planner::update(const PlannerInput& in) {
  PlannerOutput out;
  update(in, out);
  return out;
}

void Planner::update(const PlannerInput& in, PlannerOutput& out) {
  const bool pose_finite = in.odom_pose.position.allFinite() && std::isfinite(in.odom_pose.yaw);
  if (in.ego.pose || !pose_finite) {  // a broken odom_pose is refused by plan(), by its name
    perceive(in.scan, in.ego, in.time);
  } else {  // the odometry pose is known here: surface tracking takes its steps from it
    EgoMotion ego = in.ego;
    ego.pose = in.odom_pose;
    perceive(in.scan, ego, in.time);
  }
  plan(in.odom_pose, in.path, in.time, out, in.remembered);
}

double Planner::rest_clearance(const Trajectory& t) const {
  return scratch_.moving.clearance_at_rest(t, config_.horizon.horizon);
}

TrajectoryCost Planner::scored(const Trajectory& t) const {
  TrajectoryCost cost = scorer_.score(t);
  const double r = config_.scoring.inflated_radius;
  for (std::size_t k = 1; k < t.points.size(); ++k) {
    const Vec2& p = t.points[k].position;
    const bool hit = std::any_of(remembered_->begin(), remembered_->end(),
                                 [&](const Vec2& q) { return (q - p).norm() <= r; });
    if (!hit) continue;
    if (cost.first_collision < 0 || static_cast<long>(k) < cost.first_collision) {
      cost.first_collision = static_cast<long>(k);
    }
    cost.obstacle = cost.total = std::numeric_limits<double>::infinity();
    break;
  }
  return cost;
}

void Planner::scored(const std::vector<Trajectory>& ts, std::vector<TrajectoryCost>& costs) const {
  if (remembered_->empty()) return scorer_.score(ts, costs);
  costs.clear();
  for (const Trajectory& t : ts) costs.push_back(scored(t));
}

const PerceptionOutput& Planner::perceive(const LaserScan& scan, const EgoMotion& ego, double time) {
  Stopwatch watch;
  if (!perceived_) perceived_.emplace();
  try {
    perception_.update(scan, ego, time, *perceived_);  // into the previous result's buffers
  } catch (const InvalidInput& e) {
    perceived_ = PerceptionOutput{};
    perceived_->status = Status::NoSafeTrajectory;
    perceived_->reason = std::string("the scan stage rejected its input: ") + e.what();
  }
  perception_ms_ = watch.lap();
  perceived_ego_ = ego;
  perceived_time_ = time;
  if (perceived_->status != Status::Ok) drop_tracked();
  return *perceived_;
}

PlannerOutput Planner::plan(const Pose2& odom_pose, const std::vector<Vec2>& path, double time) {
  PlannerOutput out;
  plan(odom_pose, path, time, out);
  return out;
}

Trajectory& Planner::slot(SparePool<Trajectory>& pool, std::vector<Trajectory>& list) {
  Trajectory& t = pool.append(list);
  // Spares come back in another order than they left, so each gets room for the longest
  // trajectory so far once: a longer one in a shorter spare would reallocate every cycle.
  t.points.reserve(longest_trajectory_);
  return t;
}

void Planner::drop_tracked() {
  if (!current_) return;
  tracked_spare_ = std::move(current_->trajectory.points);
  current_.reset();
}

void Planner::begin_cycle(PlannerOutput& out) {
  out.status = Status::Ok;
  // Room for the longest reason and switch detail the cycle writes (a status sentence with its
  // numbers), so that a first-time status allocates nothing in steady state.
  out.reason.reserve(kReasonCapacity);
  out.switch_decision.detail.reserve(kReasonCapacity);
  out.reason.clear();
  out.command = Command{};
  out.chosen.points.clear();
  out.chosen.source = TrajectorySource::GapTube;
  out.chosen.index = -1;
  out.chosen.arrival_time.reset();
  out.switched = false;
  out.switch_decision.switch_trajectory = false;
  out.switch_decision.detail.clear();
  trajectories_.reclaim(out.candidates);
  // The list itself as prepared as the pool: a cycle that first adds the escapes to more gap
  // candidates than any before would otherwise grow it.
  out.candidates.reserve(kPreparedCandidates);
  out.costs.reserve(kPreparedCandidates);
  out.costs.clear();
  out.raw_gaps.clear();
  out.gaps.clear();
  out.ungaps.clear();
  out.surfaces.clear();
  // manipulated, dropped, tubes and feasibility keep their elements (and the buffers in them:
  // segments, reasons) for make_candidates to overwrite; a cycle that does not reach it
  // empties them at its end (plan()).
  stages_written_ = false;
  out.waypoint = Vec2::Zero();
  out.projection_active = false;
  out.odometry_jump = false;
  out.timings = StageTimings{};
  scratch_.ids.reserve(kPreparedCandidates);
  scratch_.ids.clear();
}

void Planner::plan(const Pose2& odom_pose, const std::vector<Vec2>& path, double time, PlannerOutput& out,
                   const std::vector<Vec2>& remembered) {
  Stopwatch total;
  begin_cycle(out);
  for (const Vec2& q : remembered) {
    if (!q.allFinite()) {
      return stop(out, Status::InvalidScan, detail::describe("remembered obstacle", "finite", q.transpose()));
    }
  }
  remembered_ = &remembered;
  if (!perceived_) {
    motion_.reset();  // a zero command outside the measured cycles: start again from the twist
    return stop(out, Status::InvalidScan, "no scan perceived yet (perceive() before plan())");
  }
  if (perceived_->status == Status::Ok && !(std::isfinite(time) && time >= perceived_time_)) {
    std::ostringstream rule;
    rule << "finite and >= the latest scan's time " << perceived_time_;
    motion_.reset();
    return stop(out, Status::InvalidTime, detail::describe("plan time", rule.str(), time));
  }
  const CyclePeriod period = command_period(time);
  const EgoMotion motion = motion_.estimate(perceived_ego_, period.seconds, period.measured, config_.control);
  try {
    plan_on(*perceived_, motion, odom_pose, path, time, period.seconds, out);
  } catch (const InvalidInput& e) {
    // A stage refused data that passed the checks above (degenerate geometry): stop rather
    // than act on it, and say which check fired.
    drop_tracked();
    begin_cycle(out);
    stop(out, Status::NoSafeTrajectory, std::string("a planning stage rejected its input: ") + e.what());
  }
  remembered_ = nullptr;  // this cycle's: not kept past it
  if (!stages_written_) {
    out.manipulated.clear();
    out.dropped.clear();
    out.tubes.clear();
    out.feasibility.clear();
  }
  motion_.commanded(out.command);
  out.timings.perception = perception_ms_;
  out.timings.total = perception_ms_ + total.lap();
}

void Planner::plan_on(const PerceptionOutput& perceived, const EgoMotion& motion, const Pose2& odom_pose,
                      const std::vector<Vec2>& path, double time, double period, PlannerOutput& out) {
  Stopwatch watch;
  if (perceived.status != Status::Ok) {
    drop_tracked();
    return stop(out, perceived.status, perceived.reason);
  }
  out.raw_gaps = perceived.raw_gaps;
  out.gaps = perceived.gaps;
  out.ungaps = perceived.ungaps;
  out.surfaces.reserve(perceived.surfaces.capacity());
  out.surfaces = perceived.surfaces;
  if (!odom_pose.position.allFinite() || !std::isfinite(odom_pose.yaw)) {
    drop_tracked();
    return stop(out, Status::InvalidEgoMotion, detail::describe("odom_pose", "finite", odom_pose.position.transpose()));
  }
  // A jump of the odometry pose is not a tracking error: re-anchor the tracked plan so the
  // robot keeps to where it was on it (see OdometryJumps).
  if (const std::optional<Pose2> jump =
          odometry_.update(odom_pose, perceived_ego_, time, config_.control.control_period, config_.control)) {
    out.odometry_jump = true;
    if (current_) {
      current_->origin = compose(*jump, current_->origin);
      current_->goal = compose(*jump, {current_->goal, 0.0}).position;
    }
  }
  if (path.empty()) return stop(out, Status::NoPath, "no global path or goal");
  for (const Vec2& p : path) {
    if (!p.allFinite() || !(p.norm() <= kMaxPathDistance)) {
      return stop(out, Status::NoPath, detail::describe("path point", "finite and within 1e6 m", p.transpose()));
    }
  }
  if (path.back().norm() <= config_.goal.xy_tolerance) {
    drop_tracked();
    return stop_formatted(out, Status::GoalReached, "goal %g m away, within goal.xy_tolerance = %g m",
                          path.back().norm(), config_.goal.xy_tolerance);
  }
  out.waypoint = local_waypoint(path, config_.goal.waypoint_distance);
  const Vec2 goal_in_odom = odom_pose.position + rotation(odom_pose.yaw) * path.back();

  const StartMotion start{motion.linear_velocity, motion.angular_velocity};
  const bool waypoint_is_goal = out.waypoint == path.back();
  make_candidates(perceived, out, out.waypoint, waypoint_is_goal, start);
  std::vector<std::array<long, 2>>& ids = scratch_.ids;
  watch.lap();

  std::vector<GapPoint>& points = scratch_.points;
  points.clear();
  if (config_.mode == PlannerMode::StaticGap) freeze(out.gaps, scratch_.frozen);
  for (const Gap& g : config_.mode == PlannerMode::StaticGap ? scratch_.frozen : out.gaps) {
    for (Side s : kSides) points.push_back(g.point(s));
  }
  PropagatedScans& scans = scratch_.scans;
  // Surface motion (issue 12): every return of a moving surface moves, not only those near a
  // moving gap point; the static-gap mode plans a frozen world.
  const bool surfaces_move = config_.mode != PlannerMode::StaticGap && !perceived.surface_motion.empty();
  propagate_scan(*perceived.scan, points, config_.scan_propagation, scratch_.scan_propagation, scans,
                 surfaces_move ? &perceived.surface_motion : nullptr);
  out.timings.scan_propagation = watch.lap();

  scorer_.prepare(scans, out.waypoint);
  scored(out.candidates, out.costs);
  // Gap, waypoint and ungap trajectories compete on cost alike. Taking ungap trajectories
  // only when no gap one is safe (one reading of the paper's "ungaps are planned within
  // where no gaps exist") was measured and dropped: 15 agents, dgap+, bench envs seed 0,
  // successes of 150 trials 89 side by side vs 83 as a fallback; Hospital holonomic,
  // seeds 0-1: 20 vs 18 of 50.
  const long best = TrajectoryScorer::best(out.costs);
  const bool best_safe = best >= 0 && out.costs[static_cast<std::size_t>(best)].safe();
  // Early evasion: how near the best candidate (and below, the tracked trajectory) passes
  // moving obstacles. See SwitchingConfig::evasion_clearance.
  const double wanted_clearance = config_.switching.evasion_clearance;
  const double lookahead = config_.switching.evasion_lookahead;
  MovingObstacles& moving = scratch_.moving;
  moving.gather(scorer_.moving_groups(), scans, config_.switching.evasion_speed);
  const bool evasion_on = wanted_clearance > 0.0 && moving.any();
  // Over the lookahead as the trajectory drives (`scored`: it, or its continuation), and
  // where it stops.
  const auto evasion_clearance = [&](const Trajectory& t, const Trajectory& scored) {
    return std::min(moving.clearance(scored, lookahead), rest_clearance(t));
  };
  const double best_clearance = evasion_on && best_safe
                                    ? evasion_clearance(out.candidates[static_cast<std::size_t>(best)],
                                                        out.candidates[static_cast<std::size_t>(best)])
                                    : std::numeric_limits<double>::infinity();

  // Event-based switching [paper: Gap Trajectory Comparison]: the tracked trajectory is
  // re-scored against this cycle's propagated scans and re-checked for feasibility.
  Trajectory& current_now = scratch_.current_now;
  current_now.points.clear();
  // Kept engaged across cycles (its trajectory's buffer reused); `none` when nothing is tracked.
  static const std::optional<CurrentTrajectory> none;
  std::optional<CurrentTrajectory>& current = scratch_.current;
  if (current_) {
    in_current_frame(*current_, odom_pose, time, current_now);
    if (!current) current.emplace();
    CurrentTrajectory& c = *current;
    c.trajectory = current_->trajectory;
    c.elapsed = time - current_->planned_at;
    const Mat2 to_planning = rotation(-current_->origin.yaw);
    c.robot_position = to_planning * (odom_pose.position - current_->origin.position);
    // Over at least switching.rescore_lookahead: see SwitchingConfig.
    c.cost = current_now.points.size() > 1
                 ? (continued_to(current_now, config_.switching.rescore_lookahead, config_.horizon.step,
                                 scratch_.continued),
                    scored(scratch_.continued).total)
                 : std::numeric_limits<double>::infinity();
    // An escape is kept while its re-score stays safe and nothing safe scores better:
    // re-planned every cycle, the best escape flipped between directions and the robot
    // dithered in place while a person walked into it; dropped for any safe candidate, it
    // was left for a retreat along the person's path (corridor_approaching: a gap tube back
    // down the corridor, costlier than the sideways escape, then a contact).
    c.goal_moved = (goal_in_odom - current_->goal).norm();
    // A least-bad escape (one that collides, taken when nothing was free) is re-planned every
    // cycle: a free escape may have appeared.
    // An escape also stays while the cheaper best passes a moving obstacle too near: else
    // the robot left its escape for the plan it had just fled.
    c.feasible = current_->track_ids[0] == kEvasiveTrack
                     ? std::isfinite(c.cost) && (!best_safe || c.cost <= out.costs[static_cast<std::size_t>(best)].total ||
                                                 best_clearance < wanted_clearance)
                     : still_feasible(*current_, out);
    c.moving_clearance = evasion_on && current_now.points.size() > 1
                             ? evasion_clearance(current_now, scratch_.continued)
                             : std::numeric_limits<double>::infinity();
    c.alternative_clearance = std::numeric_limits<double>::infinity();
  }
  // Threatened (the tracked plan, or with none the best candidate, passes a moving obstacle
  // nearer than wanted): escapes join the candidates, and the clearest safe candidate (its
  // clearance counted up to the wanted one), then the cheapest, is the alternative.
  long clearest = -1;
  const double threat = current_ ? current->moving_clearance : best_clearance;
  if (evasion_on && threat < wanted_clearance) {
    add_evasive_candidates(*perceived.scan, out, start, ids, true);
    std::vector<double>& kept = scratch_.kept;
    kept.assign(out.candidates.size(), std::numeric_limits<double>::quiet_NaN());
    for (std::size_t i = 0; i < out.candidates.size(); ++i) {
      if (!out.costs[i].safe()) continue;
      kept[i] = std::min(evasion_clearance(out.candidates[i], out.candidates[i]), wanted_clearance);
    }
    clearest = clearest_then_cheapest(kept, out.costs, 0, config_.switching.evasion_tolerance);
    if (current_ && clearest >= 0) current->alternative_clearance = kept[static_cast<std::size_t>(clearest)];
  }
  decide_switch(current_ ? current : none, config_.switching, out.switch_decision);
  out.timings.scoring = watch.lap();

  long chosen = clearest >= 0 ? clearest : best_safe ? best : -1;
  if (out.switch_decision.switch_trajectory && chosen < 0) {
    // No gap, ungap or waypoint trajectory is safe. Standing still is not safe among moving
    // people who do not give way (they walk into a stopped robot: many agent contacts of the
    // first benchmark run happened that way), so when the propagated scans say standing
    // still collides, straight escapes in every direction are scored as well and the best
    // safe one is taken; it is kept until a gap, ungap or waypoint trajectory is safe again.
    chosen = add_evasive_candidates(*perceived.scan, out, start, ids);
  }
  if (out.switch_decision.switch_trajectory) {
    if (chosen < 0) {
      drop_tracked();
      return stop_formatted(out, Status::NoSafeTrajectory,
                            "%zu candidate trajectories, none without collision (%zu gap tubes, %zu ungaps); %s",
                            out.candidates.size(), out.tubes.size(), out.ungaps.size(),
                            out.switch_decision.detail.c_str());
    }
    const std::size_t b = static_cast<std::size_t>(chosen);
    if (!current_) {
      current_.emplace();
      current_->trajectory.points = std::move(tracked_spare_);  // the last dropped plan's buffer
    }
    current_->trajectory = out.candidates[b];  // into the tracked trajectory's own buffer
    current_->origin = odom_pose;
    current_->planned_at = time;
    current_->track_ids = ids[b];
    current_->goal = goal_in_odom;
    in_current_frame(*current_, odom_pose, time, current_now);
    out.switched = true;
  }
  out.chosen = current_now;

  RobotState state;
  state.velocity = motion.linear_velocity;
  state.angular_velocity = motion.angular_velocity;
  ControlConfig control = config_.control;
  control.control_period = period;
  const Command raw = track(out.chosen, 0.0, state, control);
  obstacle_points(*perceived.scan, scratch_.obstacles);
  scratch_.obstacles.insert(scratch_.obstacles.end(), remembered_->begin(), remembered_->end());
  const ProjectionResult safe = project_command(raw, scratch_.obstacles, config_.robot.model, config_.projection);
  out.command = safe.command;
  out.projection_active = safe.active;
  out.timings.control = watch.lap();
}

}  // namespace dynamic_gap
