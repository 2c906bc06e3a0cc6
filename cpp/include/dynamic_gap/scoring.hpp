/// @file scoring.hpp
/// @brief Trajectory scoring [paper: Gap Trajectory Scoring, Pose-wise Scoring, eq. traj_cost]
///        and the optional relative-velocity cost [paper: Experiment Five, eq. rel_vel_cost],
///        as small scorer objects (prepare once per cycle, score each candidate).
#pragma once

#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include "dynamic_gap/geometry.hpp"
#include "dynamic_gap/scan_propagation.hpp"
#include "dynamic_gap/swept_collision.hpp"
#include "dynamic_gap/trajectory.hpp"

namespace dynamic_gap {

struct ScoringConfig {
  double terminal_weight = 1.0;  ///< w: weight of the distance from p[N] to the waypoint (1/m)
  double obstacle_weight = 1.0;  ///< c_obs: C(d) just outside r_infl
  double obstacle_decay = 5.0;   ///< w2: decay rate of C(d) (1/m)
  double inflated_radius = 0.3;  ///< r_infl: inflated robot radius; C = inf at or below (m)
  double max_distance = 0.5;     ///< r_max: C = 0 at or beyond (m); must exceed r_infl
  /// Weight of the relative-velocity cost; 0 turns it off (DGap), > 0 is DGap+Social.
  double social_weight = 0.0;
  /// Moving obstacle points farther than this from a pose do not count for it (m).
  double social_radius = 1.0;
  /// @brief Throws InvalidConfig naming the field and value.
  void validate() const;
};

/// @brief C(d): inf for d <= r_infl, c_obs exp(-w2 (d - r_infl)) below r_max, 0 beyond.
double obstacle_cost(double distance, const ScoringConfig& config);

/// @brief eq. rel_vel_cost, as the paper writes it:
///   (max(V_rel . P_rP_h, 0) + ||V_r||) / ||P_rP_h||,  V_rel = V_r - V_h,  P_rP_h = p_h - p_r.
/// With the vector P_rP_h not normalised, the first term is the speed at which the robot
/// closes on the point (distance-independent) and the second ||V_r|| / distance. Velocities
/// are world velocities in one frame (m/s), positions in m; 0 when the points coincide.
double relative_velocity_cost(const Vec2& robot_position, const Vec2& robot_velocity,
                              const Vec2& human_position, const Vec2& human_velocity);

/// @brief d(p; L_k): distance from p to the nearest obstacle point of L_k (its beams' points
///        and the static points moving ones hide at t_k, PropagatedScans::hidden), if below cutoff;
///        a point with a reach (an unconverged track, PropagatedScans::reach) is that much nearer;
///        +inf otherwise (nothing within cutoff, so C(d) = 0 needs no exact value).
///
/// Only beams that can hold a point within R = cutoff + max_reach(k) are visited: all beams
/// when |p| <= R, else the beams within asin(R/|p|) (+1 beam for the off-axis landing of
/// propagated points) of p's bearing. With r_max = 0.5 m that is a few percent of the scan per pose.
double scan_distance(const PropagatedScans& scans, std::size_t k, const Vec2& p, double cutoff);

/// @brief The occupied beams of each propagated scan whose point lies within a radius R of
///        the robot, gathered once per cycle.
///
/// A pose p with |p| <= r can have points within r in any beam, so scan_distance visits
/// every beam for it (the first pose of every trajectory, and every pose of a robot that
/// waits). A point q with |q| > 2 r is farther than r from such a pose (|q - p| >= |q| - |p|),
/// so the beams of this list (R = 2 r) are all that can matter: same result, a few percent
/// of the beams.
class NearBeams {
 public:
  /// @brief Forgets the lists; each is gathered on first use (most cycles use L_1, L_2 only).
  void reset(const PropagatedScans& scans, double radius);
  /// @brief Beams of L_k within the radius, in beam order.
  const std::vector<std::size_t>& beams(std::size_t k) const;

 private:
  const PropagatedScans* scans_ = nullptr;
  double radius_ = 0.0;
  // Filled lazily from const scoring calls; a scorer is used by one thread at a time.
  mutable std::vector<std::vector<std::size_t>> beams_;
  mutable std::vector<bool> built_;
};

/// @brief Per propagated scan, the smallest and largest range of the occupied beams of each
///        block of kBlock consecutive beams, gathered once per scan and cycle.
///
/// A point q is at least ||q| - |p|| from a pose p, so a block whose ranges all lie outside
/// [|p| - R, |p| + R] holds no point within R of p and scoring skips it whole: the same
/// result (a skipped point could not have been taken), without visiting the wall beams a
/// pose's bearing window crosses far behind or in front of it. A point's range is its norm
/// (PropagatedScans keeps range = |point| for every occupied beam); the bounds allow 1e-6 m.
class BlockRanges {
 public:
  static constexpr std::size_t kBlock = 16;
  /// @brief Forgets the bounds; each scan's are gathered on first use.
  void reset(const PropagatedScans& scans);
  /// @brief False when no point of beams [block kBlock, (block + 1) kBlock) of L_k can be
  ///        within radius of a pose at distance pose_range from the robot.
  bool may_reach(std::size_t k, std::size_t block, double pose_range, double radius) const {
    if (!built_[k]) build(k);
    const std::size_t j = k * blocks_ + block;
    return lo_[j] <= pose_range + radius && hi_[j] >= pose_range - radius;
  }

 private:
  void build(std::size_t k) const;
  const PropagatedScans* scans_ = nullptr;
  std::size_t blocks_ = 0;
  // Filled lazily from const scoring calls (as NearBeams); capacity kept across cycles.
  mutable std::vector<double> lo_, hi_;  // [k * blocks_ + block], widened by the margin
  mutable std::vector<char> built_;
};

/// @brief Per-trajectory cost breakdown; total = terminal + obstacle + social.
struct TrajectoryCost {
  double terminal = 0.0;  ///< w ||p[N] - p*||
  double obstacle = 0.0;  ///< (1/N) sum_k C(d(p[k]; L[k])); inf on a collision
  double social = 0.0;    ///< social_weight * (1/N) sum_k max_h rel_vel_cost; 0 when off
  double total = 0.0;
  /// First pose k >= 1 with d <= r_infl, or whose step from pose k - 1 comes within r_infl
  /// of a moving obstacle point (swept_collision.hpp); -1 if none.
  long first_collision = -1;
  /// @brief Smallest d(p[k]; L[k]) over k >= 1 below r_max, +inf if none (m; diagnostics).
  double min_distance = std::numeric_limits<double>::infinity();
  bool safe() const {
    return first_collision < 0 && total < std::numeric_limits<double>::infinity();
  }
};

/// @brief What every candidate of one planning cycle is scored against.
struct ScoringContext {
  const PropagatedScans* scans = nullptr;  ///< L_0..L_K; must outlive the scoring
  Vec2 waypoint = Vec2::Zero();           ///< p*, local waypoint, robot frame (m)
};

/// @brief A scorer (like a DWB critic): prepare once per cycle, then add its terms to the
///        cost of each candidate.
class Scorer {
 public:
  virtual ~Scorer() = default;
  virtual std::string name() const = 0;
  /// @brief Takes what is shared by all candidates of this cycle (stored by pointer).
  virtual void prepare(const ScoringContext& context) { context_ = context; }
  /// @brief Adds this scorer's terms to cost (does not update cost.total).
  virtual void score(const Trajectory& trajectory, TrajectoryCost& cost) const = 0;

 protected:
  ScoringContext context_;
};

/// @brief eq. traj_cost: terminal term and pose-wise obstacle term.
///
/// Pose k (k = 1..N, p[0] being the robot now, as in the paper's sum) is scored against
/// the propagated scan nearest in time to the pose's time (scans beyond the horizon: the
/// last one). N = 0 (a single point) has no obstacle term.
///
/// Beyond the paper, a trajectory also collides where the robot's straight step from pose
/// k - 1 to pose k comes within r_infl of a moving point of that scan, moving at its
/// velocity (swept_collision.hpp): the samples alone missed a person passing through the
/// robot between two of them. Static structure is judged at the samples (see score()).
class PoseWiseScorer : public Scorer {
 public:
  explicit PoseWiseScorer(const ScoringConfig& config = {});
  std::string name() const override { return "pose_wise"; }
  void prepare(const ScoringContext& context) override;
  void score(const Trajectory& trajectory, TrajectoryCost& cost) const override;
  /// @brief The moving points of this cycle's scans, gathered in prepare().
  const MovingGroups& moving_groups() const { return moving_; }

 private:
  /// d(p; L_k) below max_distance (+inf if none), over the beams near_ and blocks_ allow.
  double pose_distance(std::size_t k, const Vec2& p) const;
  ScoringConfig config_;
  NearBeams near_;  ///< within 2 (max_distance + the largest reach of the scans)
  BlockRanges blocks_;
  MovingGroups moving_;
};

/// @brief DGap+Social: mean over poses k = 1..N of the largest rel_vel_cost between the
///        robot (p[k], v[k]) and the moving obstacle points of L[k] within social_radius.
///
/// The paper scores against humans; the planner has no person detector, so every scan
/// point with a velocity model (a moving obstacle) stands in for one. The largest, not the
/// sum, so that an agent's cost does not grow with the number of beams it covers.
class SocialScorer : public Scorer {
 public:
  explicit SocialScorer(const ScoringConfig& config = {});
  std::string name() const override { return "social"; }
  void prepare(const ScoringContext& context) override;
  void score(const Trajectory& trajectory, TrajectoryCost& cost) const override;
  /// @brief Unweighted cost of one pose: max_h rel_vel_cost against L[index_at(pose.time)].
  double pose_cost(const TrajectoryPoint& pose) const;

 private:
  ScoringConfig config_;
  NearBeams near_;  ///< within 2 social_radius (built only when social_weight > 0)
};

/// @brief The scorers of a cycle, composed: pose-wise always, social when its weight > 0.
class TrajectoryScorer {
 public:
  explicit TrajectoryScorer(const ScoringConfig& config = {});
  /// @brief scans must outlive the calls to score().
  void prepare(const PropagatedScans& scans, const Vec2& waypoint);
  TrajectoryCost score(const Trajectory& trajectory) const;
  std::vector<TrajectoryCost> score(const std::vector<Trajectory>& trajectories) const;
  /// @brief The costs of trajectories into `costs` (its capacity reused across cycles).
  void score(const std::vector<Trajectory>& trajectories,
             std::vector<TrajectoryCost>& costs) const;
  /// @brief Index of the lowest finite total (first on ties), -1 when none is finite.
  static long best(const std::vector<TrajectoryCost>& costs);
  const ScoringConfig& config() const { return config_; }
  /// @brief The moving points of the scans of the last prepare() (MovingObstacles reads them).
  const MovingGroups& moving_groups() const { return pose_wise_.moving_groups(); }

 private:
  ScoringConfig config_;
  PoseWiseScorer pose_wise_;
  SocialScorer social_;
  bool prepared_ = false;
};

}  // namespace dynamic_gap
