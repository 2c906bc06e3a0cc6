/// @file perception.hpp
/// @brief The scan half of the pipeline: scan -> gaps -> simplified gaps -> association
///        -> per-point EKF -> ungaps, run once per laser scan.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "dynamic_gap/association.hpp"
#include "dynamic_gap/detection.hpp"
#include "dynamic_gap/ego_motion.hpp"
#include "dynamic_gap/estimation.hpp"
#include "dynamic_gap/scan.hpp"
#include "dynamic_gap/status.hpp"
#include "dynamic_gap/surface_tracking.hpp"
#include "dynamic_gap/ungap.hpp"

namespace dynamic_gap {

/// @brief Composition of the per-stage configs of the scan half.
struct PerceptionConfig {
  ScanConfig scan;
  DetectionConfig detection;
  UngapConfig ungap;
  AssociationConfig association;
  EstimationConfig estimation;
  EgoAccelerationConfig ego_acceleration;
  SurfaceTrackingConfig surfaces;
  /// Longest time between two scans over which tracks are carried (s); after a longer
  /// silence every point starts a new filter, since a constant-velocity guess that old is
  /// worth less than none.
  double max_scan_interval = 0.5;
  /// @brief Validates every stage's config; throws InvalidConfig naming the field.
  void validate() const;
};

/// @brief One scan with the ego motion and time it was taken at.
struct PerceptionInput {
  LaserScan scan;     ///< in the robot frame
  EgoMotion ego;      ///< odometry twist at the scan's time
  double time = 0.0;  ///< s, any epoch, strictly increasing
};

/// @brief What the scan half knows after one scan.
struct PerceptionOutput {
  Status status = Status::Ok;
  std::string reason;              ///< why status is not Ok, or a note (e.g. tracks reset)
  std::vector<Gap> raw_gaps;       ///< detected, before simplification (untracked)
  std::vector<Gap> gaps;           ///< simplified and tracked: the gaps planning uses
  std::vector<Ungap> ungaps;       ///< dynamic ungaps between adjacent gaps; see Ungap::receding
  Vec2 ego_acceleration = Vec2::Zero();  ///< a_e used by the filters (m/s^2)
  bool tracks_reset = false;       ///< every point started a new filter this scan
  bool full_circle = false;        ///< the scan covered 360 degrees
  std::optional<PolarScan> scan;   ///< the clean scan, when status is Ok (later stages use it)
  /// Per beam of `scan`, the motion of its surface (SurfaceTracker). A gap point whose
  /// surface moves takes the surface's estimate while that is more certain than its own
  /// track's (a young track: a person stepping out from behind an obstacle).
  std::vector<SurfaceMotion> surface_motion;
  std::vector<TrackedSurface> surfaces;  ///< the scan's tracked surfaces (diagnostics)
};

/// @brief Keeps the gap-point filters across scans. Single-threaded and deterministic;
///        never throws on bad input (reports a Status), only on bad configuration.
class GapPerception {
 public:
  explicit GapPerception(const PerceptionConfig& config = {});
  /// @brief Processes one scan. On a non-Ok status nothing is changed.
  PerceptionOutput update(const PerceptionInput& input);
  /// @brief update() into `out`, whose buffers (and the filters' own) are reused: no heap
  ///        allocation once they have held a scene's largest scan.
  void update(const LaserScan& scan, const EgoMotion& ego, double time, PerceptionOutput& out);
  /// @brief Forgets every track (e.g. after a relocalisation).
  void reset();
  const PerceptionConfig& config() const { return config_; }
  /// @brief Number of gap points currently tracked (a return ending two gaps counts once).
  std::size_t track_count() const { return tracks_.size(); }
  const SurfaceTracker& surface_tracker() const { return surfaces_; }
  /// @brief The range noise the gap-point filters assumed in the last update (m):
  ///        estimation.range_noise, or the scans' measured noise when that is larger.
  double range_noise() const { return range_noise_; }

 private:
  struct Track {
    long id;
    GapPointFilter filter;
  };
  /// The part of update() after the input checks: works on copies of the state and commits
  /// them only when every stage accepted its input (throws InvalidInput otherwise).
  /// `out.scan` holds the cleaned scan.
  void commit(const EgoMotion& ego, double time, double dt, PerceptionOutput& out);
  PerceptionConfig config_;
  EgoAccelerationEstimator acceleration_;
  SurfaceTracker surfaces_;
  bool has_previous_ = false;
  double previous_time_ = 0.0;
  EgoMotion previous_ego_;
  std::vector<Track> tracks_;  ///< one per distinct return of the previous scan's gap points
  long next_id_ = 0;
  double range_noise_;  ///< what the gap-point filters assumed in the last update (m)
  /// Per-scan buffers of commit(), kept so that a scan allocates nothing once warm.
  struct Scratch {
    std::vector<Track> tracks, next;                  ///< the tracks being updated, and their successors
    std::vector<Vec2> current, previous, compensated;  ///< measurements; predicted previous points
    std::vector<std::size_t> measurement_of;           ///< per gap point, its measurement
    std::vector<long> measurement_at_beam;             ///< per beam, its measurement or -1
    PointAssociation association;
    AssociationWorkspace association_workspace;
  };
  Scratch scratch_;
};

}  // namespace dynamic_gap
