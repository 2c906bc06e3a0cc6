/// @file surface_tracking.hpp
/// @brief Motion of every scan return, not only of gap end points (issue 12, item 1): the
///        scan is cut into surfaces, each surface is associated with the previous scan's
///        surfaces through the ego motion, and a constant-velocity filter per surface
///        estimates its world velocity from how its returns moved.
///
/// Beyond the paper, whose model knows motion only at gap end points: a person who fills a
/// doorway makes no gap and was planned as static; a person walking in front of a wall
/// between two gaps had no velocity of its own.
///
/// How a surface's velocity is measured (one scan to the next):
///  - The previous scan's returns, each moved by its surface's velocity over dt and then into
///    the current robot frame (the ego displacement of the step), are drawn into the current
///    beams as a predicted scan: consecutive returns of one surface are joined by a segment,
///    and a beam holds the nearest segment it crosses (z-buffer), with the segment's normal.
///  - A current return matches the predicted surface in its beam when their ranges differ by
///    less than `gate`; a current surface continues the previous surface most of its returns
///    match (a new filter when none does).
///  - Each matched return says how far the surface moved beyond the prediction along the
///    predicted segment's normal (point-to-line, as in ICP): e = n . (p - q) = n . dv dt.
///    Motion along a surface (a wall sliding along itself) is unobservable, and the filter's
///    covariance keeps it so (a wall's velocity along itself stays at its static prior).
///  - The filter's state is the world velocity v of the surface in the robot frame, with a
///    white-acceleration process noise; the measurements update it in information form.
/// A surface moves when its speed is at least `min_speed` and significantly non-zero given its
/// covariance (v' P^-1 v >= significance): static structure with range noise stays static.
#pragma once

#include <cstddef>
#include <vector>

#include "dynamic_gap/ego_motion.hpp"
#include "dynamic_gap/geometry.hpp"
#include "dynamic_gap/range_noise.hpp"
#include "dynamic_gap/scan.hpp"

namespace dynamic_gap {

struct SurfaceTrackingConfig {
  /// Off: no surface has a velocity (the paper's gap-point-only model).
  bool enabled = true;
  /// Neighbouring returns closer in range than this are one surface (m).
  double surface_jump = 0.3;
  /// Surfaces of fewer returns are not tracked (a stray return, a far table leg).
  int min_beams = 3;
  /// A return matches the predicted surface in its beam within this range difference (m):
  /// above what a person walks between two scans (1.5 m/s at 10 Hz is 0.15 m).
  double gate = 0.25;
  /// White-acceleration power spectral density of a surface (m^2/s^3), as for gap points.
  double process_noise = 0.1;
  /// Standard deviation of one return's range (m): a floor; the scans' own roughness
  /// (RangeNoiseEstimate) raises it for a noisier sensor.
  double range_noise = 0.03;
  /// At most this many returns count as independent per scan: the returns of one surface
  /// share its errors (legs that swing, a body that is not rigid, the chords of a curve), and
  /// a 200-beam wall would otherwise be certain to the mm/s after one scan.
  int max_independent_beams = 30;
  /// sigma of a new surface's velocity about the static prior v = 0 (m/s); also the bound on
  /// the sigma of an unobservable direction.
  double initial_velocity_std = 1.0;
  /// A surface moves when |v| >= min_speed (m/s) ...
  double min_speed = 0.1;
  /// ... and v' P^-1 v >= significance (chi-square, 2 dof: 9.21 is the 99 % quantile).
  double significance = 9.21;
  /// A step whose odometry poses differ from what the twist gives by more than this (m, rad)
  /// is an odometry jump (a reset, a relocalisation): the twist is taken instead. Copies of
  /// control.odometry_jump_distance and control.odometry_jump_angle (PlannerConfig::resolved).
  double pose_jump_distance = 0.1;
  double pose_jump_angle = 0.1;
  /// @brief Throws InvalidConfig naming the field and value.
  void validate() const;
};

/// @brief The step between two scans for surface tracking: the difference of their odometry
///        poses when both are known and agree with the twist (within the jump thresholds),
///        else the midpoint twist held over dt.
Displacement surface_step(const EgoMotion& before, const EgoMotion& after, double dt,
                          const SurfaceTrackingConfig& config);

/// @brief The motion of one beam's return, from its surface's filter.
struct SurfaceMotion {
  long surface = -1;              ///< index into SurfaceTracker::surfaces(); -1: untracked
  bool moving = false;            ///< its surface moves (see SurfaceTrackingConfig)
  Vec2 velocity = Vec2::Zero();   ///< world velocity in the robot frame (m/s)
  double velocity_std = 0.0;      ///< sigma of the velocity, larger axis (m/s)
};

/// @brief One tracked surface of the current scan.
struct TrackedSurface {
  long id = -1;                   ///< identity across scans (a split surface shares it)
  std::size_t first_beam = 0;     ///< its first beam (counter-clockwise)
  std::size_t beams = 0;          ///< number of consecutive beams (wrapping on a full circle)
  Vec2 centroid = Vec2::Zero();   ///< mean of its returns (m, robot frame)
  Vec2 velocity = Vec2::Zero();   ///< world velocity in the robot frame (m/s)
  Mat2 covariance = Mat2::Zero(); ///< of the velocity (m^2/s^2)
  bool moving = false;
  std::size_t matched = 0;        ///< returns matched to the predicted scan this scan
  int age = 0;                    ///< scans since the filter started
};

/// @brief Keeps one velocity filter per surface across scans. Single-threaded; its buffers are
///        reused across scans (no heap allocation once warm).
class SurfaceTracker {
 public:
  explicit SurfaceTracker(const SurfaceTrackingConfig& config = {});
  /// @brief Tracks the surfaces of `scan`, taken dt seconds after the previous one over which
  ///        the robot moved by `step` (in the previous robot frame). With carry false (the
  ///        first scan, or after a silence) every surface starts a new filter. Writes one
  ///        SurfaceMotion per beam into `motion`. The result becomes the state only through
  ///        commit(), so that a later stage that refuses the scan leaves the filters as they were.
  void track(const PolarScan& scan, const Displacement& step, double dt, bool carry,
             std::vector<SurfaceMotion>& motion);
  /// @brief Makes the last track() the state the next scan is associated with.
  void commit();
  /// @brief Forgets every surface.
  void reset();
  /// @brief The surfaces of the last track().
  const std::vector<TrackedSurface>& surfaces() const {
    return committed_ ? previous_.surfaces : next_.surfaces;
  }
  const SurfaceTrackingConfig& config() const { return config_; }
  /// @brief The odometry error of the last step that the static majority of the returns
  ///        showed: x, y (m) and yaw (rad), removed before the surfaces' velocities are measured.
  const Eigen::Vector3d& odometry_correction() const { return correction_; }
  /// @brief The range noise the last track() assumed (m): config().range_noise, or the scans'
  ///        measured noise when that is larger.
  double range_noise() const { return range_noise_; }
  /// @brief The scans' measured range noise (m) with the last track()'s scan included, before
  ///        any floor: 0 until a scan had enough surface returns to measure (never with
  ///        tracking off). GapPerception's gap-point filters take it with their own floor.
  double measured_range_noise() const { return measured_noise_; }

 private:
  /// What one scan leaves for the next.
  struct State {
    std::vector<TrackedSurface> surfaces;
    std::vector<Vec2> points;          ///< per beam, its return (robot frame)
    std::vector<long> surface_of;      ///< per beam, index into surfaces or -1
    bool full_circle = false;
    bool valid = false;
  };
  /// The previous scan drawn into the current beams.
  struct Predicted {
    double range = 0.0;
    Vec2 normal = Vec2::Zero();
    long surface = -1;  ///< index into the previous scan's surfaces; -1: nothing predicted
  };
  void segment(const PolarScan& scan);
  void draw_prediction(const PolarScan& scan, const Displacement& step, double dt);
  /// Cuts a surface whose returns match several predicted surfaces (surface_merges.cpp).
  void split_merged(const PolarScan& scan);
  /// split_merged's steps: run `from` joins run `into` (adjacent); neighbouring runs of one
  /// label (by_motion: of surfaces that move alike) join.
  void join(std::size_t from, std::size_t into);
  void join_alike(bool by_motion);
  bool move_alike(long a, long b) const;
  void measure(const PolarScan& scan, const Displacement& step, double dt, bool carry);
  void correct_odometry(const PolarScan& scan);
  /// The previous scan's beam `steps` beams from j along j's surface (as far as it goes).
  std::size_t along_surface(std::size_t j, int steps) const;
  /// How far return b moved beyond the prediction along the predicted normal, less the
  /// odometry correction (m).
  double residual(const PolarScan& scan, std::size_t b) const;
  SurfaceTrackingConfig config_;
  State previous_, next_;
  bool committed_ = false;             // previous_ holds the last track()'s result
  long next_id_ = 0, pending_next_id_ = 0;
  std::vector<Predicted> predicted_;   // per current beam
  std::vector<Vec2> moved_;            // per previous beam: its return moved into the current frame
  std::vector<double> position_;       // per previous beam: its moved return's beam position
  std::vector<char> joined_;           // the current scan's surface adjacency
  struct Run {
    long label;                        // the predicted surface its returns match
    std::size_t first, last, count;    // offsets into the surface; matched returns
  };
  std::vector<Run> runs_;              // split_merged's runs of one surface
  std::vector<TrackedSurface> split_;  // split_merged's output, swapped with next_.surfaces
  std::vector<char> reference_;        // per previous surface: static reference for the correction
  struct Row {
    Eigen::Vector3d j;  // d residual / d (x, y, yaw) of the odometry correction
    double e;           // residual (m)
  };
  std::vector<Row> rows_;              // the correction's matched reference returns
  struct Match {
    Vec2 normal;  // of the predicted segment in the return's beam
    double e;     // residual(): beyond the prediction, less the odometry correction (m)
  };
  std::vector<Match> matches_;         // one surface's returns matched to its source, in beam order
  Eigen::Vector3d correction_ = Eigen::Vector3d::Zero();  // odometry error of the step: x, y (m), yaw (rad)
  RangeNoiseEstimate noise_;           // the scans' measured range noise
  double pending_noise_ = RangeNoiseEstimate::kNone;  // the last track()'s scan, until commit()
  double measured_noise_ = 0.0;        // noise_ with the last track()'s scan (m)
  double range_noise_;                 // what the filters assume this scan (m)
};

}  // namespace dynamic_gap
