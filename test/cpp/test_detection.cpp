// Gap detection and simplification [paper: Gap Detection, Gap Simplification].
// Every expected value is derived in the test from the scan or scene geometry.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <random>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include <Eigen/Dense>

#include "dynamic_gap/detection.hpp"
#include "dynamic_gap/errors.hpp"
#include "dynamic_gap/scan.hpp"
#include "synthetic_scene.hpp"

using namespace dynamic_gap;
using dynamic_gap::testing::Disc;
using dynamic_gap::testing::Scene;
using dynamic_gap::testing::Segment;

namespace {
/// Keeps single-beam returns: several tests below use one beam as a thin obstacle, which the
/// default scan config takes for a spurious return (scan.isolated_jump).
ScanConfig keep_every_return() {
  ScanConfig c;
  c.isolated_jump = 0.0;
  return c;
}

const double kInf = std::numeric_limits<double>::infinity();

LaserScan make(std::vector<double> ranges, double angle_min, double inc, double range_max = 5.0) {
  LaserScan s;
  s.angle_min = angle_min;
  s.angle_increment = inc;
  s.range_min = 0.05;
  s.range_max = range_max;
  s.ranges = std::move(ranges);
  return s;
}

/// A 360 degree scan starting at -pi.
LaserScan full(std::vector<double> ranges) {
  const double inc = kTwoPi / static_cast<double>(ranges.size());
  return make(std::move(ranges), -kPi, inc);
}

/// Distance between polar points (r1, 0) and (r2, dtheta): law of cosines.
double chord(double r1, double r2, double dtheta) {
  return std::sqrt(r1 * r1 + r2 * r2 - 2.0 * r1 * r2 * std::cos(dtheta));
}

/// (kind, right beam, left beam): what identifies a gap of one scan.
using Key = std::tuple<int, std::size_t, std::size_t>;
Key key(const Gap& g) { return {static_cast<int>(g.kind), g.right().beam, g.left().beam}; }
Key radial(std::size_t r, std::size_t l) { return {static_cast<int>(GapKind::Radial), r, l}; }
Key swept(std::size_t r, std::size_t l) { return {static_cast<int>(GapKind::Swept), r, l}; }
std::vector<Key> keys(const std::vector<Gap>& gaps) {
  std::vector<Key> k;
  for (const Gap& g : gaps) k.push_back(key(g));
  return k;
}
std::set<Key> key_set(const std::vector<Gap>& gaps) {
  const auto k = keys(gaps);
  return {k.begin(), k.end()};
}

/// Number of beam increments counter-clockwise from the right to the left beam of a gap.
std::size_t span_beams(const Gap& g, std::size_t n, bool full_circle) {
  if (!full_circle) return g.left().beam - g.right().beam;
  const std::size_t d = (g.left().beam + n - g.right().beam) % n;
  return d == 0 ? n : d;  // one return on a full circle: the gap goes all the way round
}

/// Gaps are counter-clockwise and do not overlap: walking from the first gap's right beam,
/// right_0 <= left_0 <= right_1 <= ... <= left_last, all within one turn (or the beam range).
::testing::AssertionResult ccw_and_disjoint(const PolarScan& scan, const std::vector<Gap>& gaps) {
  const std::size_t n = scan.size();
  const bool fullc = scan.full_circle();
  if (gaps.empty()) return ::testing::AssertionSuccess();
  const std::size_t origin = fullc ? gaps.front().right().beam : 0;
  std::size_t cursor = 0;
  for (std::size_t k = 0; k < gaps.size(); ++k) {
    const std::size_t r = (gaps[k].right().beam + n - origin) % n;
    const std::size_t l = r + span_beams(gaps[k], n, fullc);
    if (!fullc && gaps[k].left().beam < gaps[k].right().beam)
      return ::testing::AssertionFailure() << "gap " << k << " is clockwise";
    if (r < cursor) return ::testing::AssertionFailure() << "gap " << k << " overlaps the previous";
    if (l > (fullc ? n : n - 1)) return ::testing::AssertionFailure() << "gap " << k << " overruns";
    cursor = l;
  }
  return ::testing::AssertionSuccess();
}

/// Where the ray of beam i meets the segment a-b: solve t*u = a + s*(b-a) for (t, s).
/// Free when the beam's range is beyond t (or the ray does not meet the segment's interior).
bool beam_beyond_segment(const PolarScan& scan, std::size_t i, const Vec2& a, const Vec2& b) {
  const Vec2 u(std::cos(scan.bearing(i)), std::sin(scan.bearing(i)));
  Eigen::Matrix2d m;
  m.col(0) = u;
  m.col(1) = a - b;
  const Eigen::Vector2d ts = m.fullPivLu().solve(a);
  if (ts(0) <= 0.0 || ts(1) <= 0.0 || ts(1) >= 1.0) return false;
  return scan.range(i) > ts(0);
}

void expect_point_is_beam(const PolarScan& scan, const GapPoint& p) {
  ASSERT_LT(p.beam, scan.size());
  EXPECT_DOUBLE_EQ(p.range, scan.range(p.beam));
  EXPECT_DOUBLE_EQ(p.bearing, scan.bearing(p.beam));
  EXPECT_NEAR((p.position - scan.point(p.beam)).norm(), 0.0, 1e-12);
}

std::string invalid_config_message(const DetectionConfig& c) {
  try {
    c.validate();
  } catch (const InvalidConfig& e) {
    return e.what();
  }
  return "no throw";
}
}  // namespace

// ---------------------------------------------------------------------------------------
// Configuration

TEST(DetectionConfig, DefaultsAreValid) { EXPECT_NO_THROW(DetectionConfig{}.validate()); }

TEST(DetectionConfig, InvalidValuesNameFieldAndValue) {
  DetectionConfig c;
  c.min_gap_width = -1.0;
  EXPECT_EQ(invalid_config_message(c), "detection.min_gap_width must be finite and > 0 (got -1)");
  c.min_gap_width = 0.0;
  EXPECT_EQ(invalid_config_message(c), "detection.min_gap_width must be finite and > 0 (got 0)");
  c.min_gap_width = kInf;
  EXPECT_EQ(invalid_config_message(c), "detection.min_gap_width must be finite and > 0 (got inf)");
  c.min_gap_width = std::nan("");
  EXPECT_EQ(invalid_config_message(c), "detection.min_gap_width must be finite and > 0 (got nan)");
  c = DetectionConfig{};
  c.keep_swept_span = 0.0;
  EXPECT_EQ(invalid_config_message(c), "detection.keep_swept_span must be in (0, 2*pi] (got 0)");
  c.keep_swept_span = 7.0;
  EXPECT_EQ(invalid_config_message(c), "detection.keep_swept_span must be in (0, 2*pi] (got 7)");
  c.keep_swept_span = std::nan("");
  EXPECT_EQ(invalid_config_message(c), "detection.keep_swept_span must be in (0, 2*pi] (got nan)");
  c.keep_swept_span = kTwoPi;  // the closed end of the interval
  EXPECT_NO_THROW(c.validate());
}

TEST(DetectionConfig, DetectAndSimplifyRejectInvalidConfig) {
  const PolarScan scan(make({1, 1, 3, 3}, -0.2, 0.1));
  DetectionConfig c;
  c.min_gap_width = -1.0;
  EXPECT_THROW(detect_gaps(scan, c), InvalidConfig);
  EXPECT_THROW(simplify_gaps(scan, {}, c), InvalidConfig);
}

// ---------------------------------------------------------------------------------------
// Radial gaps

TEST(RadialGap, RangeJumpBetweenConsecutiveReturns) {
  // Beams 0-2 at 1 m, 3-6 at 3 m: one discontinuity between beams 2 and 3.
  const double inc = 0.1, amin = -0.5;
  const PolarScan scan(make({1, 1, 1, 3, 3, 3, 3}, amin, inc));
  const auto gaps = detect_gaps(scan, {});
  ASSERT_EQ(gaps.size(), 1u);
  const Gap& g = gaps[0];
  EXPECT_EQ(g.kind, GapKind::Radial);
  EXPECT_EQ(g.right().beam, 2u);
  EXPECT_EQ(g.left().beam, 3u);
  EXPECT_DOUBLE_EQ(g.right().range, 1.0);
  EXPECT_DOUBLE_EQ(g.left().range, 3.0);
  EXPECT_NEAR(g.right().bearing, amin + 2 * inc, 1e-12);
  EXPECT_NEAR(g.left().bearing, amin + 3 * inc, 1e-12);
  EXPECT_NEAR(g.left().position.x(), 3.0 * std::cos(amin + 3 * inc), 1e-12);
  EXPECT_NEAR(g.left().position.y(), 3.0 * std::sin(amin + 3 * inc), 1e-12);
  EXPECT_NEAR(g.width(), chord(1.0, 3.0, inc), 1e-12);
  EXPECT_EQ(g.near_side(), Side::Right);
  EXPECT_FALSE(g.right().fov_edge);
  EXPECT_FALSE(g.left().fov_edge);
}

TEST(RadialGap, FarToNearJumpHasItsNearSideLeft) {
  const PolarScan scan(make({3, 3, 1, 1}, 0.0, 0.1));
  const auto gaps = detect_gaps(scan, {});
  ASSERT_EQ(keys(gaps), (std::vector<Key>{radial(1, 2)}));
  EXPECT_EQ(gaps[0].near_side(), Side::Left);
}

TEST(RadialGap, MinGapWidthIsTheRangeJump) {
  // Jump 1.0 m -> 1.5 m between beams 1 and 2: a range discontinuity of 0.5 m (the points
  // themselves are chord(1, 1.5, 0.1), about 0.51 m, apart; that is not the criterion).
  const double inc = 0.1;
  const PolarScan scan(make({1, 1, 1.5, 1.5}, 0.0, inc));
  DetectionConfig c;
  c.min_gap_width = 0.5 - 1e-6;
  EXPECT_EQ(keys(detect_gaps(scan, c)), (std::vector<Key>{radial(1, 2)}));
  c.min_gap_width = 0.5 + 1e-6;
  EXPECT_TRUE(detect_gaps(scan, c).empty());
  EXPECT_TRUE(detect_gaps(scan, {}).empty());  // the default 0.6 m needs more
}

TEST(RadialGap, CoarseScanOfAPlainWallMakesNoGap) {
  // A wall x = 4 seen at 9 degree increments: consecutive points are about 0.63 m apart
  // (more than min_gap_width 0.6) but the range changes by centimetres near the normal.
  const double inc = 9.0 * kPi / 180.0;
  Scene scene;
  scene.segments.push_back({{4.0, -10.0}, {4.0, 10.0}});
  const PolarScan scan(scene.scan(5, -2.0 * inc, inc, 10.0));
  ASSERT_GT((scan.point(2) - scan.point(1)).norm(), 0.6);
  EXPECT_TRUE(detect_gaps(scan, {}).empty());
}

TEST(RadialGap, DiscInFrontOfAWallFromTangentAngles) {
  // A wall x = 4 and a disc of radius r at distance d, bearing phi. The disc's edges are at
  // bearings phi -/+ asin(r/d); the radial gaps lie between the last wall beam and the first
  // disc beam (right edge) and the last disc beam and the first wall beam (left edge).
  const double d = 2.0, r = 0.4, phi = 0.2035, amin = -1.0, inc = 0.01;
  const int n = 201;
  Scene scene;
  scene.segments.push_back({{4.0, -10.0}, {4.0, 10.0}});
  scene.discs.push_back({polar_point(d, phi), r});
  const PolarScan scan(scene.scan(n, amin, inc, 10.0));
  const double alpha = std::asin(r / d);
  const double fr = (phi - alpha - amin) / inc, fl = (phi + alpha - amin) / inc;
  // Guard the derivation: no beam grazes a tangent.
  ASSERT_GT(fr - std::floor(fr), 0.2);
  ASSERT_LT(fr - std::floor(fr), 0.8);
  ASSERT_GT(fl - std::floor(fl), 0.2);
  ASSERT_LT(fl - std::floor(fl), 0.8);
  const auto ir = static_cast<std::size_t>(std::floor(fr));  // last wall beam before the disc
  const auto il = static_cast<std::size_t>(std::floor(fl));  // last disc beam
  const auto gaps = detect_gaps(scan, {});
  ASSERT_EQ(keys(gaps), (std::vector<Key>{radial(ir, ir + 1), radial(il, il + 1)}));
  auto wall = [&](std::size_t i) { return 4.0 / std::cos(amin + inc * static_cast<double>(i)); };
  auto disc = [&](std::size_t i) {  // nearer root of |t u - c| = r
    const double a = amin + inc * static_cast<double>(i) - phi;
    return d * std::cos(a) - std::sqrt(r * r - d * d * std::sin(a) * std::sin(a));
  };
  EXPECT_NEAR(gaps[0].right().range, wall(ir), 1e-9);
  EXPECT_NEAR(gaps[0].left().range, disc(ir + 1), 1e-9);
  EXPECT_EQ(gaps[0].near_side(), Side::Left);
  EXPECT_NEAR(gaps[1].right().range, disc(il), 1e-9);
  EXPECT_NEAR(gaps[1].left().range, wall(il + 1), 1e-9);
  EXPECT_EQ(gaps[1].near_side(), Side::Right);
  // Both are the disc's outer sides towards the wall: nothing to merge.
  EXPECT_EQ(keys(simplify_gaps(scan, gaps, {})), keys(gaps));
}

TEST(RadialGap, PairAcrossTheSeamOnlyOnAFullScan) {
  // Half the circle at 1 m, half at 3 m: jumps between 179|180 and, across +/-pi, 359|0.
  std::vector<double> r(360, 1.0);
  std::fill(r.begin() + 180, r.end(), 3.0);
  const PolarScan f(full(r));
  ASSERT_TRUE(f.full_circle());
  EXPECT_EQ(key_set(detect_gaps(f, {})), (std::set<Key>{radial(179, 180), radial(359, 0)}));
  // The same ranges over a partial field of view: beam 359 and beam 0 are not neighbours.
  const PolarScan p(make(r, -kPi, kTwoPi / 400));
  ASSERT_FALSE(p.full_circle());
  EXPECT_EQ(keys(detect_gaps(p, {})), (std::vector<Key>{radial(179, 180)}));
}

// ---------------------------------------------------------------------------------------
// Swept gaps

TEST(SweptGap, BoundedRunOfFreeBeams) {
  // Beams 2-5 see nothing: the run is bounded by the returns of beams 1 and 6.
  const double inc = 0.2, amin = -0.7;
  const PolarScan scan(make({2, 2, kInf, kInf, kInf, kInf, 2, 2}, amin, inc));
  const auto gaps = detect_gaps(scan, {});
  ASSERT_EQ(keys(gaps), (std::vector<Key>{swept(1, 6)}));
  EXPECT_DOUBLE_EQ(gaps[0].right().range, 2.0);
  EXPECT_DOUBLE_EQ(gaps[0].left().range, 2.0);
  EXPECT_NEAR(gaps[0].angular_span(), 5 * inc, 1e-12);
  EXPECT_NEAR(gaps[0].width(), 2.0 * 2.0 * std::sin(5 * inc / 2), 1e-12);
  EXPECT_FALSE(gaps[0].right().fov_edge);
  EXPECT_FALSE(gaps[0].left().fov_edge);
}

TEST(SweptGap, NarrowRunIsDroppedUnlessItsSpanIsKept) {
  // The same run bounded at 0.3 m: entrance 2 * 0.3 * sin(0.5) = 0.29 m < 0.6 m.
  const double inc = 0.2;
  const PolarScan scan(make({0.3, 0.3, kInf, kInf, kInf, kInf, 0.3, 0.3}, -0.7, inc));
  ASSERT_LT(2 * 0.3 * std::sin(5 * inc / 2), 0.6);
  EXPECT_TRUE(detect_gaps(scan, {}).empty());
  // Span 5 * 0.2 = 1.0 rad: kept when keep_swept_span is at most that.
  DetectionConfig c;
  c.keep_swept_span = 1.0 - 1e-9;
  EXPECT_EQ(keys(detect_gaps(scan, c)), (std::vector<Key>{swept(1, 6)}));
  c.keep_swept_span = 1.0 + 1e-9;
  EXPECT_TRUE(detect_gaps(scan, c).empty());
}

TEST(SweptGap, RunAtTheEdgesOfAPartialFieldOfView) {
  const double inc = 0.1, amin = -0.3;
  {
    // Free from beam 0: the right point is the free beam at the edge, at range_max.
    const PolarScan scan(make({kInf, kInf, kInf, 2, 2, 2}, amin, inc));
    const auto gaps = detect_gaps(scan, {});
    ASSERT_EQ(keys(gaps), (std::vector<Key>{swept(0, 3)}));
    EXPECT_TRUE(gaps[0].right().fov_edge);
    EXPECT_FALSE(gaps[0].left().fov_edge);
    EXPECT_DOUBLE_EQ(gaps[0].right().range, 5.0);
    EXPECT_NEAR(gaps[0].width(), chord(5.0, 2.0, 3 * inc), 1e-12);
  }
  {
    // Free up to the last beam.
    const PolarScan scan(make({2, 2, kInf, kInf}, amin, inc));
    const auto gaps = detect_gaps(scan, {});
    ASSERT_EQ(keys(gaps), (std::vector<Key>{swept(1, 3)}));
    EXPECT_FALSE(gaps[0].right().fov_edge);
    EXPECT_TRUE(gaps[0].left().fov_edge);
    EXPECT_DOUBLE_EQ(gaps[0].left().range, 5.0);
  }
}

TEST(SweptGap, AllFreePartialScanIsOneGapBetweenTheFovEdges) {
  const double inc = 0.01;
  const PolarScan scan(make(std::vector<double>(101, kInf), -0.5, inc));
  const auto gaps = detect_gaps(scan, {});
  ASSERT_EQ(keys(gaps), (std::vector<Key>{swept(0, 100)}));
  EXPECT_TRUE(gaps[0].right().fov_edge);
  EXPECT_TRUE(gaps[0].left().fov_edge);
  EXPECT_NEAR(gaps[0].angular_span(), 1.0, 1e-12);
}

TEST(SweptGap, AllFreeFullScanIsOneGapAllTheWayRound) {
  const PolarScan scan(full(std::vector<double>(360, kInf)));
  const auto gaps = detect_gaps(scan, {});
  ASSERT_EQ(keys(gaps), (std::vector<Key>{swept(0, 359)}));
  EXPECT_FALSE(gaps[0].right().fov_edge);  // a full circle has no field-of-view edge
  EXPECT_FALSE(gaps[0].left().fov_edge);
  EXPECT_NEAR(gaps[0].angular_span(), kTwoPi - kTwoPi / 360, 1e-9);
}

TEST(SweptGap, RunAcrossTheSeamOfAFullScanIsOneGap) {
  // Returns at 1 m on beams 60-299; beams 300-359 and 0-59 (around +/-pi) are free.
  std::vector<double> r(360, kInf);
  std::fill(r.begin() + 60, r.begin() + 300, 1.0);
  const PolarScan scan(full(r));
  const auto gaps = detect_gaps(scan, {});
  ASSERT_EQ(keys(gaps), (std::vector<Key>{swept(299, 60)}));
  const double inc = kTwoPi / 360;
  EXPECT_NEAR(gaps[0].angular_span(), 121 * inc, 1e-9);
  EXPECT_NEAR(gaps[0].width(), 2.0 * std::sin(121 * inc / 2), 1e-9);
}

TEST(SweptGap, LoneReturnOnAFullScanLeavesTheWholeCircleFree) {
  // A thin pole (one beam) in an open field: the run of the 359 other beams starts and ends
  // at the pole, so both points of the swept gap are beam 90 and the gap spans 2 pi.
  std::vector<double> r(360, kInf);
  r[90] = 3.0;
  const PolarScan scan(full(r), keep_every_return());
  const auto gaps = detect_gaps(scan, {});
  ASSERT_EQ(keys(gaps), (std::vector<Key>{swept(90, 90)}));
  EXPECT_NEAR(gaps[0].angular_span(), kTwoPi, 1e-9);
  // Two returns: from the second back round to the first, 2 pi less one increment.
  r[91] = 3.0;
  const auto two = detect_gaps(PolarScan(full(r)), {});
  ASSERT_EQ(keys(two), (std::vector<Key>{swept(91, 90)}));
  EXPECT_NEAR(two[0].angular_span(), kTwoPi - kTwoPi / 360, 1e-9);
}

TEST(SweptGap, WallWithAnOpeningFromItsEndPoints) {
  // Wall x = 2 with an opening |y| < 0.5 and nothing behind it within range: the free beams
  // are those with |tan(theta)| < 0.25; the run is bounded by the last beams on the wall.
  Scene scene;
  scene.segments.push_back({{2.0, -1.5}, {2.0, -0.5}});
  scene.segments.push_back({{2.0, 0.5}, {2.0, 1.5}});
  const double amin = -0.6, inc = 0.0125;
  const int n = 97;  // up to +0.6 rad: tan(0.6) * 2 = 1.37 < 1.5, the wall fills the rest
  const PolarScan scan(scene.scan(n, amin, inc));
  const double edge = std::atan(0.25);
  const double fr = (-edge - amin) / inc, fl = (edge - amin) / inc;
  ASSERT_GT(fr - std::floor(fr), 0.2);  // no beam grazes an end point
  ASSERT_LT(fl - std::floor(fl), 0.8);
  const auto right = static_cast<std::size_t>(std::floor(fr));
  const auto left = static_cast<std::size_t>(std::ceil(fl));
  const auto gaps = detect_gaps(scan, {});
  ASSERT_EQ(keys(gaps), (std::vector<Key>{swept(right, left)}));
  EXPECT_NEAR(gaps[0].right().range, 2.0 / std::cos(amin + inc * static_cast<double>(right)), 1e-9);
  EXPECT_NEAR(gaps[0].left().range, 2.0 / std::cos(amin + inc * static_cast<double>(left)), 1e-9);
}

TEST(Detection, GapsAreCounterClockwise) {
  // Three features in one partial scan: a swept run, a near-to-far jump, a far-to-near jump.
  const PolarScan scan(make({2, kInf, kInf, kInf, 1, 1, 1, 3, 3, 3, 1, 1}, -0.6, 0.1));
  const auto gaps = detect_gaps(scan, {});
  EXPECT_EQ(keys(gaps), (std::vector<Key>{swept(0, 4), radial(6, 7), radial(9, 10)}));
}

// ---------------------------------------------------------------------------------------
// Simplification

namespace {
/// Partial scan: wall at 4 m, obstacle A on beams 5-7 and B on beams 17-19 at 2 m.
std::vector<double> two_obstacles() {
  std::vector<double> r(25, 4.0);
  for (int i : {5, 6, 7, 17, 18, 19}) r[i] = 2.0;
  return r;
}
const double kInc = 0.05, kAmin = -0.6;
}  // namespace

TEST(Simplification, TwoNearEdgesWithFreeSpaceBetweenMerge) {
  const PolarScan scan(make(two_obstacles(), kAmin, kInc));
  const auto raw = detect_gaps(scan, {});
  ASSERT_EQ(keys(raw),
            (std::vector<Key>{radial(4, 5), radial(7, 8), radial(16, 17), radial(19, 20)}));
  // A's left edge (beam 7) and B's right edge (beam 17): 10 increments at 2 m, an entrance of
  // 2 * 2 * sin(0.25) = 0.99 m; the wall beams between end at 4 m, beyond the segment.
  const auto simp = simplify_gaps(scan, raw, {});
  ASSERT_EQ(keys(simp), (std::vector<Key>{radial(4, 5), swept(7, 17), radial(19, 20)}));
  EXPECT_NEAR(simp[1].width(), 4.0 * std::sin(10 * kInc / 2), 1e-12);
  EXPECT_TRUE(segment_is_free(scan, raw[1].right(), raw[2].left()));
}

TEST(Simplification, ObstacleBetweenThePointsPreventsTheMerge) {
  // A third obstacle on beam 12 at 1 m, nearer than the segment A-B (about 1.94 m there).
  auto r = two_obstacles();
  r[12] = 1.0;
  const PolarScan scan(make(r, kAmin, kInc), keep_every_return());
  const auto raw = detect_gaps(scan, {});
  ASSERT_EQ(keys(raw), (std::vector<Key>{radial(4, 5), radial(7, 8), radial(11, 12), radial(12, 13),
                                         radial(16, 17), radial(19, 20)}));
  EXPECT_FALSE(segment_is_free(scan, raw[1].right(), raw[4].left()));
  // A-O and O-B are free (wall beams only between) and wide enough: chord(2, 1, 0.25) = 1.06 m.
  ASSERT_GT(chord(2.0, 1.0, 5 * kInc), 0.6);
  const auto simp = simplify_gaps(scan, raw, {});
  EXPECT_EQ(keys(simp),
            (std::vector<Key>{radial(4, 5), swept(7, 12), swept(12, 17), radial(19, 20)}));
}

TEST(Simplification, NarrowMergedEntranceIsNotMerged) {
  // Obstacles at 1 m: the merged entrance would be 2 * sin(0.25) = 0.49 m < 0.6 m.
  auto r = two_obstacles();
  for (double& x : r) x = x < 3.0 ? 1.0 : x;
  const PolarScan scan(make(r, kAmin, kInc));
  const auto raw = detect_gaps(scan, {});
  ASSERT_EQ(raw.size(), 4u);
  EXPECT_EQ(keys(simplify_gaps(scan, raw, {})), keys(raw));
  DetectionConfig c;
  c.min_gap_width = 0.45;  // now the entrance is wide enough
  EXPECT_EQ(keys(simplify_gaps(scan, detect_gaps(scan, c), c)),
            (std::vector<Key>{radial(4, 5), swept(7, 17), radial(19, 20)}));
}

TEST(Simplification, ObstacleBehindTheSegmentIsSwallowed) {
  // A third obstacle on beams 11-13 at 2 m lies behind the chord from A (beam 7) to B (beam 17),
  // which is nearer than 2 m in between: everything between is reachable through it.
  auto r = two_obstacles();
  for (int i : {11, 12, 13}) r[i] = 2.0;
  const PolarScan scan(make(r, kAmin, kInc));
  const auto raw = detect_gaps(scan, {});
  ASSERT_EQ(raw.size(), 6u);
  EXPECT_EQ(keys(simplify_gaps(scan, raw, {})),
            (std::vector<Key>{radial(4, 5), swept(7, 17), radial(19, 20)}));
}

TEST(Simplification, SweptGapsBetweenNearEdgesMerge) {
  // Two free runs (2-4 and 8-10) separated by a return at 3 m on beams 5-7, bounded by
  // returns at 1 m: the segment from beam 1 to beam 11 at 1 m passes in front of beams 5-7.
  const double inc = 0.1;
  const PolarScan scan(make({1, 1, kInf, kInf, kInf, 3, 3, 3, kInf, kInf, kInf, 1, 1}, -0.6, inc));
  const auto raw = detect_gaps(scan, {});
  ASSERT_EQ(keys(raw), (std::vector<Key>{swept(1, 5), swept(7, 11)}));
  // Entrance: 2 * 1 * sin(1.0 / 2) = 0.96 m.
  EXPECT_EQ(keys(simplify_gaps(scan, raw, {})), (std::vector<Key>{swept(1, 11)}));
}

TEST(Simplification, NoMergeOverHalfACircle) {
  // Near edges at 1 m more than pi apart with free space between: the straight segment would
  // pass behind the robot, so it is no entrance.
  const double inc = kTwoPi / 40;  // partial: 37 beams, 36 * 9 = 324 degrees
  std::vector<double> r(37, 2.0);  // 2 m apart by 0.16 rad: 0.31 m, no radial gap
  for (int i : {0, 1, 2, 34, 35, 36}) r[i] = 1.0;
  const PolarScan scan(make(r, -kPi + 2 * inc, inc));
  ASSERT_FALSE(scan.full_circle());
  const auto raw = detect_gaps(scan, {});
  ASSERT_EQ(keys(raw), (std::vector<Key>{radial(2, 3), radial(33, 34)}));
  EXPECT_EQ(keys(simplify_gaps(scan, raw, {})), keys(raw));
}

TEST(Simplification, MergeAcrossTheSeamOfAFullScan) {
  // Round room at 4 m; pillars at 2 m on beams 340-345 and 14-19, i.e. on both sides of +/-pi.
  // The opening between them (beam 345 to beam 14, 29 degrees) must merge like any other; the
  // same room turned by 180 degrees must give the same gaps turned by 180 beams.
  auto room = [](int shift) {
    std::vector<double> r(360, 4.0);
    for (int i : {340, 341, 342, 343, 344, 345, 14, 15, 16, 17, 18, 19}) r[(i + shift) % 360] = 2.0;
    return r;
  };
  ASSERT_GT(4.0 * std::sin(29 * kTwoPi / 360 / 2), 0.6);
  for (int shift : {0, 180, 17}) {
    const PolarScan scan(full(room(shift)));
    auto b = [&](int i) { return static_cast<std::size_t>((i + shift) % 360); };
    const auto simp = simplify_gaps(scan, detect_gaps(scan, {}), {});
    EXPECT_EQ(key_set(simp), (std::set<Key>{radial(b(19), b(20)), radial(b(339), b(340)),
                                            swept(b(345), b(14))}))
        << "shift " << shift;
    EXPECT_TRUE(ccw_and_disjoint(scan, simp)) << "shift " << shift;
  }
}

TEST(Simplification, SegmentIsFreeChecksEveryBeamBetween) {
  const PolarScan scan(make(two_obstacles(), kAmin, kInc));
  GapPoint a, b;
  a.beam = 7;
  a.position = scan.point(7);
  b.beam = 17;
  b.position = scan.point(17);
  EXPECT_TRUE(segment_is_free(scan, a, b));
  // The segment at beam 12 (its middle) is 2 * cos(0.25) = 1.94 m away: a return just nearer
  // blocks it, one just beyond does not.
  const double mid = 2.0 * std::cos(5 * kInc);
  auto r = two_obstacles();
  r[12] = mid - 1e-6;
  EXPECT_FALSE(segment_is_free(PolarScan(make(r, kAmin, kInc), keep_every_return()), a, b));
  r[12] = mid + 1e-6;
  EXPECT_TRUE(segment_is_free(PolarScan(make(r, kAmin, kInc), keep_every_return()), a, b));
  // Adjacent beams: nothing strictly between.
  b.beam = 8;
  b.position = scan.point(8);
  EXPECT_TRUE(segment_is_free(scan, a, b));
}

// ---------------------------------------------------------------------------------------
// Mirror: reflecting the scene about the x axis, with a scan symmetric about the x axis,
// mirrors every gap; right and left swap.

namespace {
Scene asymmetric_scene() {
  // A round room off centre and three pillars ahead, the third partly hidden by the second.
  // Simplification is a greedy counter-clockwise pass: where two merges compete for the same
  // edge (crossing openings), the mirrored scene may keep the other one. The openings here
  // are nested, not crossing, so the mirrored result is fully determined.
  Scene s;
  s.discs.push_back({{0.3, -0.2}, 4.5});  // the robot is inside: rays meet the far side
  s.discs.push_back({{2.0, 0.8}, 0.3});
  s.discs.push_back({{1.6, -0.7}, 0.25});
  s.discs.push_back({{2.8, -1.6}, 0.35});
  return s;
}

void expect_mirrored(const PolarScan& a, const std::vector<Gap>& ga, const std::vector<Gap>& gb,
                     std::size_t (*mirror)(std::size_t, std::size_t)) {
  const std::size_t n = a.size();
  std::set<Key> expected;
  for (const Gap& g : ga) {
    expected.insert(
        {static_cast<int>(g.kind), mirror(g.left().beam, n), mirror(g.right().beam, n)});
  }
  EXPECT_EQ(key_set(gb), expected);
  for (const Gap& g : ga) {
    for (const Gap& h : gb) {
      if (h.right().beam != mirror(g.left().beam, n)) continue;
      if (h.left().beam != mirror(g.right().beam, n)) continue;
      EXPECT_NEAR(h.right().range, g.left().range, 1e-9);
      EXPECT_NEAR(h.left().range, g.right().range, 1e-9);
      EXPECT_NEAR(h.right().position.y(), -g.left().position.y(), 1e-9);
      EXPECT_EQ(h.right().fov_edge, g.left().fov_edge);
      EXPECT_EQ(h.left().fov_edge, g.right().fov_edge);
    }
  }
}
std::size_t mirror_partial(std::size_t i, std::size_t n) { return n - 1 - i; }
std::size_t mirror_full(std::size_t i, std::size_t n) { return (n - i) % n; }
}  // namespace

TEST(Mirror, PartialSymmetricScan) {
  const Scene s = asymmetric_scene();
  const int n = 271;
  const double a = 0.75 * kPi, inc = 2 * a / (n - 1);
  const PolarScan p(s.scan(n, -a, inc)), q(s.mirrored().scan(n, -a, inc));
  const auto rp = detect_gaps(p, {}), rq = detect_gaps(q, {});
  ASSERT_EQ(rp.size(), 5u);  // the scene has something to mirror
  expect_mirrored(p, rp, rq, mirror_partial);
  const auto sp = simplify_gaps(p, rp, {}), sq = simplify_gaps(q, rq, {});
  EXPECT_LT(sp.size(), rp.size());  // and something to merge
  expect_mirrored(p, sp, sq, mirror_partial);
}

TEST(Mirror, FullScan) {
  const Scene s = asymmetric_scene();
  const PolarScan p(s.full_scan(360)), q(s.mirrored().full_scan(360));
  const auto rp = detect_gaps(p, {}), rq = detect_gaps(q, {});
  ASSERT_EQ(rp.size(), 5u);
  expect_mirrored(p, rp, rq, mirror_full);
  const auto sp = simplify_gaps(p, rp, {}), sq = simplify_gaps(q, rq, {});
  EXPECT_LT(sp.size(), rp.size());
  expect_mirrored(p, sp, sq, mirror_full);
}

// ---------------------------------------------------------------------------------------
// Seeded property test over random scenes of discs and segments.

namespace {
int scene_count() {
  const char* e = std::getenv("DYNAMIC_GAP_PROPERTY_SCENES");
  return e ? std::atoi(e) : 200;
}

double distance_to_segment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 e = b - a;
  const double t = std::clamp((p - a).dot(e) / e.squaredNorm(), 0.0, 1.0);
  return (a + t * e - p).norm();
}

Scene random_scene(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Scene s;
  const int discs = static_cast<int>(u(rng) * 7);
  for (int k = 0; k < discs; ++k) {
    const double r = u(rng) < 0.15 ? 0.01 : 0.1 + 0.5 * u(rng);
    const double d = r + 0.15 + 4.5 * u(rng);
    s.discs.push_back({polar_point(d, kTwoPi * u(rng) - kPi), r});
  }
  const int segs = static_cast<int>(u(rng) * 4);
  for (int k = 0; k < segs; ++k) {
    const Vec2 a(9 * u(rng) - 4.5, 9 * u(rng) - 4.5), b(9 * u(rng) - 4.5, 9 * u(rng) - 4.5);
    if (distance_to_segment(Vec2::Zero(), a, b) > 0.15) s.segments.push_back({a, b});
  }
  return s;
}

/// Raw gaps from their definition: pairs of neighbouring returns whose ranges differ by at
/// least min_gap_width, and maximal runs of free beams bounded by returns (or the edge of a partial field of view),
/// kept when their entrance is wide enough or they span at least keep_swept_span.
std::set<Key> expected_raw(const LaserScan& ls, const DetectionConfig& c, bool fullc) {
  const std::size_t n = ls.ranges.size();
  auto is_free = [&](std::size_t i) { return !(ls.ranges[i] < ls.range_max); };
  auto pt = [&](std::size_t i) {
    const double r = is_free(i) ? ls.range_max : ls.ranges[i];
    return polar_point(r, ls.angle_min + ls.angle_increment * static_cast<double>(i));
  };
  std::set<Key> out;
  std::size_t free_count = 0;
  for (std::size_t i = 0; i < n; ++i) free_count += is_free(i);
  if (free_count == n) return {swept(0, n - 1)};
  for (std::size_t i = 0; i + 1 < n || (fullc && i < n); ++i) {
    const std::size_t j = (i + 1) % n;
    if (is_free(i) || is_free(j)) continue;
    if (std::abs(ls.ranges[j] - ls.ranges[i]) >= c.min_gap_width) out.insert(radial(i, j));
  }
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t prev = (i + n - 1) % n;
    const bool starts = is_free(i) && (fullc ? !is_free(prev) : (i == 0 || !is_free(i - 1)));
    if (!starts) continue;
    std::size_t len = 1;
    while (len < n && is_free((i + len) % n) && (fullc || i + len < n)) ++len;
    const bool right_edge = !fullc && i == 0, left_edge = !fullc && i + len == n;
    const std::size_t r = right_edge ? i : prev;
    const std::size_t l = left_edge ? n - 1 : (i + len) % n;
    const std::size_t increments = len + 1 - right_edge - left_edge;
    const double span = ls.angle_increment * static_cast<double>(increments);
    const double width = (pt(l) - pt(r)).norm();
    if (width >= c.min_gap_width || span >= c.keep_swept_span) out.insert(swept(r, l));
  }
  return out;
}

/// True when a beam lies in gap g, counting counter-clockwise from its right to its left beam.
bool within(std::size_t beam, const Gap& g, std::size_t n, bool fullc) {
  const std::size_t off = fullc ? (beam + n - g.right().beam) % n : beam - g.right().beam;
  return (fullc || beam >= g.right().beam) && off <= span_beams(g, n, fullc);
}
}  // namespace

TEST(DetectionProperty, RandomScenes) {
  std::mt19937 rng(20240517);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const int count = scene_count();
  int merged_total = 0;
  for (int k = 0; k < count; ++k) {
    SCOPED_TRACE("scene " + std::to_string(k));
    const Scene scene = random_scene(rng);
    const double range_max = 3.0 + 3.0 * u(rng);
    LaserScan ls;
    if (k % 2 == 0) {
      ls = scene.full_scan(360, range_max);
    } else {
      const double fov = (0.5 + u(rng)) * kPi;
      const int n = 181 + static_cast<int>(360 * u(rng));
      ls = scene.scan(n, -fov / 2, fov / (n - 1), range_max);
    }
    const PolarScan scan(ls, keep_every_return());  // expected_raw reads the raw ranges
    const std::size_t n = scan.size();
    const bool fullc = scan.full_circle();
    ASSERT_EQ(fullc, k % 2 == 0);
    const DetectionConfig c;
    const auto raw = detect_gaps(scan, c);
    EXPECT_EQ(key_set(raw), expected_raw(ls, c, fullc));
    EXPECT_TRUE(ccw_and_disjoint(scan, raw));
    const auto simp = simplify_gaps(scan, raw, c);
    EXPECT_LE(simp.size(), raw.size());
    EXPECT_TRUE(ccw_and_disjoint(scan, simp));
    const std::set<Key> raw_keys = key_set(raw);
    for (const Gap& g : simp) {
      for (Side s : kSides) expect_point_is_beam(scan, g.point(s));
      if (raw_keys.count(key(g))) continue;
      // A merged gap: an opening between two obstacle edges through free space.
      ++merged_total;
      EXPECT_EQ(g.kind, GapKind::Swept);
      EXPECT_FALSE(g.right().fov_edge || g.left().fov_edge);
      EXPECT_LT(g.angular_span(), kPi);
      EXPECT_GE(g.width(), c.min_gap_width);
      for (std::size_t i = (g.right().beam + 1) % n; i != g.left().beam; i = (i + 1) % n) {
        EXPECT_TRUE(beam_beyond_segment(scan, i, g.right().position, g.left().position))
            << "beam " << i << " blocks merged gap " << g.right().beam << "-" << g.left().beam;
      }
    }
    // Nothing is lost: each raw gap is kept or lies within a merged gap.
    for (const Gap& r : raw) {
      bool covered = false;
      for (const Gap& g : simp) {
        covered = covered || key(g) == key(r) ||
                  (within(r.right().beam, g, n, fullc) && within(r.left().beam, g, n, fullc) &&
                   !raw_keys.count(key(g)));
      }
      EXPECT_TRUE(covered) << "raw gap " << r.right().beam << "-" << r.left().beam << " lost";
    }
  }
  EXPECT_GT(merged_total, count / 10);  // the scenes exercise merging
}

TEST(DetectionProperty, RandomScenesMirrorRawGaps) {
  std::mt19937 rng(7);
  const int count = scene_count() / 2;
  for (int k = 0; k < count; ++k) {
    SCOPED_TRACE("scene " + std::to_string(k));
    const Scene scene = random_scene(rng);
    const PolarScan p(scene.full_scan(360)), q(scene.mirrored().full_scan(360));
    if (p.count(BeamKind::NoReturn) == p.size()) {
      // Nothing in range: one gap from beam 0 round to the last beam, whichever way it is seen.
      EXPECT_EQ(keys(detect_gaps(q, {})), (std::vector<Key>{swept(0, 359)}));
    } else {
      expect_mirrored(p, detect_gaps(p, {}), detect_gaps(q, {}), mirror_full);
    }
    const int m = 241;
    const double a = 0.6 * kPi, inc = 2 * a / (m - 1);
    const PolarScan pp(scene.scan(m, -a, inc)), qq(scene.mirrored().scan(m, -a, inc));
    expect_mirrored(pp, detect_gaps(pp, {}), detect_gaps(qq, {}), mirror_partial);
  }
}

TEST(Simplify, MergeNeedsWhatLiesBetweenToBeBeyondBothEnds) {
  // Inc 0.1 rad. Walls at 3.0 m on beams 0-1 and 15-16, free runs 2-6 and 10-14, and an
  // obstacle on beams 7-9. The candidate merge joins beam 1 to beam 15 (span 1.4 rad).
  const double inc = 0.1, f = kInf;
  auto ranges = [&](double middle) {
    return std::vector<double>{3, 3, f, f, f, f, f, middle, middle, middle, f, f, f, f, f, 3, 3};
  };
  // Obstacle at 2.5 m: the segment between the ends passes it at 3 cos(0.7) = 2.29 m on the
  // middle beam, so the segment is free, but the obstacle is nearer than the ends (3.0 m):
  // no merge, the two openings on either side of it stay separate gaps.
  const PolarScan near(make(ranges(2.5), -0.7, inc));
  EXPECT_GT(2.5, 3.0 * std::cos(0.7));
  EXPECT_EQ(keys(simplify_gaps(near, detect_gaps(near, {}), {})),
            (std::vector<Key>{swept(1, 7), swept(9, 15)}));
  // Obstacle at 4.0 m, beyond both ends: one opening from beam 1 to beam 15.
  const PolarScan far(make(ranges(4.0), -0.7, inc));
  EXPECT_EQ(keys(simplify_gaps(far, detect_gaps(far, {}), {})), (std::vector<Key>{swept(1, 15)}));
}
