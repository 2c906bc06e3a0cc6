/// @file planner.hpp
/// @brief The orchestrator: one call per control cycle turns a scan, odometry and the global
///        path into a velocity command, through every stage of the Dynamic Gap pipeline.
///
/// Inputs are all arguments (scan, odometry, path, time); nothing is read from a clock or a
/// topic. The planner owns its stages by value and is single-threaded and deterministic,
/// except for the diagnostic stage timings (a monotonic clock, never used to decide).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "dynamic_gap/commanded_motion.hpp"
#include "dynamic_gap/control.hpp"
#include "dynamic_gap/feasibility.hpp"
#include "dynamic_gap/manipulation.hpp"
#include "dynamic_gap/odometry_jumps.hpp"
#include "dynamic_gap/perception.hpp"
#include "dynamic_gap/projection.hpp"
#include "dynamic_gap/propagation.hpp"
#include "dynamic_gap/rollout.hpp"
#include "dynamic_gap/scan_propagation.hpp"
#include "dynamic_gap/moving_clearance.hpp"
#include "dynamic_gap/scoring.hpp"
#include "dynamic_gap/spare_pool.hpp"
#include "dynamic_gap/switching.hpp"

namespace dynamic_gap {

/// @brief The variants the benchmark compares.
enum class PlannerMode {
  DynamicGapPlus,  ///< the paper's planner: full gap tubes and ungaps ("dgap+")
  DynamicGap,      ///< the authors' earlier version: tubes only until a gap's dynamics first
                   ///< change, no ungaps ("dgap")
  StaticGap,       ///< a static-world gap planner: every velocity taken as zero ("static-gap")
};

/// @brief Benchmark name of a mode ("dgap+", "dgap", "static-gap").
std::string mode_name(PlannerMode mode);

/// @brief What the robot is and can do; copied into every stage that needs it.
struct RobotConfig {
  RobotModel model = RobotModel::Holonomic;
  double radius = 0.2;                ///< inscribed radius r_inscr (m)
  double inflation_ratio = 1.5;       ///< tau_infl >= 1 (TurtleBot2 deployment: 1.25)
  double max_linear_velocity = 0.4;   ///< m/s (TurtleBot2 deployment)
  double max_angular_velocity = 0.8;  ///< rad/s
  void validate() const;
};

/// @brief Planning horizon and sampling; copied into propagation, rollout, scan propagation.
struct HorizonConfig {
  double horizon = 5.0;  ///< T (s), TurtleBot2 deployment
  double step = 0.5;     ///< trajectory samples and propagated scans (s)
  void validate() const;
};

/// @brief How the local waypoint p* is taken from the global path, and when the goal counts
///        as reached.
struct GoalConfig {
  double waypoint_distance = 2.0;  ///< p*: first path point at least this far (m), else the goal
  double xy_tolerance = 0.2;       ///< goal reached within this distance (m)
  void validate() const;
};

/// @brief The whole configuration: one composition of the stages' own configs.
///
/// Fields that several stages share (robot size and limits, the horizon) are set once in
/// `robot` and `horizon`; the planner writes them into the stage configs (resolved()), so
/// their copies there (rollout.max_speed, control.max_linear_velocity, scoring.inflated_radius,
/// propagation.horizon, ...) are ignored when the planner is used.
///
/// Two sizes scale with the robot unless set: perception.detection.min_gap_width and
/// rollout.pass_distance are 0 here, which resolved() replaces by
/// kMinGapWidthPerRadius * robot.radius and kPassDistancePerRadius * robot.radius (0.6 m and
/// 0.5 m for the default 0.2 m robot, the stages' own defaults); a value > 0 is used as set.
struct PlannerConfig {
  /// min_gap_width = 3 r: the authors' code's entrance width of about three inscribed radii.
  static constexpr double kMinGapWidthPerRadius = 3.0;
  /// pass_distance = 2.5 r: two TurtleBot2 inflated radii (2 * 1.25 r) past the intercept.
  static constexpr double kPassDistancePerRadius = 2.5;

  /// The defaults, with the two radius-derived sizes unset (0).
  PlannerConfig();

  PlannerMode mode = PlannerMode::DynamicGapPlus;
  RobotConfig robot;
  HorizonConfig horizon;
  GoalConfig goal;
  PerceptionConfig perception;
  ManipulationConfig manipulation;
  PropagationConfig propagation;
  FeasibilityConfig feasibility;
  RolloutConfig rollout;
  ScanPropagationConfig scan_propagation;
  ScoringConfig scoring;  ///< scoring.social_weight > 0 is "DGap+Social"
  SwitchingConfig switching;
  ControlConfig control;
  ProjectionConfig projection;

  /// @brief A copy with the shared fields written into the stage configs.
  PlannerConfig resolved() const;
  /// @brief Validates every part (after resolving); throws InvalidConfig naming the field.
  void validate() const;
};

/// @brief Everything one cycle needs.
struct PlannerInput {
  LaserScan scan;          ///< in the robot frame (the ROS layer applies the mounting offset)
  EgoMotion ego;           ///< odometry twist in the body frame
  Pose2 odom_pose;         ///< robot pose in the odometry frame: carries trajectories across cycles
  std::vector<Vec2> path;  ///< global path in the robot frame at `time`; its last point is the goal
  double time = 0.0;       ///< s, strictly increasing
  /// Remembered obstacles the scan does not show (robot frame at `time`; e.g. a costmap's
  /// lethal cells outside a depth camera's field of view): static points that a candidate
  /// must keep r_infl from, as from a scan return, and that the safety filter avoids.
  std::vector<Vec2> remembered;
};

/// @brief Wall-clock duration of each stage of the cycle (ms, diagnostics only).
struct StageTimings {
  double perception = 0.0, manipulation = 0.0, propagation = 0.0, feasibility = 0.0,
         rollout = 0.0, scan_propagation = 0.0, scoring = 0.0, control = 0.0, total = 0.0;
};

/// @brief Everything one cycle produced.
struct PlannerOutput {
  Status status = Status::Ok;
  std::string reason;
  Command command;                    ///< body-frame velocity command (zero unless Ok)
  Trajectory chosen;                  ///< the tracked trajectory, in the current robot frame
  bool switched = false;              ///< the tracked trajectory was replaced this cycle
  SwitchDecision switch_decision;
  std::vector<Trajectory> candidates; ///< candidate trajectories (current robot frame)
  std::vector<TrajectoryCost> costs;  ///< one per candidate
  std::vector<Gap> raw_gaps;          ///< detected before simplification (untracked)
  std::vector<Gap> gaps;              ///< simplified, tracked gaps
  std::vector<Ungap> ungaps;
  /// The scan's tracked surfaces (perception's, copied for display: the run GIF draws the
  /// moving ones with their velocity).
  std::vector<TrackedSurface> surfaces;
  std::vector<ManipulatedGap> manipulated;
  std::vector<DroppedGap> dropped;    ///< gaps manipulation could not inflate, with why
  std::vector<GapTube> tubes;
  std::vector<FeasibilityResult> feasibility;  ///< one per tube
  Vec2 waypoint = Vec2::Zero();       ///< p* used this cycle (robot frame)
  bool projection_active = false;     ///< the safety filter changed the command
  bool odometry_jump = false;         ///< the odometry pose jumped: the tracked plan was re-anchored (OdometryJumps)
  StageTimings timings;
};

/// @brief The Dynamic Gap planner.
class Planner {
 public:
  explicit Planner(const PlannerConfig& config = {});
  /// @brief One cycle: perceive() then plan() at the same time. Never throws on bad input: a
  ///        non-Ok status with a reason and a zero command. Throws InvalidConfig only from
  ///        the constructor.
  PlannerOutput update(const PlannerInput& input);
  /// @brief update() written into `out`, whose buffers are reused: once the planner and `out`
  ///        have seen a scene's largest cycle, a cycle allocates nothing on the heap.
  void update(const PlannerInput& input, PlannerOutput& out);

  /// @brief The scan stage alone (gaps, tracks, ungaps), for callers that perceive at the
  ///        scan rate and plan more slowly (the ROS node). The result is kept for plan();
  ///        a non-Ok result also drops the tracked trajectory, as update() does. Never throws.
  const PerceptionOutput& perceive(const LaserScan& scan, const EgoMotion& ego, double time);
  /// @brief Planning on the latest perceive() result. `odom_pose` and `path` describe the
  ///        robot at `time`, which must not precede the latest scan's time; the gaps are
  ///        used as that scan saw them (no extrapolation), so callers that want no latency
  ///        error pass the scan's time and the odometry pose at it. The rollouts and the
  ///        tracking controller start from the robot's velocity as CommandedMotion estimates
  ///        it (the previous commands, within reach of the ego twist given to perceive());
  ///        the acceleration limits assume the command is held as long as the time since
  ///        the previous plan(), at most control.control_period (that value on the first
  ///        cycle and after reset()). Never throws.
  PlannerOutput plan(const Pose2& odom_pose, const std::vector<Vec2>& path, double time);
  /// @brief plan() written into `out`, whose buffers are reused (see update(input, out)).
  void plan(const Pose2& odom_pose, const std::vector<Vec2>& path, double time, PlannerOutput& out,
            const std::vector<Vec2>& remembered = {});
  /// @brief The latest perceive() result, if any.
  const std::optional<PerceptionOutput>& perceived() const { return perceived_; }

  /// @brief Forgets tracks, the latest perception and the tracked trajectory.
  void reset();
  /// @brief A new configuration for every stage after perception, applied without forgetting
  ///        anything: the tracks, the latest perception and the tracked trajectory are kept
  ///        (a run-time change of a planning parameter must not cost the robot its tracks).
  ///        The perception part of `config` is not applied: its filters were built with the
  ///        current one, so a perception change needs a new Planner (run_time:
  ///        restarts_tracks in parameters.yaml). Throws InvalidConfig, keeping the old config.
  void retune(const PlannerConfig& config);
  const PlannerConfig& config() const { return config_; }

 private:
  struct Tracked {
    Trajectory trajectory;  ///< in the robot frame at planning time
    Pose2 origin;           ///< odometry pose at planning time
    double planned_at = 0.0;
    std::array<long, 2> track_ids{-1, -1};  ///< gap (or ungap) point tracks it was built for
    Vec2 goal = Vec2::Zero();               ///< the path's last point, odometry frame
  };

  /// `motion`: the robot's velocity (CommandedMotion), where rollouts and control start.
  void plan_on(const PerceptionOutput& perceived, const EgoMotion& motion, const Pose2& odom_pose,
               const std::vector<Vec2>& path, double time, double period, PlannerOutput& out);
  /// `out` as a fresh PlannerOutput, keeping the capacity of its buffers (its candidates'
  /// trajectories go to the spare pool).
  void begin_cycle(PlannerOutput& out);
  /// `start`: the robot's present motion, for the kinematic feasibility checks;
  /// `waypoint_is_goal`: p* is the path's last point, where the robot is to stop.
  /// Fills out.manipulated, dropped, tubes, feasibility and candidates, and scratch_.ids
  /// (the tracks each candidate was built for).
  void make_candidates(const PerceptionOutput& perceived, PlannerOutput& out, const Vec2& waypoint,
                       bool waypoint_is_goal, const StartMotion& start);
  /// When standing still would collide, scores straight escapes that stop short of the
  /// returns of `scan` in every direction, appends the safe ones to the candidates and
  /// returns the index of the clearest (then cheapest); with none safe and someone walking
  /// in, appends and returns the one that collides latest; -1 otherwise.
  /// Escapes the robot cannot reach from `start` within the horizon are not candidates.
  /// A differential drive also gets, in each direction more than 90 degrees off its nose, the
  /// escape driven tail-first (Drive::Reverse, at control.max_reverse_velocity), where the
  /// scan holds readings along it (never into a field of view's blind back).
  /// With `early` (a moving obstacle comes nearer than switching.evasion_clearance), the
  /// safe escapes are added whether or not standing still would collide, and -1 is returned:
  /// the caller ranks them with the other candidates.
  long add_evasive_candidates(const PolarScan& scan, PlannerOutput& out, const StartMotion& start,
                              std::vector<std::array<long, 2>>& ids, bool early = false);
  void in_current_frame(const Tracked& t, const Pose2& now, double time, Trajectory& out) const;
  /// The propagated scans' cost (scorer_), with a pose within r_infl of a remembered obstacle
  /// (this cycle's PlannerInput::remembered) a collision there, as with a scan return.
  TrajectoryCost scored(const Trajectory& t) const;
  void scored(const std::vector<Trajectory>& ts, std::vector<TrajectoryCost>& costs) const;
  bool still_feasible(const Tracked& t, const PlannerOutput& out) const;
  /// How near moving obstacles (scratch_.moving, gathered this cycle) come to where `t`
  /// leaves the robot while it stands there one horizon past `t`'s end (the time a plan
  /// looks ahead). See MovingObstacles::clearance_at_rest.
  double rest_clearance(const Trajectory& t) const;
  struct CyclePeriod {
    double seconds;  ///< hold time the acceleration limits assume for this cycle's command
    bool measured;   ///< the time since the previous plan() (else control_period)
  };
  /// The time since the previous plan() when in (0, control.control_period], else
  /// control_period. Records `time` as the latest cycle.
  CyclePeriod command_period(double time);

  PlannerConfig config_;  ///< resolved
  GapPerception perception_;
  TrajectoryScorer scorer_;
  std::optional<Tracked> current_;
  std::optional<PerceptionOutput> perceived_;  ///< latest perceive() result
  EgoMotion perceived_ego_;
  double perceived_time_ = 0.0;
  double perception_ms_ = 0.0;
  std::optional<double> last_plan_time_;  ///< time of the latest plan() (s)
  CommandedMotion motion_;                 ///< the robot's velocity from the commands issued
  OdometryJumps odometry_;                 ///< tells odometry jumps from motion
  /// Per-cycle buffers, kept so that a cycle allocates nothing once warm.
  struct Scratch {
    std::vector<Gap> frozen, manipulated;       ///< static-mode gaps; manipulated gaps alone
    std::vector<GapPoint> points;               ///< the gap points scan propagation moves
    std::vector<Vec2> obstacles;                ///< the scan's obstacle points (projection)
    std::vector<std::array<long, 2>> ids;       ///< per candidate, the point tracks it was built for
    Trajectory current_now;                     ///< the tracked trajectory in the current frame
    std::optional<CurrentTrajectory> current;   ///< its re-evaluation for the switching rules
    PropagationWorkspace propagation;
    FeasibilityWorkspace feasibility;
    ScanPropagationWorkspace scan_propagation;
    PropagatedScans scans;                      ///< L_0..L_K of this cycle (scoring reads them)
    Trajectory idle, continued;                 ///< standing still; the tracked plan continued
    std::vector<Trajectory> evasive;            ///< straight escapes (evasive_pool_'s)
    std::vector<TrajectoryCost> evasive_costs;
    std::vector<double> kept;                   ///< per candidate, the clearance it keeps (ranking escapes)
    MovingObstacles moving;                     ///< this cycle's moving points (early evasion)
  };
  Scratch scratch_;
  const std::vector<Vec2>* remembered_ = nullptr;  ///< during plan(): its remembered obstacles
  bool stages_written_ = false;  ///< this cycle's make_candidates wrote manipulated .. feasibility
  std::vector<TrajectoryPoint> tracked_spare_;  ///< a dropped tracked plan's points, for the next
  /// Forgets the tracked trajectory, keeping its buffer for the next one.
  void drop_tracked();
  /// A trajectory appended to `list` from `pool`, with room for the longest so far.
  Trajectory& slot(SparePool<Trajectory>& pool, std::vector<Trajectory>& list);
  std::size_t longest_trajectory_ = 0;  ///< points of the longest candidate or escape so far
  SparePool<Trajectory> trajectories_;  ///< spare candidate trajectories, with their buffers
  SparePool<Trajectory> evasive_pool_;  ///< spare escapes
  SparePool<DroppedGap> dropped_pool_;  ///< spare dropped gaps, with their detail strings
};

}  // namespace dynamic_gap
