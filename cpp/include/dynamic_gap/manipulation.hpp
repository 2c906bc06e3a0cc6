/// @file manipulation.hpp
/// @brief Gap manipulation [paper: Gap Manipulation]: radial gap conversion, gap point
///        inflation, and the reduction of reflex gaps to convex ones [paper: Proof of
///        Collision-Free Passage].
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "dynamic_gap/gap.hpp"
#include "dynamic_gap/scan.hpp"
#include "dynamic_gap/spare_pool.hpp"
#include "dynamic_gap/ungap.hpp"

namespace dynamic_gap {

struct ManipulationConfig {
  /// Inscribed robot radius r_inscr (m).
  double robot_radius = 0.2;
  /// Inflation ratio tau_infl >= 1; r_infl = tau_infl * r_inscr (authors' default 1.5,
  /// TurtleBot2 deployment 1.25).
  double inflation_ratio = 1.5;
  /// Angle (rad) by which the far point of a radial gap is pivoted about the near point.
  /// The paper gives no value; 1.0 rad is the authors' code default (rgc_angle).
  double radial_conversion_angle = 1.0;
  /// Largest angular span (rad, < pi) a manipulated gap keeps. Wider gaps (reflex ones in
  /// particular) are reduced to this span so that every convex combination of their points
  /// lies inside the gap; a margin below pi keeps the chord away from the robot.
  double max_convex_span = 3.0;
  /// Largest inflation angle alpha_s = asin(r_infl/||p_s||) (rad, in (0, pi/2)) a gap point
  /// may have. The paper's offset h_s = r_infl/cos(alpha_s) has no bound as ||p_s|| -> r_infl
  /// (0.3001 m with r_infl = 0.3 m gives h = 11.6 m): the inflated point then leaves the
  /// neighbourhood of the obstacle edge it stands for, and since it keeps the edge's velocity,
  /// its fixed offset is wrong as soon as the line of sight turns. A gap with a point beyond
  /// this angle is dropped (DropReason::InflationDegenerate). The default, 70 deg, bounds h
  /// by 2.92 r_infl (points nearer than r_infl / sin(70 deg) = 1.064 r_infl are dropped).
  /// Measured in Experiment One (bare PN, 300,000 trials): contacts per 1,000 trials 0.8-2.1
  /// for alpha < 70 deg and 3.1-4.7 above, where every trial that left the gap lies.
  double max_inflation_angle = 7.0 * kPi / 18.0;

  /// @brief r_infl = tau_infl * r_inscr (m).
  double inflated_radius() const { return inflation_ratio * robot_radius; }
  /// @brief Throws InvalidConfig naming the field and value.
  void validate() const;
};

/// @brief Why a gap left manipulation without a manipulated counterpart.
enum class DropReason {
  PointTooClose,  ///< ||p_s|| <= r_infl: the robot already overlaps the inflated point
  SidesCross,     ///< alpha_r + alpha_l >= span: no bearing is clear of both inflated points
  InflationDegenerate,  ///< alpha_s > max_inflation_angle: h_s = r_infl/cos(alpha_s) unbounded
};

/// @brief Short name of a drop reason ("point_too_close", "sides_cross",
///        "inflation_degenerate").
const char* to_string(DropReason reason);

/// @brief A gap that was dropped, with the reason and a human-readable detail.
struct DroppedGap {
  std::size_t source = 0;  ///< index in the input list
  DropReason reason = DropReason::PointTooClose;
  std::string detail;
};

/// @brief One manipulated gap and what was done to it.
struct ManipulatedGap {
  Gap gap;                   ///< the manipulated gap (positions, ranges, bearings, velocities)
  std::size_t source = 0;    ///< index in the input list
  bool converted = false;    ///< radial gap pivoted into a swept one
  bool reduced = false;      ///< span reduced to max_convex_span
  std::array<double, 2> inflation_angle{0.0, 0.0};  ///< alpha_s per Side (rad)
  std::array<double, 2> reduction_angle{0.0, 0.0};  ///< inward rotation per Side (rad)
};

/// @brief The output of manipulate_gaps: manipulated gaps in input order, and the dropped.
struct ManipulationResult {
  std::vector<ManipulatedGap> gaps;
  std::vector<DroppedGap> dropped;
};

/// @brief Radial gap conversion [paper: Radial Gap Conversion].
///
/// The far point is rotated about the near point (the pivot) by radial_conversion_angle,
/// toward the outside of the gap: counter-clockwise when the far point is the Left one,
/// clockwise when it is the Right one (side_sign of the far side), so that the gap's
/// segment turns from radial toward tangential and the gap becomes swept. The moved point
/// takes the pivot's velocities (it translates rigidly with the near edge, whose corner
/// defines the visibility), its track_id is kept. With a scan, the moved point is pulled in
/// along its new bearing to the nearest return between its old and new bearing, so it stays
/// in free space; if the new bearing leaves a partial field of view the gap is left as is.
/// @return true when the gap was converted (only Radial gaps are).
bool convert_radial_gap(Gap& gap, const ManipulationConfig& config,
                        const PolarScan* scan = nullptr);

/// @brief Gap point inflation [paper: Gap Point Inflation] of one side point, for a point
///        with ||p_s|| > r_infl:
///   alpha_s = asin(r_infl/||p_s||), beta_s = pi/2 - alpha_s, h_s = r_infl/sin(beta_s),
/// and the point moves by h_s perpendicular to its line of sight, inward (the Right point
/// counter-clockwise, the Left point clockwise). The triangle (p_e, p_s, p_s^infl) has its
/// right angle at p_s, so the ray from the robot through p_s^infl is tangent to the circle
/// of radius r_infl about p_s; ||p_s^infl|| = ||p_s|| / cos(alpha_s) and its bearing is
/// beta_s -/+ alpha_s. The velocities are kept: the inflated point translates with the
/// obstacle edge, staying h_s from it. Throws InvalidInput when ||p_s|| <= r_infl.
GapPoint inflate_point(const GapPoint& point, Side side, double inflated_radius);

/// @brief Inflates one gap and reduces it to a convex one when its span exceeds
///        max_convex_span. Returns the drop reason instead when it cannot be inflated:
///        a point within r_infl, a point whose inflation angle exceeds max_inflation_angle,
///        or sides that cross.
///
/// Reduction: each side's state (position and velocity) is rotated rigidly about the robot,
/// inward, so that the span left is max_convex_span. A rigid rotation about the robot keeps
/// range and bearing rate, so the reduced gap is the inflated gap's fixed angular sub-window
/// at all future times too. The window is centred on preferred_bearing (e.g. the local
/// waypoint's bearing) clamped into the gap, or on the gap's middle without one, and it
/// avoids the part of a reflex gap whose bearings reach round onto an inflated point.
/// @param out receives the manipulated gap (converted stays false) when there is one.
std::optional<DropReason> inflate_gap(const Gap& gap, const ManipulationConfig& config,
                                      ManipulatedGap& out,
                                      std::optional<double> preferred_bearing = std::nullopt);

/// @brief The manipulation stage: radial conversion (skipping points attached to ungaps:
///        listed in ungaps, or with ungap_id >= 0),
///        inflation and convex reduction of every gap; un-inflatable gaps are dropped, each
///        with its reason, never kept with NaN.
/// @param waypoint local waypoint p* (robot frame, m) used to place reduced windows.
ManipulationResult manipulate_gaps(const std::vector<Gap>& gaps,
                                   const std::vector<Ungap>& ungaps,
                                   const ManipulationConfig& config,
                                   const PolarScan* scan = nullptr,
                                   std::optional<Vec2> waypoint = std::nullopt);
/// @brief manipulate_gaps() into `manipulated` and `dropped`, their capacity reused; with
///        `spares`, dropped gaps (and their detail strings) come from and go back to it, so a
///        cycle with more drops than the last allocates nothing either once warm.
void manipulate_gaps(const std::vector<Gap>& gaps, const std::vector<Ungap>& ungaps,
                     const ManipulationConfig& config, const PolarScan* scan,
                     std::optional<Vec2> waypoint, std::vector<ManipulatedGap>& manipulated,
                     std::vector<DroppedGap>& dropped, SparePool<DroppedGap>* spares = nullptr);

}  // namespace dynamic_gap
