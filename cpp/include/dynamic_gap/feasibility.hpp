/// @file feasibility.hpp
/// @brief Gap tube feasibility [paper: Pursuit Guidance Analysis]: can the robot reach a
///        tube's gap by parallel navigation before the gap dies?
///
/// Rule, per tube: the robot is followed through the tube exactly as rollout_tube drives it.
/// It starts at the origin at t = 0. While a segment is unavailable (closed) it holds its
/// position. When an available segment begins, parallel navigation at robot_speed is solved
/// from where the robot is, toward the segment's gap goal (place_gap_goal at the segment
/// start, moving with the goal's gap-only velocity). The tube is feasible through the first
/// segment whose goal is intercepted no later than the segment's end (minus lifespan_margin):
/// once at the goal the robot is through the gap, so what the tube does afterwards does not
/// matter. If the segment ends first, the robot has flown the PN heading for the segment's
/// lifespan and the next segment is judged from there (a closing is waited out, an
/// interruption re-aimed, a reopening pursued). A segment on the way whose PN has no solution
/// (or whose gap is not convex, or whose course crosses the gap's line outside it) makes the
/// tube infeasible: rollout would fall back to pure pursuit there, which nothing guarantees.
///
/// Kinematic reachability (the overload taking a RolloutConfig and a StartMotion; the one the
/// planner uses). PN assumes the paper's first-order robot, at full speed from t = 0 along any
/// heading; a real robot starts from its present velocity, accelerates within its limits and
/// (differential drive) must first turn. On top of the PN conditions, the tube is rolled out
/// exactly as rollout_tube drives it but from the present motion under the acceleration
/// limits (rollout.hpp, StartMotion), and it is feasible only if that robot meets a segment's
/// goal no later than min(horizon, the segment's end - lifespan_margin); the end of the last
/// segment of an untruncated tube is the horizon, where the gap does not die, so the horizon
/// alone bounds the arrival there, and not even that for a static gap (static_speed), which
/// outlives the horizon. lifespan_margin covers what happens between the scan and
/// the command (control period + scan latency).
///
/// Deviations from the paper: (1) "a tube is feasible if all gaps within the tube are
/// feasible" is read as all gaps the robot traverses up to the intercept (segments after it
/// are behind the robot); (2) the passage check of passes_between (Theorem 1's implicit
/// assumption) is applied, see require_passing; (3) the kinematic reachability above.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "dynamic_gap/gap_tube.hpp"
#include "dynamic_gap/goals.hpp"
#include "dynamic_gap/pursuit_guidance.hpp"
#include "dynamic_gap/rollout.hpp"
#include "dynamic_gap/spare_pool.hpp"
#include "dynamic_gap/trajectory.hpp"

namespace dynamic_gap {

struct FeasibilityConfig {
  /// The intercept must happen at least this long before the gap dies (s, >= 0): the time
  /// from the scan to the command that acts on it (one control period, 0.1 s at 10 Hz, plus
  /// the scan's latency and age, up to 0.1 s).
  double lifespan_margin = 0.2;
  /// Also require that the robot meets the line between the gap points first at the goal
  /// (passes_between), i.e. passes between the points rather than round one of them.
  bool require_passing = true;
  /// Treat the horizon as the end of the last segment's gap (the literal t_f = T): the goal
  /// must be reached within the horizon, unless the gap is static (static_speed). When
  /// false, an intercept after the horizon is accepted on the last segment of any untruncated
  /// tube (the acceleration check still applies to segments that end earlier), which accepts
  /// e.g. a 30,000 s intercept against a 5 s horizon. Off by default, measured (issue 11):
  /// on, a hard threshold on the arrival time flips with velocity noise of about static_speed
  /// (Factory, 0 agents, start 0 -> goal 1, seed 1, holonomic: 84 m of wandering and a
  /// timeout at 180 s; success in 85 s with it off) and with the perception's mirror
  /// asymmetry (test_closed_loop_is_mirror_symmetric[holonomic] diverged at cycle 76).
  bool reject_beyond_horizon = false;
  /// A gap whose two points are both slower than this is static (m/s, >= 0): under the
  /// constant-velocity model it outlives the horizon, so on the last segment of an
  /// untruncated tube its goal may be reached after the horizon (a doorway 3 m ahead of a
  /// 0.4 m/s robot stays feasible). Default: the v_min below which scan propagation and ungap
  /// detection call a gap point static. 0: no gap is static, the literal t_f = T.
  double static_speed = 0.1;

  /// @brief Throws InvalidConfig naming the field and value.
  void validate() const;
};

/// @brief Why a tube is infeasible.
enum class Infeasibility {
  None,                ///< feasible
  NoAvailableSegment,  ///< the tube is closed over the whole horizon
  NotConvex,           ///< the segment's gap spans no angle or pi or more: no goal placed
  Kinematic,           ///< the PN conditions cannot be met (goal too fast for the robot)
  ClosesFirst,         ///< PN intercepts only after the gap closes or changes
  PassesOutside,       ///< the PN course crosses the gap's line outside the gap
  Unreachable,         ///< from its present motion, within its acceleration limits and
                       ///< kinematics, the robot does not reach the goal in time
};

/// @brief Short name ("none", "no_available_segment", "not_convex", "kinematic",
///        "closes_first", "passes_outside", "unreachable").
const char* to_string(Infeasibility reason);

/// @brief The verdict on one tube. When infeasible, segment, goal and interception describe
///        the segment that decided it (for ClosesFirst: the first available segment).
struct FeasibilityResult {
  bool feasible = false;
  Infeasibility failure = Infeasibility::NoAvailableSegment;
  std::string reason;          ///< human-readable, empty when feasible
  long segment = -1;           ///< index of the segment used (tried), -1 if none
  double start_time = 0.0;          ///< s: start of the segment, when this PN course begins
  Vec2 start_position = Vec2::Zero();  ///< robot position at start_time (m, planning frame)
  GapGoal goal;                     ///< gap goal at start_time (robot frame at planning time)
  /// PN from start_position at start_time; time is relative to start_time, point is in the
  /// planning frame (where the goal is met).
  Interception interception;
  /// Kinematic check: when the robot, rolled out from its present motion, meets a goal of
  /// the tube (s after planning time); empty when not checked or not met.
  std::optional<double> reach_time;
  /// @brief When the robot reaches the goal (s after planning time) under PN.
  double arrival_time() const { return start_time + interception.time; }
};

/// @brief Judges one tube for a robot flying at robot_speed (m/s, > 0), goals biased
///        toward the local waypoint (robot frame) when given.
/// @throws InvalidInput for a non-positive robot_speed.
FeasibilityResult evaluate_tube(const GapTube& tube, double robot_speed,
                                std::optional<Vec2> waypoint = std::nullopt,
                                const FeasibilityConfig& config = {});

/// @brief evaluate_tube (PN at robot.max_speed) and then the kinematic reachability check:
///        the tube rolled out by `robot` from `start` must meet a segment's goal no later than
///        min(horizon, segment end - lifespan_margin) (Infeasibility::Unreachable otherwise).
FeasibilityResult evaluate_tube(const GapTube& tube, const RolloutConfig& robot,
                                const StartMotion& start, std::optional<Vec2> waypoint,
                                const FeasibilityConfig& config = {});

/// @brief The kinematic check for a trajectory that is not through a tube (ungap, escape):
///        whether `limited`, rolled out from the robot's present motion (rollout with a
///        StartMotion), met its goal no later than `deadline` (s).
bool arrives_by(const Trajectory& limited, double deadline);

/// @brief evaluate_tube for each tube, in order.
std::vector<FeasibilityResult> evaluate_tubes(const std::vector<GapTube>& tubes,
                                              double robot_speed,
                                              std::optional<Vec2> waypoint = std::nullopt,
                                              const FeasibilityConfig& config = {});

/// @brief The kinematic evaluate_tube for each tube, in order.
std::vector<FeasibilityResult> evaluate_tubes(const std::vector<GapTube>& tubes,
                                              const RolloutConfig& robot,
                                              const StartMotion& start,
                                              std::optional<Vec2> waypoint,
                                              const FeasibilityConfig& config = {});

/// @brief Caller-owned storage of the kinematic evaluate_tubes, reused across cycles.
struct FeasibilityWorkspace {
  /// goals[i]: the segment goals of tubes[i] (place_tube_goals) when its verdict is feasible
  /// (empty or partial otherwise): what rollout_tube(tubes[i], config, waypoint) rolls out
  /// toward, so rollout_tube_into(tubes[i], goals[i], ...) gives that trajectory.
  std::vector<std::vector<GapGoal>> goals;
  FeasibilityResult scratch;  ///< the first failure while later segments are tried
  /// Skip the kinematic rollout of a tube whose verdict it cannot change: the PN check passed
  /// on the last segment of an untruncated tube, no earlier segment is available, and an
  /// arrival beyond the horizon is allowed there (beyond_horizon_allowed). The verdicts are
  /// the same; reach_time is then left empty ("not checked"). Off: every reach_time is set.
  bool skip_decided_rollouts = false;
  /// Verdicts beyond the last call's count, kept with their reason strings (a call with more
  /// tubes than the last takes them back instead of allocating).
  SparePool<FeasibilityResult> spare_results;
  /// Capacity every verdict's reason gets once: a failure's text then fits without growing,
  /// whichever verdict it lands in.
  static constexpr std::size_t kReasonCapacity = 384;
};

/// @brief The kinematic evaluate_tubes into `out` (one verdict per tube; its strings'
///        capacity kept), the tubes' goals into workspace.goals: no heap allocation in
///        steady state while the tubes are feasible (a failure formats its reason).
void evaluate_tubes(const std::vector<GapTube>& tubes, const RolloutConfig& robot,
                    const StartMotion& start, std::optional<Vec2> waypoint,
                    const FeasibilityConfig& config, FeasibilityWorkspace& workspace,
                    std::vector<FeasibilityResult>& out);

/// @brief A tube that passed, with its verdict (the rollout needs both).
struct FeasibleTube {
  GapTube tube;
  FeasibilityResult result;
};

/// @brief Keeps the feasible tubes, in order (T^feas).
/// @throws InvalidInput when the two lists differ in length.
std::vector<FeasibleTube> prune_infeasible(const std::vector<GapTube>& tubes,
                                           const std::vector<FeasibilityResult>& results);

}  // namespace dynamic_gap
