// Dynamic scan propagation [paper: Dynamic Scan Propagation, Algorithm 3, eq. isSimilar].
// Scenes are ray-cast exactly (synthetic_scene.hpp); gap points are the edge beams of the
// obstacle runs, with hand-chosen gap-only velocities; expected values are derived below.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "config_testing.hpp"
#include "gap_factories.hpp"
#include "dynamic_gap/errors.hpp"
#include "dynamic_gap/scan.hpp"
#include "dynamic_gap/scan_propagation.hpp"
#include "synthetic_scene.hpp"

using namespace dynamic_gap;
using dynamic_gap::testing::Disc;
using dynamic_gap::testing::Scene;
using dynamic_gap::testing::Segment;

namespace {
constexpr double kDeg = kPi / 180.0;


/// The first and last beam of every run of obstacle beams, all with one velocity.
using dynamic_gap::testing::at_beam;
using dynamic_gap::testing::run_edges;

/// Compares L_k with the ray-cast of the disc moved by v t_k: every propagated point lies on
/// the moved disc (1 cm), ranges agree to 1 cm on beams both hit except at the two edge beams
/// of the true footprint, and the footprints agree to within one beam at each end. Beams the
/// disc vacated hold its old range (nothing is beside the disc: the space behind it is
/// unknown) and are left out of the footprint.
void expect_matches_moved_disc(const PropagatedScans& s, const Disc& disc, const Vec2& v, int n) {
  const PolarScan start(Scene{{disc}, {}}.full_scan(n));
  for (std::size_t k = 0; k < s.steps(); ++k) {
    const double t = s.time(k);
    const Disc moved{disc.center + v * t, disc.radius};
    const Scene truth{{moved}, {}};
    const PolarScan expected(truth.full_scan(n));
    long first_true = -1, last_true = -1, first_prop = -1, last_prop = -1;
    for (std::size_t b = 0; b < s.beams(); ++b) {
      const bool hit_true = !expected.is_free(b);
      if (s.background(k, b)) {
        EXPECT_FALSE(start.is_free(b)) << "k=" << k << " beam " << b;
        EXPECT_EQ(s.range(k, b), start.range(b)) << "k=" << k << " beam " << b;
        EXPECT_EQ(s.velocity(k, b), Vec2::Zero());
      }
      const bool hit_prop = s.occupied(k, b) && !s.background(k, b);
      if (hit_true) last_true = static_cast<long>(b), first_true = first_true < 0 ? static_cast<long>(b) : first_true;
      if (hit_prop) last_prop = static_cast<long>(b), first_prop = first_prop < 0 ? static_cast<long>(b) : first_prop;
      if (hit_prop) {
        EXPECT_NEAR((s.point(k, b) - moved.center).norm(), moved.radius, 0.01) << "k=" << k << " beam " << b;
      }
    }
    ASSERT_GE(first_true, 0);
    ASSERT_GE(first_prop, 0);
    // The disc never straddles the scan's start (bearing -pi) in these tests.
    EXPECT_LE(std::abs(first_prop - first_true), 1) << "k=" << k;
    EXPECT_LE(std::abs(last_prop - last_true), 1) << "k=" << k;
    for (long b = first_true + 1; b < last_true; ++b) {
      const auto u = static_cast<std::size_t>(b);
      ASSERT_TRUE(s.occupied(k, u) && !s.background(k, u)) << "hole at k=" << k << " beam " << b;
      EXPECT_NEAR(s.range(k, u), expected.range(u), 0.01) << "k=" << k << " beam " << b;
    }
  }
}
}  // namespace

TEST(ScanPropagationConfig, InvalidFieldsNameFieldAndValue) {
  EXPECT_NO_THROW(ScanPropagationConfig{}.validate());
  auto message = [](auto set) { return dynamic_gap::testing::validation_error_after<ScanPropagationConfig>(set); };
  EXPECT_EQ(message([](auto& c) { c.step = 0.0; }), "scan_propagation.step must be finite and > 0 (got 0)");
  EXPECT_EQ(message([](auto& c) { c.horizon = -1.0; }),
            "scan_propagation.horizon must be finite and >= 0 (got -1)");
  EXPECT_EQ(message([](auto& c) { c.min_speed = -0.1; }),
            "scan_propagation.min_speed must be finite and >= 0 (got -0.1)");
  EXPECT_EQ(message([](auto& c) { c.surface_jump = std::nan(""); }),
            "scan_propagation.surface_jump must be finite and >= 0 (got nan)");
  EXPECT_EQ(message([](auto& c) { c.moving_extent = -1.0; }),
            "scan_propagation.moving_extent must be finite and >= 0 (got -1)");
  EXPECT_EQ(message([](auto& c) { c.uncertainty_gain = -1.0; }),
            "scan_propagation.uncertainty_gain must be finite and >= 0 (got -1)");
  EXPECT_EQ(message([](auto& c) { c.converged_velocity_std = -0.1; }),
            "scan_propagation.converged_velocity_std must be finite and >= 0 (got -0.1)");
  EXPECT_EQ(message([](auto& c) { c.max_uncertainty_reach = std::nan(""); }),
            "scan_propagation.max_uncertainty_reach must be finite and >= 0 (got nan)");
}

TEST(ScanPropagation, TimesAreMultiplesOfTheStepUpToTheHorizon) {
  const PolarScan scan(Scene{{{{2.0, 0.0}, 0.3}}, {}}.full_scan(360));
  const PropagatedScans s = propagate_scan(scan, {}, ScanPropagationConfig{});
  ASSERT_EQ(s.steps(), 11u);  // 0, 0.5, ..., 5.0
  EXPECT_DOUBLE_EQ(s.time(10), 5.0);
  EXPECT_EQ(s.index_at(0.74), 1u);
  EXPECT_EQ(s.index_at(0.76), 2u);
  EXPECT_EQ(s.index_at(-1.0), 0u);
  EXPECT_EQ(s.index_at(99.0), 10u);
}

TEST(ScanPropagation, NeighboursAreNearestAtOrBelowAndAboveWithWrap) {
  // 360 beams of 1 degree from -pi; a wall of returns everywhere at 2 m.
  const PolarScan scan(Scene{{{{0.0, 0.0}, 2.0}}, {}}.full_scan(360));
  const Vec2 v(0.0, 0.5);
  // Gap points at beams 100 and 200 (given out of order).
  const std::vector<GapPoint> pts{at_beam(scan, 200, v), at_beam(scan, 100, v)};
  const auto d = assign_scan_dynamics(scan, pts, ScanPropagationConfig{});
  // Beam 100 is at the point's bearing: it is its own right neighbour (bearing <=).
  EXPECT_EQ(d[100].right_neighbour, 1);
  EXPECT_EQ(d[100].left_neighbour, 0);
  EXPECT_EQ(d[150].right_neighbour, 1);
  EXPECT_EQ(d[150].left_neighbour, 0);
  EXPECT_EQ(d[199].left_neighbour, 0);
  // Beyond the last point the neighbours wrap round the full circle.
  EXPECT_EQ(d[250].right_neighbour, 0);
  EXPECT_EQ(d[250].left_neighbour, 1);
  EXPECT_EQ(d[10].right_neighbour, 0);
  EXPECT_EQ(d[10].left_neighbour, 1);
  for (const auto& b : d) {
    EXPECT_TRUE(b.dynamic);
    EXPECT_DOUBLE_EQ(b.velocity.y(), 0.5);
  }
  // Beam 180 is at bearing 0, point (2, 0): r-dot = p.v/|p| = 0, beta-dot = p x v/|p|^2 = 1/4.
  EXPECT_NEAR(d[180].range_rate, 0.0, 1e-12);
  EXPECT_NEAR(d[180].bearing_rate, 0.25, 1e-12);
  // Beam 90 is at bearing -90 deg, point (0, -2): r-dot = -0.5, beta-dot = 0.
  EXPECT_NEAR(d[90].range_rate, -0.5, 1e-12);
  EXPECT_NEAR(d[90].bearing_rate, 0.0, 1e-12);
}

TEST(ScanPropagation, AreSimilarNeedsBothFastAndSameDirection) {
  const PolarScan scan(Scene{{{{0.0, 0.0}, 2.0}}, {}}.full_scan(360));
  const ScanPropagationConfig c;  // v_min 0.1
  auto dyn_150 = [&](Vec2 v_right, Vec2 v_left) {
    const std::vector<GapPoint> pts{at_beam(scan, 100, v_right), at_beam(scan, 200, v_left)};
    return assign_scan_dynamics(scan, pts, c)[150];
  };
  EXPECT_TRUE(dyn_150({0.3, 0.0}, {0.1, 0.0}).dynamic);     // both >= v_min, dot > 0
  EXPECT_NEAR(dyn_150({0.3, 0.0}, {0.1, 0.0}).velocity.x(), 0.2, 1e-12);  // the mean
  EXPECT_FALSE(dyn_150({0.3, 0.0}, {0.09, 0.0}).dynamic);   // one below v_min
  EXPECT_FALSE(dyn_150({0.3, 0.0}, {-0.3, 0.0}).dynamic);   // opposite
  EXPECT_FALSE(dyn_150({0.3, 0.0}, {0.0, 0.3}).dynamic);    // perpendicular: dot = 0
  EXPECT_DOUBLE_EQ(dyn_150({0.3, 0.0}, {0.0, 0.3}).velocity.norm(), 0.0);
}

TEST(ScanPropagation, GapPointBeamTakesItsOwnModel) {
  // Two obstacles at 2 m: beams 100..110 moving (0.3, 0), beams 150..160 moving (-0.3, 0);
  // gap points at their edges. Beam 110 (left edge of the first) lies between its own point
  // and beam 150's point, which are not similar: as written, Algorithm 3 would leave it
  // static; it takes its own point's model instead. Beams 120..140 are free.
  std::vector<double> r(360, std::numeric_limits<double>::infinity());
  for (int i = 100; i <= 110; ++i) r[static_cast<std::size_t>(i)] = 2.0;
  for (int i = 150; i <= 160; ++i) r[static_cast<std::size_t>(i)] = 2.0;
  const PolarScan scan(LaserScan{-kPi, kDeg, 0.05, 5.0, r});
  const Vec2 a(0.3, 0.0), b(-0.3, 0.0);
  const auto d = assign_scan_dynamics(
      scan, {at_beam(scan, 100, a), at_beam(scan, 110, a), at_beam(scan, 150, b), at_beam(scan, 160, b)}, {});
  for (int i = 100; i <= 110; ++i) {
    EXPECT_TRUE(d[static_cast<std::size_t>(i)].dynamic) << i;
    EXPECT_EQ(d[static_cast<std::size_t>(i)].velocity, a) << i;
  }
  for (int i = 150; i <= 160; ++i) EXPECT_EQ(d[static_cast<std::size_t>(i)].velocity, b) << i;
  EXPECT_FALSE(d[130].dynamic);  // free beam
  // A gap point slower than v_min makes its beam static.
  const auto slow = assign_scan_dynamics(
      scan, {at_beam(scan, 100, a), at_beam(scan, 110, {0.05, 0.0}), at_beam(scan, 150, b)}, {});
  EXPECT_FALSE(slow[110].dynamic);
  // Between 100 and 110 (0.05 m/s < v_min, not similar) each beam takes the nearer point
  // along the surface; 105 is as far from both, and a tie goes to the slower.
  EXPECT_TRUE(slow[104].dynamic);
  EXPECT_FALSE(slow[105].dynamic);
  EXPECT_FALSE(slow[106].dynamic);
}

TEST(ScanPropagation, PartialScanBeamsOutsideTheGapPointsAreStatic) {
  // 181 beams of 1 degree from -90 deg; returns everywhere at 2 m.
  const PolarScan scan(Scene{{{{0.0, 0.0}, 2.0}}, {}}.scan(181, -kPi / 2, kDeg));
  ASSERT_FALSE(scan.full_circle());
  const Vec2 v(0.4, 0.0);
  // Beyond the first and last point one moving point alone carries its velocity along the
  // surface only up to moving_extent (1 m): beams 10 and 150 are 40 and 30 beams (1.40 m,
  // 1.05 m of arc at 2 m) from it.
  const auto d = assign_scan_dynamics(scan, {at_beam(scan, 50, v), at_beam(scan, 120, v)}, {});
  EXPECT_TRUE(d[25].dynamic);    // 0.87 m from beam 50
  EXPECT_FALSE(d[10].dynamic);   // no right neighbour
  EXPECT_EQ(d[10].right_neighbour, -1);
  EXPECT_TRUE(d[80].dynamic);
  EXPECT_FALSE(d[150].dynamic);  // no left neighbour
  EXPECT_EQ(d[150].left_neighbour, -1);
}

TEST(ScanPropagation, PointsLeavingAPartialFieldOfViewAreDropped) {
  // 181 beams of 1 degree from -90 deg; returns at 2 m in beams 170..175 (80..85 deg),
  // moving (-0.4, 0): after 1 s, (2cos80 - 0.4, 2sin80) = (-0.0527, 1.9696) is at 91.5 deg,
  // outside the field of view; nothing may wrap round to the other edge.
  std::vector<double> r(181, std::numeric_limits<double>::infinity());
  for (int i = 170; i <= 175; ++i) r[static_cast<std::size_t>(i)] = 2.0;
  const PolarScan scan(LaserScan{-kPi / 2, kDeg, 0.05, 5.0, r});
  const Vec2 v(-0.4, 0.0);
  ScanPropagationConfig c;
  c.step = 1.0;
  c.horizon = 2.0;
  const PropagatedScans s = propagate_scan(scan, {at_beam(scan, 170, v), at_beam(scan, 175, v)}, c);
  EXPECT_EQ(s.dynamic_beams(), 6u);
  // The vacated beams hold the old range (free beside them: behind is unknown), as static
  // background; no other beam is occupied.
  for (std::size_t k = 1; k < s.steps(); ++k) {
    for (std::size_t b = 0; b < s.beams(); ++b) {
      const bool vacated = b >= 170 && b <= 175;
      EXPECT_EQ(s.occupied(k, b), vacated) << k << " " << b;
      EXPECT_EQ(s.background(k, b), vacated) << k << " " << b;
      if (vacated) EXPECT_EQ(s.range(k, b), 2.0);
    }
  }
}

TEST(ScanPropagation, StaticScanIsIdenticalAtEveryStep) {
  const Scene scene{{{{2.0, 0.5}, 0.3}, {{-1.0, -2.0}, 0.4}},
                    {{{-3.0, 2.0}, {3.0, 2.0}}, {{3.0, -3.0}, {3.0, 2.0}}}};
  const PolarScan scan(scene.full_scan(512));
  // Static gap points, plus two creeping below v_min (estimation noise): no beam moves.
  auto pts = run_edges(scan, Vec2::Zero());
  pts.push_back(at_beam(scan, 300, {0.09, 0.0}));
  pts.push_back(at_beam(scan, 310, {0.0, 0.09}));
  const PropagatedScans s = propagate_scan(scan, pts, ScanPropagationConfig{});
  EXPECT_EQ(s.dynamic_beams(), 0u);
  for (std::size_t k = 0; k < s.steps(); ++k) {
    for (std::size_t b = 0; b < scan.size(); ++b) {
      ASSERT_EQ(s.range(k, b), scan.range(b)) << "k=" << k << " beam " << b;
      ASSERT_EQ(s.occupied(k, b), !scan.is_free(b));
    }
  }
}

TEST(ScanPropagation, FirstScanIsTheInputScan) {
  const PolarScan scan(Scene{{{{2.0, 0.0}, 0.3}}, {}}.full_scan(512));
  const PropagatedScans s = propagate_scan(scan, run_edges(scan, {0.3, 0.2}), {});
  EXPECT_GT(s.dynamic_beams(), 0u);
  for (std::size_t b = 0; b < scan.size(); ++b) EXPECT_EQ(s.range(0, b), scan.range(b));
}

TEST(ScanPropagation, TangentialPointLandsInTheBeamOfItsNewBearing) {
  // 360 beams of 1 degree from -pi: beam i is at (i - 180) degrees. Three returns at 2 m in
  // beams 180..182 (0, 1, 2 degrees), moving with v = (0, 0.35) m/s; step 1 s.
  std::vector<double> r(360, std::numeric_limits<double>::infinity());
  r[180] = r[181] = r[182] = 2.0;
  const PolarScan scan(LaserScan{-kPi, kDeg, 0.05, 5.0, r});
  const Vec2 v(0.0, 0.35);
  ScanPropagationConfig c;
  c.step = 1.0;
  c.horizon = 1.0;
  const PropagatedScans s = propagate_scan(scan, {at_beam(scan, 180, v), at_beam(scan, 182, v)}, c);
  ASSERT_EQ(s.steps(), 2u);
  // The points move to
  //   A = (2, 0) + (0, 0.35):                    bearing 9.926 deg (beam 190), 2.030394 m
  //   B = (2cos1, 2sin1) + (0, 0.35) = (1.999695, 0.384905): 10.895 deg (191), 2.036402 m
  //   C = (2cos2, 2sin2) + (0, 0.35) = (1.998782, 0.419799): 11.861 deg (192), 2.042391 m
  // The three beams are one surface, so beams read on their axis: the 10 deg ray crosses
  // segment AB at 2.030830 m, the 11 deg ray crosses BC at 2.037022 m; no segment crosses
  // the 12 deg axis, so beam 192 holds C itself.
  EXPECT_NEAR(s.range(1, 190), 2.030830, 1e-6);
  EXPECT_NEAR(s.range(1, 191), 2.037022, 1e-6);
  EXPECT_NEAR(s.range(1, 192), 2.042391, 1e-6);
  EXPECT_EQ(s.source(1, 190), 180);
  EXPECT_EQ(s.source(1, 191), 181);
  EXPECT_EQ(s.source(1, 192), 182);
  // The old beams hold the background: free beside the run, so unknown behind it, taken as
  // an obstacle where the points were (static, not a copy of the moving point).
  for (std::size_t b : {180u, 181u, 182u}) {
    EXPECT_TRUE(s.background(1, b)) << b;
    EXPECT_EQ(s.range(1, b), 2.0) << b;
    EXPECT_EQ(s.velocity(1, b), Vec2::Zero()) << b;
  }
  for (std::size_t b : {189u, 193u}) {
    EXPECT_FALSE(s.occupied(1, b)) << b;
    EXPECT_EQ(s.range(1, b), 5.0) << b;
  }
}

TEST(ScanPropagation, NearestPointWinsWhenTwoLandInOneBeam) {
  // A static return at 3 m in beam 190 and a moving one at 2 m (isolated: read as the point
  // itself) that lands in beam 190 at t = 1 (A above, 2.030394 m): the nearer wins; the
  // static one is hidden behind it, as a ray-cast would show.
  std::vector<double> r(360, std::numeric_limits<double>::infinity());
  r[180] = 2.0;
  r[190] = 3.0;
  // Gap points: beam 180 and the free beam 185 move alike, so beam 180 is dynamic (its
  // neighbours are 180 itself, bearing <=, and 185); beam 190 is its own static neighbour.
  ScanConfig keep;  // the two returns are single beams in free space: keep them
  keep.isolated_jump = 0.0;
  const PolarScan scan(LaserScan{-kPi, kDeg, 0.05, 5.0, r}, keep);
  const Vec2 v(0.0, 0.35);
  ScanPropagationConfig c;
  c.step = 1.0;
  c.horizon = 1.0;
  const PropagatedScans s = propagate_scan(
      scan, {at_beam(scan, 180, v), at_beam(scan, 185, v), at_beam(scan, 190, Vec2::Zero())}, c);
  EXPECT_NEAR(s.range(1, 190), 2.030394, 1e-6);
  EXPECT_EQ(s.source(1, 190), 180);
  // Without the moving point in front, the static return is still there at t = 1.
  const PropagatedScans still = propagate_scan(scan, {at_beam(scan, 190, Vec2::Zero())}, c);
  EXPECT_EQ(still.range(1, 190), 3.0);
}

TEST(ScanPropagation, DiscMovingTowardTheRobotMatchesRayCast) {
  // From 3 m to 1.5 m over 5 s: the disc's angular size doubles, so its points spread over
  // twice as many beams and the surface rule must fill the beams between them.
  const Disc disc{{3.0, 0.4}, 0.3};
  const Vec2 v(-0.3, -0.04);
  const int n = 512;
  const PolarScan scan(Scene{{disc}, {}}.full_scan(n));
  const PropagatedScans s = propagate_scan(scan, run_edges(scan, v), {});
  expect_matches_moved_disc(s, disc, v, n);
}

TEST(ScanPropagation, DiscMovingAwayMatchesRayCast) {
  const Disc disc{{1.5, -0.5}, 0.3};
  const Vec2 v(0.4, -0.1);
  const int n = 512;
  const PolarScan scan(Scene{{disc}, {}}.full_scan(n));
  const PropagatedScans s = propagate_scan(scan, run_edges(scan, v), {});
  expect_matches_moved_disc(s, disc, v, n);
}

TEST(ScanPropagation, DiscMovingTangentiallyMatchesRayCast) {
  // Bearing changes by atan(0.5/3) = 9.5 degrees (about 13 beams); the disc is seen from a
  // slightly different side at the end, which stays within a beam at this speed.
  const Disc disc{{3.0, 0.0}, 0.3};
  const Vec2 v(0.0, 0.1);
  const int n = 512;
  const PolarScan scan(Scene{{disc}, {}}.full_scan(n));
  const PropagatedScans s = propagate_scan(scan, run_edges(scan, v), {});
  expect_matches_moved_disc(s, disc, v, n);
  // The footprint centre moved from beam 256 to the beam of bearing 9.46 deg.
  const long expected_centre = scan.beam_at(std::atan2(0.5, 3.0));
  EXPECT_TRUE(s.occupied(10, static_cast<std::size_t>(expected_centre)));
  EXPECT_TRUE(s.background(10, 256));  // vacated: the disc's old range (nothing beside it)
  EXPECT_EQ(s.range(10, 256), scan.range(256));
}

TEST(ScanPropagation, MovingDiscInFrontOfStaticWall) {
  // The wall keeps its beams where the disc has left (its edges are static gap points, so
  // the wall beams outside the disc are static); behind the disc the wall was never seen: the
  // vacated beams take the wall beside the disc's silhouette (a straight segment between
  // the two wall beams beside it, exact here).
  const Disc disc{{2.0, 0.0}, 0.3};
  const Vec2 v(0.0, 0.3);
  const Scene scene{{disc}, {{{4.0, -4.0}, {4.0, 4.0}}}};
  const PolarScan scan(scene.full_scan(512));
  // Gap points: the disc's two edge beams (moving) and the wall beams next to them (static).
  std::vector<GapPoint> pts;
  for (std::size_t i = 1; i + 1 < scan.size(); ++i) {
    const bool disc_i = scan.range(i) < 2.5;
    if (disc_i && scan.range(i - 1) > 2.5) {
      pts.push_back(at_beam(scan, i - 1, Vec2::Zero()));
      pts.push_back(at_beam(scan, i, v));
    }
    if (disc_i && scan.range(i + 1) > 2.5) {
      pts.push_back(at_beam(scan, i, v));
      pts.push_back(at_beam(scan, i + 1, Vec2::Zero()));
    }
  }
  ASSERT_EQ(pts.size(), 4u);
  const PropagatedScans s = propagate_scan(scan, pts, {});
  const long centre0 = scan.beam_at(0.0);
  const std::size_t k = s.steps() - 1;  // t = 5 s: disc centre at (2, 1.5)
  // Beam at bearing 0 was on the disc: now it holds the wall, 4 m away.
  EXPECT_TRUE(s.background(k, static_cast<std::size_t>(centre0)));
  EXPECT_NEAR(s.range(k, static_cast<std::size_t>(centre0)), 4.0, 1e-9);
  // A wall beam far from the disc is unchanged.
  const long wall = scan.beam_at(-0.8);
  EXPECT_EQ(s.range(k, static_cast<std::size_t>(wall)), scan.range(static_cast<std::size_t>(wall)));
  // The disc is now at bearing atan2(1.5, 2) = 0.6435 rad, range 2.5 - 0.3 = 2.2 m.
  const long now = scan.beam_at(std::atan2(1.5, 2.0));
  EXPECT_NEAR(s.range(k, static_cast<std::size_t>(now)), 2.2, 0.01);
}

TEST(ScanPropagation, TimingOf512BeamsOver5Seconds) {
  // Not a timed assertion: prints a number for the record (see DESIGN.md, benchmarks).
  const Scene scene{{{{2.0, 0.5}, 0.3}, {{-1.0, -2.0}, 0.3}, {{1.0, -1.5}, 0.25}},
                    {{{-4.0, 3.0}, {4.0, 3.0}}, {{4.0, -3.0}, {4.0, 3.0}}}};
  const PolarScan scan(scene.full_scan(512));
  const auto pts = run_edges(scan, {0.3, -0.2});
  ScanPropagationConfig c;
  c.step = 0.5;
  c.horizon = 5.0;
  const int reps = 200;
  const auto t0 = std::chrono::steady_clock::now();
  std::size_t sink = 0;
  for (int i = 0; i < reps; ++i) sink += propagate_scan(scan, pts, c).dynamic_beams();
  const auto t1 = std::chrono::steady_clock::now();
  const double us = std::chrono::duration<double, std::micro>(t1 - t0).count() / reps;
  std::printf("[ timing ] propagate_scan: 512 beams, %zu gap points, 11 scans: %.1f us\n",
              pts.size(), us);
  EXPECT_GT(sink, 0u);
}
