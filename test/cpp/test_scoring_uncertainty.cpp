// Scoring against what an unconverged track could reach [issue 11, item 4].
//
// A new track starts at zero world velocity with sigma_v = estimation.initial_velocity_std
// (1 m/s): a person stepping out from behind an obstacle is first seen as a static surface
// whose velocity is unknown. Scored as certainly static, a trajectory passing 0.55 m from it
// a second later is safe, though a person starting from rest covers 0.25 m in that second
// at a quarter of walking speed.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "gap_factories.hpp"
#include "dynamic_gap/scan.hpp"
#include "dynamic_gap/scan_propagation.hpp"
#include "dynamic_gap/scoring.hpp"
#include "synthetic_scene.hpp"

using namespace dynamic_gap;
using dynamic_gap::testing::Scene;
using dynamic_gap::testing::Segment;

namespace {

/// The edge points of every obstacle run, static, with posterior sigma_v on both axes.
std::vector<GapPoint> tracked_edges(const PolarScan& scan, double velocity_std) {
  std::vector<GapPoint> pts = dynamic_gap::testing::run_edges(scan, Vec2::Zero());
  for (GapPoint& p : pts) p.velocity_std = Vec2(velocity_std, velocity_std);
  return pts;
}

/// Poses every 0.5 s along y = -0.2 m at 1 m/s from the robot: at t = 2 s the pose (2, -0.2)
/// is 0.8 m from the centre of a person at (2, 0.6), 0.55 m from its surface.
Trajectory passing_below() {
  Trajectory t;
  for (int k = 0; k <= 8; ++k) {
    const double time = 0.5 * k;
    t.points.push_back({time, Vec2(time, -0.2), 0.0, Vec2(1.0, 0.0)});
  }
  return t;
}

}  // namespace

TEST(ScoringUncertainty, UnconvergedTrackIsScoredByWhatItCouldReach) {
  const PolarScan scan(Scene{{{{2.0, 0.6}, 0.25}}, {}}.full_scan(512));
  const Vec2 pose(2.0, -0.2);
  const PropagatedScans fresh = propagate_scan(scan, tracked_edges(scan, 1.0), {});
  const PropagatedScans converged = propagate_scan(scan, tracked_edges(scan, 0.05), {});
  // At t = 0 both are the scan: 0.55 m from the person's surface (beam spacing 1 cm there).
  EXPECT_NEAR(scan_distance(fresh, 0, pose, 1.0), 0.55, 0.01);
  EXPECT_NEAR(scan_distance(converged, 0, pose, 1.0), 0.55, 0.01);
  // At t = 1 s the converged (static) person is still 0.55 m away; the new track could be
  // within r_infl = 0.3 m of the pose (it needs 0.25 m/s, a quarter of sigma_v).
  const std::size_t k1 = fresh.index_at(1.0);
  EXPECT_NEAR(scan_distance(converged, k1, pose, 1.0), 0.55, 0.01);
  EXPECT_LT(scan_distance(fresh, k1, pose, 1.0), 0.3);
  // The trajectory passing it at 1 m/s: safe against the converged track, not against the
  // new one.
  TrajectoryScorer scorer;
  scorer.prepare(converged, Vec2(4.0, -0.2));
  EXPECT_TRUE(scorer.score(passing_below()).safe());
  scorer.prepare(fresh, Vec2(4.0, -0.2));
  const TrajectoryCost cost = scorer.score(passing_below());
  EXPECT_FALSE(cost.safe());
  EXPECT_GE(cost.first_collision, 1);
}

TEST(ScoringUncertainty, ConvergedStaticWallDoesNotGrow) {
  // A wall 1 m ahead, 1.2 m long (its middle within scan_propagation.moving_extent of its
  // ends), tracked at its ends with the default filter's converged sigma_v: the
  // EKF with estimation.process_noise 0.1 and 3 cm measurement noise at 25 Hz settles at
  // sigma_v = 0.13-0.16 m/s (a Riccati iteration of its per-axis model). A pose 0.4 m from it
  // stays 0.4 m from it at every t_k: converged walls must not bloat and close corridors.
  const std::vector<Segment> walls{{{1.0, -0.6}, {1.0, 0.6}}};
  const PolarScan scan(Scene{{}, walls}.full_scan(1440));
  const PropagatedScans s = propagate_scan(scan, tracked_edges(scan, 0.16), {});
  const Vec2 pose(0.6, 0.0);
  for (std::size_t k = 0; k < s.steps(); ++k) {
    EXPECT_NEAR(scan_distance(s, k, pose, 1.0), 0.4, 1e-9) << "t = " << s.time(k);
  }
}

TEST(ScoringUncertainty, ReachGrowsWithTimeUpToItsBoundAndTurnsOff) {
  // sigma_v = 1 m/s: reach(t) = min(0.5, 1 * (1 - 0.2) t) = 0.4 m at 0.5 s, 0.5 m from
  // 0.625 s on. The pose is 0.55 m from the person's surface at t = 0 (d0, measured).
  const PolarScan scan(Scene{{{{2.0, 0.6}, 0.25}}, {}}.full_scan(512));
  const Vec2 pose(2.0, -0.2);
  const ScanPropagationConfig c;
  const PropagatedScans s = propagate_scan(scan, tracked_edges(scan, 1.0), c);
  const double d0 = scan_distance(s, 0, pose, 1.0);
  EXPECT_NEAR(scan_distance(s, 1, pose, 1.0), d0 - 0.4, 1e-9);
  for (std::size_t k = 2; k < s.steps(); ++k) {
    EXPECT_NEAR(scan_distance(s, k, pose, 1.0), d0 - c.max_uncertainty_reach, 1e-9) << k;
    EXPECT_DOUBLE_EQ(s.max_reach(k), c.max_uncertainty_reach);
  }
  ScanPropagationConfig off = c;
  off.uncertainty_gain = 0.0;
  const PropagatedScans certain = propagate_scan(scan, tracked_edges(scan, 1.0), off);
  for (std::size_t k = 0; k < certain.steps(); ++k) {
    EXPECT_EQ(scan_distance(certain, k, pose, 1.0), d0) << k;
  }
}
