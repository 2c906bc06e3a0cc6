/// @file scan_propagation.hpp
/// @brief Dynamic scan propagation [paper: Dynamic Scan Propagation, Algorithm 3]: future
///        laser scans L_k at times t_k, built from the current scan and the gap points'
///        velocity models, for pose-wise scoring.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "dynamic_gap/gap.hpp"
#include "dynamic_gap/geometry.hpp"
#include "dynamic_gap/scan.hpp"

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
  /// @brief Throws InvalidConfig naming the field and value.
  void validate() const;
};

/// @brief The scan dynamics of one beam (one entry of L-dot).
struct BeamDynamics {
  bool dynamic = false;           ///< areSimilar held for the beam's two neighbouring gap points
  Vec2 velocity = Vec2::Zero();   ///< mean of the two neighbours' gap-only velocities (m/s)
  double range_rate = 0.0;        ///< r-dot of that velocity at the beam's point (m/s)
  double bearing_rate = 0.0;      ///< beta-dot of that velocity at the beam's point (rad/s)
  long right_neighbour = -1;      ///< index into the gap-point list: nearest at bearing <= beam's
  long left_neighbour = -1;       ///< nearest at bearing > beam's (-1 where none)
};

/// @brief Assignment part of Algorithm 3: the dynamics of every beam of the scan.
///
/// A beam between two gap points takes the mean of their velocities if areSimilar holds,
/// else it is static. Deviation: the beam a gap point lies in takes that point's own model
/// (static below v_min); as written, the algorithm pairs it with the next gap point, which
/// for the left edge beam of a moving obstacle is usually on another obstacle.
///
/// Runs in O(P log P + beams) (one sort of the P gap points, then one sweep), not the
/// O(beams * P) double loop of the algorithm as written. On a full-circle scan the
/// neighbours wrap across the scan's start; on a partial scan a beam outside the first and
/// last gap point has one neighbour only and stays static. Free beams (no return) and
/// Blocked/TooClose beams (no real point) are always static.
std::vector<BeamDynamics> assign_scan_dynamics(const PolarScan& scan,
                                               const std::vector<GapPoint>& points,
                                               const ScanPropagationConfig& config);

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
  /// @brief True when an obstacle point lies in the beam at t_k.
  bool occupied(std::size_t k, std::size_t beam) const { return source(k, beam) >= 0; }
  /// @brief The obstacle point in the beam at t_k (m, exact, not snapped to the beam axis).
  const Vec2& point(std::size_t k, std::size_t beam) const {
    return points_[k * beam_count_ + beam];
  }
  /// @brief Beam of L_0 the point in the beam at t_k came from (-1: free). For a point on a
  ///        surface segment (see propagate_scan), the nearer of the segment's two ends.
  long source(std::size_t k, std::size_t beam) const { return source_[k * beam_count_ + beam]; }
  /// @brief World velocity of the obstacle point in the beam at t_k (m/s; zero if static).
  ///        Every point carries the model of the beam it came from (zero for a static beam).
  Vec2 velocity(std::size_t k, std::size_t beam) const {
    const long src = source(k, beam);
    return src < 0 ? Vec2::Zero() : dynamics_[static_cast<std::size_t>(src)].velocity;
  }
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

 private:
  friend PropagatedScans propagate_scan(const PolarScan&, const std::vector<GapPoint>&,
                                        const ScanPropagationConfig&);
  std::size_t beam_count_ = 0;
  double angle_min_ = 0.0, angle_increment_ = 0.0, range_max_ = 0.0, step_ = 0.0;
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
  std::shared_ptr<const BeamTable> table_;
};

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
///  - A beam nothing lands in is free (range_max). What was there at t = 0 has moved away,
///    and the static structure around it is carried by its own (static) beams; the space a
///    moving obstacle occluded is unknown, and free is what a ray-cast of the moved obstacle
///    shows. Keeping the old range instead would leave a ghost of the obstacle at its start.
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

}  // namespace dynamic_gap
