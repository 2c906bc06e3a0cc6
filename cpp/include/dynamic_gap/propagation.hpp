/// @file propagation.hpp
/// @brief Gap propagation [paper: Gap Propagation, Algorithms 1-2]: the manipulated gaps at
///        planning time are propagated over the horizon into gap tubes.
///
/// Every gap point moves with its gap-only velocity (GapPoint::velocity, the world motion
/// expressed in the robot frame) in the robot frame fixed at planning time,
/// p(t) = p(0) + v t. The velocities of all points are used: the authors' code zeroed those
/// of points that were not on an ungap, so most gaps were planned as static.
#pragma once

#include <cstddef>
#include <vector>

#include "dynamic_gap/assignment.hpp"
#include "dynamic_gap/gap.hpp"
#include "dynamic_gap/gap_tube.hpp"

namespace dynamic_gap {

struct PropagationConfig {
  /// Local planning horizon T (s). 5 s is the TurtleBot2 deployment (authors' default 10 s).
  double horizon = 5.0;
  /// Time step of Algorithm 1 (s). The authors used 0.5 s. A step hides any event that is
  /// undone within it: two people 0.3 rad wide crossing at a relative bearing rate of
  /// 1 rad/s overlap for 0.3 s, a closing-and-reopening that a 0.5 s step can miss entirely.
  /// 0.1 s catches events of 0.1 s and longer and costs 50 extractions of ~10 points per
  /// plan (microseconds); event times are refined separately (event_tolerance), so the step
  /// only bounds which events are seen, not how precisely they are timed.
  double step = 0.1;
  /// Precision (s) to which the time of a change (closing, reopening, interruption) is
  /// found by bisection between the two steps that bracket it.
  double event_tolerance = 1e-3;
  /// The earlier version of the planner (benchmark baseline): each tube ends at its gap's
  /// first change, with GapTube::truncated set, instead of following it to the horizon.
  bool truncate_at_first_change = false;

  /// @brief Throws InvalidConfig naming the field and value.
  void validate() const;
};

/// @brief A point moved for t seconds with its gap-only velocity: position, range and
///        bearing updated; velocity, identities (track_id, ungap_id) and beam kept.
GapPoint propagate_point(const GapPoint& point, double t);

/// @brief A gap found among propagated points. Points are numbered 2 g + side (Right = 0,
///        Left = 1) for gap g of the propagated list.
struct PropagatedGap {
  std::size_t right = 0;   ///< id of the Right point
  std::size_t left = 0;    ///< id of the Left point
  bool available = true;   ///< right -> left (open) vs left -> right (closed)
};

/// @brief Algorithm 2 on the points of `gaps` propagated to time t (s).
///
/// Points are sorted counter-clockwise by bearing (Left before Right at equal bearings, as
/// at a point shared by two adjacent gaps). Scanning from the first Right point, each
/// unassigned point i looks at the next unassigned points j: a point of its own side ends
/// the search (the authors' rule: that point is the better partner for what follows); one of
/// the other side pairs with it unless both lie on the same ungap (ungap_id >= 0 and equal:
/// the two ends of one moving obstacle, skipped). Right -> Left is an available gap, Left ->
/// Right an unavailable (closed) one.
/// Full circle: the scan is cyclic. Partial field of view: the points are read as one
/// sequence from bearing -pi to pi without wrapping, starting at the first point whatever
/// its side (the cut at +/-pi, straight behind the robot, lies outside every partial field
/// of view centred on the heading), so nothing pairs across the unseen sector.
std::vector<PropagatedGap> extract_propagated_gaps(const std::vector<Gap>& gaps, double t,
                                                   bool full_circle);

/// @brief Algorithm 1: one gap tube per input gap, over [0, horizon].
///
/// At each step the points are propagated, the gaps extracted (Algorithm 2), and associated
/// with the previous step's by a rectangular assignment on
/// d_ij = ||p_l,i - p_l,j||^2 + ||p_r,i - p_r,j||^2 (previous positions against current).
/// A tube follows the gap its previous gap is assigned to; while that gap keeps the same two
/// points and availability the current segment grows. When the points change (interruption)
/// or availability flips (closing, reopening) a new segment starts, with the new gap's state
/// at the change time, found to event_tolerance by bisection (the segment boundary is the
/// first bracketing time at which the new state holds). A tube whose gap is left unassigned
/// keeps its two points as a closed (unavailable) gap, which stays in the next association
/// so that it can reopen.
///
/// Deviation (wrap handling, documented in the source): an available pair of Algorithm 2 is
/// read as closed when its free arc lies inside an obstacle arc of t = 0 (the arc from the
/// Left point of one gap to the Right point of the next) followed continuously in time,
/// e.g. the two ends of the only gap of a full circle that have crossed, which Algorithm 2
/// alone reads as an open gap all the way round behind the robot.
///
/// The first segment of each tube is the input gap itself (start 0). Positions in later
/// segments are those at the segment start; velocities are the input gap-only velocities.
/// @throws InvalidInput for non-finite positions or velocities.
std::vector<GapTube> propagate_gaps(const std::vector<Gap>& gaps, bool full_circle,
                                    const PropagationConfig& config = {});

namespace propagation_detail {
/// An obstacle arc of t = 0: from a Left point counter-clockwise to the Right point after it.
struct ObstacleArc {
  std::size_t left = 0, right = 0;
  double extent0 = 0.0;  ///< its angle at t = 0 (rad)
};
/// What one tube follows from step to step.
struct TubeState {
  PropagatedGap gap;
  bool ghost = false;  ///< its gap was left unassigned: carried as a closed gap of its points
  long row = -1;       ///< its row in the next association
  bool done = false;   ///< truncated at its first change
};
/// The gaps extracted at one time of the current step (the step's end or a bisection time).
struct Extraction {
  double time = 0.0;
  std::vector<PropagatedGap> gaps;
};
/// Whether the static obstacle arcs cover the middle of a static gap (right id -> left id).
struct StaticCover {
  std::size_t left = 0;
  bool known = false;
  bool covered = false;
};
}  // namespace propagation_detail

/// @brief Every buffer propagate_gaps needs, owned by a caller that plans every cycle: once
///        it has served as many gaps (and as many events in one step) as a new call needs,
///        that call allocates nothing. The members are the stage's scratch, not results.
struct PropagationWorkspace {
  // Per point, id = 2 g + side. A point without velocity is at one position (bit for bit)
  // at every t >= 0: only the moving ones are evaluated again.
  std::vector<std::size_t> moving;   ///< ids of the points with a velocity
  std::vector<char> moves;           ///< by id
  std::vector<Vec2> position;        ///< at the time being extracted
  std::vector<Vec2> position_step;   ///< at the current step's end
  std::vector<Vec2> position_prev;   ///< at the previous step's end
  std::vector<double> bearing;       ///< at the time being extracted
  std::vector<double> bearing_step;  ///< at the current step's end (read again by the commit)
  std::vector<Vec2> atan2_input;     ///< the position whose bearing is atan2_output
  std::vector<double> atan2_output;
  std::vector<std::size_t> order;  ///< ids counter-clockwise, kept between times (nearly sorted)
  bool order_changed = true;       ///< since `raw` was extracted
  std::vector<PropagatedGap> raw;  ///< Algorithm 2 on `order`, before the arc test
  std::vector<char> in_available;
  // The obstacle arcs of t = 0, followed continuously; a static arc keeps its extent.
  std::vector<propagation_detail::ObstacleArc> arcs;
  std::vector<std::size_t> moving_arcs, static_arcs;  ///< indices into arcs
  std::vector<double> theta0, theta_prev, unwrapped_prev, extents;
  std::vector<propagation_detail::StaticCover> static_cover;  ///< by Right id
  // One step of Algorithm 1.
  std::vector<propagation_detail::Extraction> extractions;  ///< the first `extracted` are valid
  std::size_t extracted = 0;
  std::vector<PropagatedGap> prev, cur, rows;
  std::vector<propagation_detail::TubeState> state;
  std::vector<double> cost;  ///< rows x cols, column-major
  bool costs_finite = false;        ///< no cost of this call can overflow
  bool static_pairs_known = false;  ///< the two below are those of the list `prev`
  bool static_pairs_distinct = false;
  std::vector<std::size_t> moving_gaps;  ///< indices in `prev` of the gaps with a moving point
  AssignmentWorkspace assignment_workspace;
  Assignment assignment;
  std::vector<GapTube> spare_tubes;  ///< beyond the last call's count, kept for their buffers
};

/// @brief propagate_gaps into caller-owned tubes (resized to gaps.size(); their segment
///        buffers are reused), with a caller-owned workspace: the same tubes, bit for bit, as
///        the function above, which wraps this one. After a throw, tubes and workspace hold
///        unspecified (valid) contents.
/// @throws InvalidInput for non-finite positions or velocities.
void propagate_gaps(const std::vector<Gap>& gaps, bool full_circle, const PropagationConfig& config,
                    PropagationWorkspace& workspace, std::vector<GapTube>& tubes);

}  // namespace dynamic_gap
