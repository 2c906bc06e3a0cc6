/// @file scan_propagation.hpp
/// @brief Dynamic scan propagation [paper: Dynamic Scan Propagation, Algorithm 3]: future
///        laser scans L_k at times t_k, built from the current scan and the gap points'
///        velocity models, for pose-wise scoring.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

#include "dynamic_gap/gap.hpp"
#include "dynamic_gap/geometry.hpp"
#include "dynamic_gap/scan.hpp"
#include "dynamic_gap/surface_tracking.hpp"

namespace dynamic_gap {

struct ScanPropagationConfig {
  /// Time between propagated scans, t_k = k * step (s). Use the rollout's step so that
  /// trajectory pose k is scored against scan k.
  double step = 0.5;
  /// Last propagated time (s); scans are made for t_k <= horizon (+ a rounding margin).
  double horizon = 5.0;
  /// v_min of areSimilar (eq. isSimilar): a gap point slower than this is static (m/s).
  double min_speed = 0.1;
  /// Two consecutive obstacle beams whose ranges differ by less than this are one surface:
  /// when they move apart (an obstacle approaching the robot subtends a wider angle), the
  /// beams between their propagated points are filled from the segment joining them (m).
  double surface_jump = 0.3;
  /// How far along its surface (arc length over the surface's returns) one moving tracked
  /// point carries its velocity when no second moving point of that surface bounds the
  /// motion (m). It must cover what is seen of one person: half a circle, pi r, is 0.94 m for
  /// r = 0.3 m. Beyond it the surface (a wall the person touches) stays static.
  double moving_extent = 1.0;
  /// A beam a moving surface vacates whose background the scan never showed (free space or
  /// other moving things on both sides) is an obstacle this far behind the moving surface's
  /// old range (m), at most range_max: 0 puts it where the person was (a ghost that blocks
  /// passing behind every person walking in the open).
  double unknown_depth = 0.0;
  /// Track uncertainty: a beam whose model point has posterior sigma_v (its larger axis)
  /// above converged_velocity_std is scored as if its point could be anywhere within
  ///   reach(t) = min(max_uncertainty_reach, uncertainty_gain (sigma_v - converged_velocity_std) t)
  /// of where the model puts it (see PropagatedScans::reach). A new track starts at zero
  /// velocity with sigma_v = estimation.initial_velocity_std (1 m/s): a person stepping out
  /// from behind an obstacle was planned as static for the scans its filter needs to
  /// converge. uncertainty_gain: multiple of the excess sigma_v (1 = one standard
  /// deviation); 0 turns the reach off.
  double uncertainty_gain = 1.0;
  /// sigma_v of a converged track (m/s): the default filter settles at 0.13-0.16 m/s (process
  /// noise 0.1, 3 cm measurements at 25 Hz), so converged walls do not grow; a new track
  /// passes below it within about 8 scans (0.3 s at 25 Hz).
  double converged_velocity_std = 0.2;
  /// Bound on the reach (m): how far beyond its model an unconverged point is assumed to
  /// get (a person from rest at up to 1 m/s for half a second; the filter has converged
  /// long before the planner acts on the later poses).
  double max_uncertainty_reach = 0.5;
  /// @brief Throws InvalidConfig naming the field and value.
  void validate() const;
};

/// @brief sigma_v taken for a tracked point whose own sigma is not a number (a broken input):
///        unknown, so its reach is the cap (ScanPropagationConfig::max_uncertainty_reach).
constexpr double kUnknownVelocityStd = 1e9;

/// @brief The scan dynamics of one beam (one entry of L-dot).
struct BeamDynamics {
  bool dynamic = false;           ///< the beam's surface moves (see assign_scan_dynamics)
  Vec2 velocity = Vec2::Zero();   ///< its gap-only velocity (m/s); zero when static
  double range_rate = 0.0;        ///< r-dot of that velocity at the beam's point (m/s)
  double bearing_rate = 0.0;      ///< beta-dot of that velocity at the beam's point (rad/s)
  long right_neighbour = -1;      ///< index into the gap-point list: nearest at bearing <= beam's
  long left_neighbour = -1;       ///< nearest at bearing > beam's (-1 where none)
  /// Index into the gap-point list of the tracked point whose model the beam takes (the
  /// nearer one when two are averaged); -1 when no tracked point of its surface is near.
  long model_point = -1;
  /// Posterior sigma_v of the model point (its larger axis; of the two, the larger) (m/s).
  double velocity_std = 0.0;
};

/// @brief Assignment part of Algorithm 3: the dynamics of every beam of the scan.
///
/// Deviation from the paper, whose areSimilar gives every beam between two similarly moving
/// gap points their mean velocity: between two people walking side by side that is the wall
/// behind them (42 wall beams at 0.5 m/s in a measured scene), which then walked off with
/// them. Here a return moves only when a tracked point says that its own surface moves:
///  - A surface is a maximal run of consecutive returns (Hit or Filled) whose ranges differ
///    by less than surface_jump; a wall seen past a person is another surface than the person.
///  - A gap point is evidence of its surface's motion unless it is an occlusion edge: the
///    end of a surface next to a nearer obstacle (a wall's edge beside a person slides along
///    the wall as the person moves; it is tracked as moving, up to 1 m/s was measured, but the
///    wall does not move), next to free beams at range_max (where a surface leaves the range,
///    its visible end slides as the robot moves) or at the edge of a partial field of view.
///  - The beam of an evidence point takes that point's model (static below v_min).
///  - A beam between the two nearest evidence points of its surface (one each side, along the
///    surface), both moving and similar (eq. isSimilar), takes their mean: the two ends of one
///    person, or of a group of people walking together that the scan merges into one surface.
///  - Otherwise it takes the model of the nearer of the two (by arc length along the surface;
///    a tie goes to the slower) if that one is within moving_extent, else it is static: a
///    person touching a wall is one surface with it, and moves, but the wall beyond does not.
///
/// Runs in O(P log P + beams) (one sort of the P gap points, then sweeps over the beams).
/// On a full-circle scan surfaces wrap across the scan's start. Free beams (no return) and
/// Blocked/TooClose beams (no real point) are always static.
std::vector<BeamDynamics> assign_scan_dynamics(const PolarScan& scan,
                                               const std::vector<GapPoint>& points,
                                               const ScanPropagationConfig& config);

struct ScanPropagationWorkspace;

/// @brief The propagated scans L_0 ... L_K on the beam geometry of the current scan, in
///        the robot frame at planning time (the frame trajectories are rolled out in).
///
/// Beam i of L_k holds the nearest obstacle point that lands in it at t_k, or nothing
/// (free, range = range_max). A beam keeps no point of its own: see propagate_scan.
class PropagatedScans {
 public:
  std::size_t steps() const { return times_.size(); }  ///< K + 1 (L_0 included)
  std::size_t beams() const { return beam_count_; }
  double time(std::size_t k) const { return times_[k]; }
  const std::vector<double>& times() const { return times_; }
  double step() const { return step_; }
  /// @brief Index k of the scan nearest in time to t (clamped to [0, K]).
  std::size_t index_at(double t) const;

  /// @brief Ranges of L_k (m), beams() values; range_max where the beam is free.
  const double* ranges(std::size_t k) const { return &ranges_[k * beam_count_]; }
  double range(std::size_t k, std::size_t beam) const { return ranges_[k * beam_count_ + beam]; }
  /// @brief Source of a background point: a beam a moving surface vacated (static).
  static constexpr long kBackground = -2;
  /// @brief True when an obstacle point lies in the beam at t_k.
  bool occupied(std::size_t k, std::size_t beam) const { return source(k, beam) != -1; }
  /// @brief True when the beam's point at t_k is the background of a vacated beam.
  bool background(std::size_t k, std::size_t beam) const {
    return source(k, beam) == kBackground;
  }
  /// @brief The obstacle point in the beam at t_k (m, exact, not snapped to the beam axis).
  const Vec2& point(std::size_t k, std::size_t beam) const {
    return points_[k * beam_count_ + beam];
  }
  /// @brief Beam of L_0 the point in the beam at t_k came from (-1: free; kBackground: the
  ///        background of a vacated beam). For a point on a surface segment (see
  ///        propagate_scan), the nearer of the segment's two ends.
  long source(std::size_t k, std::size_t beam) const { return source_[k * beam_count_ + beam]; }
  /// @brief World velocity of the obstacle point in the beam at t_k (m/s; zero if static).
  ///        Every point carries the model of the beam it came from (zero for a static beam
  ///        and for background).
  Vec2 velocity(std::size_t k, std::size_t beam) const {
    const long src = source(k, beam);
    return src < 0 ? Vec2::Zero() : dynamics_[static_cast<std::size_t>(src)].velocity;
  }
  /// @brief How far beyond its position the point in the beam at t_k could be, given its
  ///        source beam's track uncertainty (m; see ScanPropagationConfig::uncertainty_gain).
  ///        Scoring measures distances to the point less this reach. 0 at t = 0, for static
  ///        structure without an unconverged track, for background and hidden points.
  double reach(std::size_t k, std::size_t beam) const {
    const long src = source(k, beam);
    if (src < 0) return 0.0;
    return std::min(reach_cap_, reach_rate_[static_cast<std::size_t>(src)] * times_[k]);
  }
  /// @brief The largest reach of any point of L_k (m).
  double max_reach(std::size_t k) const {
    return std::min(reach_cap_, max_reach_rate_ * times_[k]);
  }
  /// @brief Static points (returns and seen background) that a moving point covers at t_k;
  ///        not in any beam of L_k (see propagate_scan).
  const Vec2* hidden(std::size_t k) const { return hidden_.data() + hidden_begin_[k]; }
  std::size_t hidden_count(std::size_t k) const {
    return hidden_begin_[k + 1] - hidden_begin_[k];
  }
  /// @brief One byte per beam of L_k, 1 where the beam holds a moving point (one a moving
  ///        beam of L_0 was deposited in, see propagate_scan), else 0: every other beam holds a
  ///        static point, background or nothing, so a reader of the moving points can skip
  ///        eight beams at a time where the bytes are all 0.
  const std::uint8_t* moved(std::size_t k) const { return moved_.data() + k * beam_count_; }
  /// @brief The scan dynamics (L-dot) the scans were built from.
  const std::vector<BeamDynamics>& dynamics() const { return dynamics_; }
  /// @brief Number of beams with a model (diagnostics).
  std::size_t dynamic_beams() const;

  // Beam geometry, as in the PolarScan the scans were made from.
  double angle_min() const { return angle_min_; }
  double angle_increment() const { return angle_increment_; }
  double range_max() const { return range_max_; }
  bool full_circle() const { return full_circle_; }
  /// @brief Bearing of beam i (rad, [-pi, pi)).
  double bearing(std::size_t i) const {
    return table_ ? table_->bearing[i]
                  : wrap_angle(angle_min_ + static_cast<double>(i) * angle_increment_);
  }
  /// @brief Beam nearest to a bearing; -1 outside a partial field of view.
  long beam_at(double bearing) const;
  /// @brief beam_at(bearing_of(p)) bit for bit, found without an atan2 where that is certain:
  ///        a polynomial bearing (good to 1e-5 rad) guesses the beam, cross products with the
  ///        bisectors between beams confirm it or walk on. p's side of a bisector is certain
  ///        more than 1e-9 rad from it (the atan2 and the beam geometry are good to 1e-15);
  ///        nearer, at the first and last beams (where beam_at wraps), on a partial field of
  ///        view and after a few beams of walking, the atan2 decides. An atan2 per moving beam
  ///        and step was a third of propagate_scan with six people in view.
  long beam_of(const Vec2& p) const { return beam_of(p, p.norm()); }

 private:
  friend void propagate_scan(const PolarScan&, const std::vector<GapPoint>&,
                             const ScanPropagationConfig&, ScanPropagationWorkspace&,
                             PropagatedScans&, const std::vector<SurfaceMotion>*);
  /// beam_of with norm = |p| known (propagate_scan has it: one square root, not three).
  long beam_of(const Vec2& p, double norm) const;
  std::size_t beam_count_ = 0;
  double angle_min_ = 0.0, angle_increment_ = 0.0, range_max_ = 0.0, step_ = 0.0;
  double half_cos_ = 1.0, half_sin_ = 0.0;  // of half a beam: the bisectors of beam_of
  double inverse_increment_ = 0.0;          // beam_of's guess
  bool full_circle_ = false;
  std::vector<double> times_;
  // L_k beam b at [k * beams() + b]: one block per quantity, not a vector per scan (the
  // 4 (K + 1) allocations per cycle and their page faults were a tenth of the cycle), and
  // 28 bytes per beam and step (velocities come from the source beam's model, sources are
  // 32 bit), so that 2048 beams x 11 steps stay within the caches.
  std::vector<double> ranges_;
  std::vector<Vec2> points_;
  std::vector<std::int32_t> source_;
  std::vector<BeamDynamics> dynamics_;
  std::vector<double> reach_rate_;         // per beam of L_0 (m/s)
  double max_reach_rate_ = 0.0, reach_cap_ = 0.0;
  std::vector<Vec2> hidden_;               // all steps' hidden points, step by step
  std::vector<std::size_t> hidden_begin_;  // K + 2 offsets into hidden_
  std::vector<std::uint8_t> moved_;        // [k * beams() + b]: see moved()
  std::shared_ptr<const BeamTable> table_;
};

/// @brief What lies behind a moving beam once its surface has moved away.
struct Background {
  double range = 0.0;  ///< m; 0 for beams that are not dynamic
  bool seen = false;   ///< derived from static structure the scan shows; false: unknown
};

/// @brief The background of every beam of a moving run, for the beams it vacates.
///
/// A run is a maximal set of consecutive dynamic beams of one surface. Per cycle the scan
/// shows what lies beside the run, not behind it; a beam beside the run is background when it
/// is a static return no nearer than the run's end next to it (less surface_jump: a wall the
/// person touches continues behind it). Behind the run, never nearer than the moving surface
/// was (nothing static stood in front of it):
///  - both sides background: the segment between the two beside-points (exact for a straight
///    wall behind a person), read on the beam's axis, at most the farther of the two ranges;
///  - one side: that side's surface continued straight (the line through its two beams next
///    to the run) up to range_max, or its range where the line misses the axis or that side
///    shows a single beam. Behind a person crossing in front of a doorway the hidden part is
///    wall, the conservative reading; the doorway's visible beams stay free;
///  - neither (free space or other moving things beside it, or a field-of-view edge): unknown,
///    taken as an obstacle unknown_depth behind the beam's own old range, i.e. behind where
///    the moving surface was.
/// A per-beam memory of what was seen before a person covered it would know more; it needs
/// the ego motion between scans and the planner keeps no scan history, so it is not done.
std::vector<Background> vacated_background(const PolarScan& scan,
                                           const std::vector<BeamDynamics>& dynamics,
                                           const ScanPropagationConfig& config);

/// @brief Scratch buffers of scan propagation, owned by the caller and reused from cycle to
///        cycle: with a warm workspace and output, propagate_scan allocates nothing.
struct ScanPropagationWorkspace {
  /// The nearest motion evidence along a surface, and the arc length to it.
  struct Nearest {
    long point = -1;
    double arc = 0.0;
  };
  /// Where a moving beam's point is at t_k, and the beam it lands in (-1: outside the field
  /// of view or the range).
  struct Landing {
    Vec2 at = Vec2::Zero();
    double range = 0.0;  // |at|
    long beam = -1;
    bool crossed = false;  // a surface segment crossed `beam` at t_k
  };
  // assign_scan_dynamics
  std::vector<double> offsets;
  std::vector<std::size_t> order;
  std::vector<long> own, mark;
  std::vector<Nearest> right, left;
  std::vector<double> speed, sigma_v;  // per gap point: |velocity|, larger velocity sigma
  std::vector<char> joined;  // ScanSurfaces
  // vacated_background
  std::vector<char> done;
  // propagate_scan
  std::vector<Background> background;
  std::vector<std::int32_t> base_source;
  std::vector<std::size_t> moving;
  std::vector<std::pair<std::size_t, std::size_t>> surfaces;
  std::vector<char> in_surface;
  std::vector<Landing> land;
};

/// @brief assign_scan_dynamics into `out`, with the workspace's buffers (no allocation once
///        they and `out` have grown to the scan's size).
/// With `surface_motion` (one entry per beam, from SurfaceTracker), a return of a moving
/// surface takes the surface's velocity when its gap-point model is static, or moving but
/// less certain (larger sigma_v) than the surface's filter: a person filling a doorway, with
/// no gap point of its own, moves. It only adds motion; static surfaces keep the gap model.
void assign_scan_dynamics(const PolarScan& scan, const std::vector<GapPoint>& points,
                          const ScanPropagationConfig& config,
                          ScanPropagationWorkspace& workspace, std::vector<BeamDynamics>& out,
                          const std::vector<SurfaceMotion>* surface_motion = nullptr);

class ScanSurfaces;

/// @brief assign_scan_dynamics on the surfaces of the scan already built with
///        config.surface_jump (propagate_scan builds them once, for the assignment and the
///        background); `workspace.joined` may be their storage.
void assign_scan_dynamics(const PolarScan& scan, const ScanSurfaces& surfaces,
                          const std::vector<GapPoint>& points, const ScanPropagationConfig& config,
                          ScanPropagationWorkspace& workspace, std::vector<BeamDynamics>& out,
                          const std::vector<SurfaceMotion>* surface_motion = nullptr);

/// @brief vacated_background into `out`, with the workspace's buffers.
void vacated_background(const PolarScan& scan, const std::vector<BeamDynamics>& dynamics,
                        const ScanPropagationConfig& config, ScanPropagationWorkspace& workspace,
                        std::vector<Background>& out);

/// @brief Algorithm 3: assign the scan dynamics, then make L_k for t_k = 0, step, ..., horizon.
///
/// Deviations from the paper, on purpose:
///  - Each beam's model is the mean of its two neighbours' Cartesian (gap-only) velocities,
///    and its point moves as p_i + v_i t_k, instead of averaging (r-dot, beta-dot) and
///    advancing L_0 + L-dot t_k in polar coordinates. Every gap point has a constant-velocity
///    model, so an obstacle point truly moves on a straight line: for a rigidly translating
///    obstacle all its surface points share one Cartesian velocity, whereas their polar
///    rates differ point to point (beta-dot ~ 1/r), and the linearised polar update turns a
///    straight path into a spiral (a point passing at 2 m and 1 m/s keeps r = 2 m in polar
///    while its true range after 5 s is 5.39 m). BeamDynamics still reports r-dot, beta-dot.
///  - Index remapping: a propagated point lands in the beam of its new bearing (the nearest
///    range wins), not in its old index as the brute-force original did. Points that leave
///    a partial field of view are dropped.
///  - A beam a moving surface vacates (nothing lands in it) is not free: it holds the
///    background, the static structure the scan shows beside the moving surface's run of
///    beams (see vacated_background). Deviation from the paper, whose vacated beams keep
///    their old range (a ghost of the obstacle at its start) in the brute force, and from the
///    first version of this code, which made them free up to range_max: a wall behind two
///    people walking side by side became free and a pose 0.2 m from it scored as safe.
///    Background seen beside the run lies behind the moving surface at every t_k; where the
///    surface still covers it, it is kept as a hidden point (below).
///  - Hidden static points: a beam holds one point (the nearest), so a static return (or seen
///    background) that a moving point covers at t_k would vanish from L_k while a person walks
///    in front of it, though it is still there for a robot pose behind the person. Such points
///    are kept per step in hidden(k), which scoring reads with the beams.
///  - Surfaces: consecutive moving beams of L_0 with a range difference below surface_jump
///    and (nearly) one velocity are one surface. At t_k every beam whose axis crosses the
///    segment between two such propagated neighbours takes the crossing point (nearest
///    wins); a propagated point itself is used only where no segment crossed its beam.
///    This reads ranges on the beam axis (an off-axis point near a disc's limb is cm off a
///    ray-cast) and leaves no holes when an approaching obstacle spreads its points over
///    more beams than they came from.
///
/// Cost: O(P log P + beams) for the assignment; per step O(moving beams + beams crossed by
/// their segments) on top of an O(beams) copy of the static part.
PropagatedScans propagate_scan(const PolarScan& scan, const std::vector<GapPoint>& points,
                               const ScanPropagationConfig& config);

/// @brief propagate_scan into `out` (its buffers reused: the planner keeps one across
///        cycles), with the workspace's scratch buffers; the same scans bit for bit. In steady
///        state (same beams and horizon, no more moving beams or hidden points than before)
///        it allocates nothing.
///        `surface_motion`: see assign_scan_dynamics.
void propagate_scan(const PolarScan& scan, const std::vector<GapPoint>& points,
                    const ScanPropagationConfig& config, ScanPropagationWorkspace& workspace,
                    PropagatedScans& out,
                    const std::vector<SurfaceMotion>* surface_motion = nullptr);

}  // namespace dynamic_gap
