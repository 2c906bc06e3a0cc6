// Ungap detection [paper: Ungap Detection]. Gaps are built by hand with known positions
// and gap-only velocities; expected ungaps follow from the paper's criteria.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>
#include <random>
#include <string>
#include <vector>

#include "gap_factories.hpp"
#include "dynamic_gap/detection.hpp"
#include "dynamic_gap/errors.hpp"
#include "dynamic_gap/scan.hpp"
#include "dynamic_gap/ungap.hpp"

using namespace dynamic_gap;

namespace {
GapPoint pt(double range, double bearing, Vec2 velocity = Vec2::Zero()) {
  return dynamic_gap::testing::polar_gap_point(range, bearing, velocity);
}

Gap gap(const GapPoint& right, const GapPoint& left) {
  return dynamic_gap::testing::make_gap(right, left, GapKind::Radial);
}

/// Two gaps, [-0.6, -0.2] and [0.2, 0.6] rad at 2 m; the ungap candidate is the pair
/// (left point of gap 0, right point of gap 1) with the given velocities.
std::vector<Gap> pair_of_gaps(const Vec2& v_left_of_0, const Vec2& v_right_of_1) {
  return {gap(pt(2.0, -0.6), pt(2.0, -0.2, v_left_of_0)),
          gap(pt(2.0, 0.2, v_right_of_1), pt(2.0, 0.6))};
}

void expect_ungap(const Ungap& u, std::size_t right_gap, Side right_side, std::size_t left_gap,
                  Side left_side) {
  EXPECT_EQ(u.point(Side::Right).gap, right_gap);
  EXPECT_EQ(u.point(Side::Right).side, right_side);
  EXPECT_EQ(u.point(Side::Left).gap, left_gap);
  EXPECT_EQ(u.point(Side::Left).side, left_side);
}
}  // namespace

TEST(UngapConfig, InvalidMinSpeedNamesFieldAndValue) {
  EXPECT_NO_THROW(UngapConfig{}.validate());
  UngapConfig c;
  c.min_speed = 0.0;  // every point is fast enough; direction still decides
  EXPECT_NO_THROW(c.validate());
  auto message = [](double v) {
    UngapConfig c;
    c.min_speed = v;
    try {
      c.validate();
    } catch (const InvalidConfig& e) {
      return std::string(e.what());
    }
    return std::string("no throw");
  };
  EXPECT_EQ(message(-1.0), "ungap.min_speed must be finite and >= 0 (got -1)");
  EXPECT_EQ(message(std::nan("")), "ungap.min_speed must be finite and >= 0 (got nan)");
  EXPECT_EQ(message(INFINITY), "ungap.min_speed must be finite and >= 0 (got inf)");
  c.min_speed = -1.0;
  EXPECT_THROW(detect_ungaps({}, false, c), InvalidConfig);
}

TEST(Ungap, AdjacentPointsOfDifferentGapsMovingTogetherAway) {
  // Both points move along +x at 0.5 m/s; they are ahead (x > 0), so <p, v> > 0 for both.
  const auto gaps = pair_of_gaps({0.5, 0.0}, {0.5, 0.0});
  const auto ungaps = detect_ungaps(gaps, false, {});
  ASSERT_EQ(ungaps.size(), 1u);
  expect_ungap(ungaps[0], 0, Side::Left, 1, Side::Right);
  EXPECT_TRUE(ungaps[0].receding);
}

TEST(Ungap, BothPointsMustReachMinSpeed) {
  const UngapConfig c;  // v_min = 0.1 m/s
  EXPECT_TRUE(detect_ungaps(pair_of_gaps({0.09, 0.0}, {0.09, 0.0}), false, c).empty());
  EXPECT_TRUE(detect_ungaps(pair_of_gaps({0.5, 0.0}, {0.09, 0.0}), false, c).empty());
  EXPECT_TRUE(detect_ungaps(pair_of_gaps({0.0, 0.09}, {0.5, 0.0}), false, c).empty());
  // ||v|| = 0.1 exactly (0.06, 0.08): ">= v_min" holds.
  EXPECT_EQ(detect_ungaps(pair_of_gaps({0.06, 0.08}, {0.08, 0.06}), false, c).size(), 1u);
  UngapConfig slow;
  slow.min_speed = 0.05;
  EXPECT_EQ(detect_ungaps(pair_of_gaps({0.09, 0.0}, {0.09, 0.0}), false, slow).size(), 1u);
}

TEST(Ungap, PointsMustMoveInTheSameDirection) {
  // <v_i, v_j> > 0 strictly: perpendicular (0) and opposite (< 0) motions are no ungap.
  EXPECT_TRUE(detect_ungaps(pair_of_gaps({0.5, 0.0}, {0.0, 0.5}), false, {}).empty());
  EXPECT_TRUE(detect_ungaps(pair_of_gaps({0.5, 0.0}, {-0.5, 0.1}), false, {}).empty());
  // 80 degrees apart: cos > 0.
  const Vec2 v(0.5 * std::cos(1.3963), 0.5 * std::sin(1.3963));
  EXPECT_EQ(detect_ungaps(pair_of_gaps({0.5, 0.0}, v), false, {}).size(), 1u);
}

TEST(Ungap, RecedingIsTestedOnEachPointNotTheirMean) {
  // Points p_i = 2(cos -0.2, sin -0.2), p_j = 2(cos 0.2, sin 0.2); their mean is (2 cos 0.2, 0).
  const Vec2 pi = polar_point(2.0, -0.2), pj = polar_point(2.0, 0.2), mean_p = 0.5 * (pi + pj);
  struct Case {
    Vec2 vi, vj;
  };
  // 1: v_i = (1, 0) recedes (<p_i, v_i> = 1.96); v_j = (0.3, -2) approaches
  //    (<p_j, v_j> = 0.6 cos 0.2 - 4 sin 0.2 = -0.21); <v_i, v_j> = 0.3 > 0.
  // 2: the mirror roles: v_i = (-0.1, 1) approaches (-0.196 - 2 sin 0.2 = -0.59), v_j = (1, 1)
  //    recedes; <v_i, v_j> = 0.9 > 0.
  for (const Case& k : {Case{{1.0, 0.0}, {0.3, -2.0}}, Case{{-0.1, 1.0}, {1.0, 1.0}}}) {
    ASSERT_GT(k.vi.dot(k.vj), 0.0);
    ASSERT_LT(std::min(pi.dot(k.vi), pj.dot(k.vj)), 0.0);  // one point approaches
    ASSERT_GT(std::max(pi.dot(k.vi), pj.dot(k.vj)), 0.0);  // the other recedes
    ASSERT_GT(mean_p.dot(0.5 * (k.vi + k.vj)), 0.0);       // the mean recedes
    const auto ungaps = detect_ungaps(pair_of_gaps(k.vi, k.vj), false, {});
    ASSERT_EQ(ungaps.size(), 1u);      // dynamic ...
    EXPECT_FALSE(ungaps[0].receding);  // ... but not receding
  }
}

TEST(Ungap, ApproachingObstacleIsDynamicButNotReceding) {
  const auto ungaps = detect_ungaps(pair_of_gaps({-0.5, 0.0}, {-0.5, 0.0}), false, {});
  ASSERT_EQ(ungaps.size(), 1u);
  EXPECT_FALSE(ungaps[0].receding);
}

TEST(Ungap, PointsOfTheSameGapAreNoUngap) {
  // One gap whose two points move together: they bound free space, not an obstacle.
  const std::vector<Gap> gaps{gap(pt(2.0, -0.3, {0.5, 0.0}), pt(2.0, 0.3, {0.5, 0.0}))};
  EXPECT_TRUE(detect_ungaps(gaps, false, {}).empty());
  EXPECT_TRUE(detect_ungaps(gaps, true, {}).empty());
}

TEST(Ungap, WrapPairOnlyOnFullScans) {
  // Gaps [-2.9, -1.0] and [1.0, 2.9]: the inner pair (-1.0, 1.0) is static; the pair across
  // +/-pi (left of gap 1 at 2.9, right of gap 0 at -2.9) moves along -x, away (x < 0).
  const Vec2 v(-0.4, 0.0);
  const std::vector<Gap> gaps{gap(pt(3.0, -2.9, v), pt(3.0, -1.0)),
                              gap(pt(3.0, 1.0), pt(3.0, 2.9, v))};
  EXPECT_TRUE(detect_ungaps(gaps, false, {}).empty());
  const auto ungaps = detect_ungaps(gaps, true, {});
  ASSERT_EQ(ungaps.size(), 1u);
  expect_ungap(ungaps[0], 1, Side::Left, 0, Side::Right);
  EXPECT_TRUE(ungaps[0].receding);
}

TEST(Ungap, PointsAreOrderedByBearingNotByListOrder) {
  // Listed [B, A] with A = [-1.0, -0.5] and B = [0.5, 1.0]: the adjacent pair is (A.left, B.right).
  const Vec2 v(0.3, 0.3);
  const std::vector<Gap> gaps{gap(pt(2.0, 0.5, v), pt(2.0, 1.0)),
                              gap(pt(2.0, -1.0), pt(2.0, -0.5, v))};
  const auto ungaps = detect_ungaps(gaps, false, {});
  ASSERT_EQ(ungaps.size(), 1u);
  expect_ungap(ungaps[0], 1, Side::Left, 0, Side::Right);
}

TEST(Ungap, SharedPointOfTwoGapsIsNoUngap) {
  // A swept gap [-1.0, 0.0] ends on the return that starts a radial gap [0.0, 0.02]; the radial
  // gap is listed first (as on a full circle, where the anchor's swept gap is listed last). The
  // only obstacle between them is the shared point: no obstacle space, so no ungap, and the
  // free space of either gap is no ungap either.
  const Vec2 v(0.5, 0.1);
  const std::vector<Gap> gaps{gap(pt(1.5, 0.0, v), pt(3.0, 0.02, v)),   // radial
                              gap(pt(1.5, -1.0, v), pt(1.5, 0.0, v))};  // swept
  EXPECT_TRUE(detect_ungaps(gaps, false, {}).empty());
}

TEST(Ungap, FromDetectedGapsOfAFullScan) {
  // 360 beams from -pi: open behind (beams 300-359 and 0-59), a wall at 1 m on beams 60-299
  // with a recess at 3 m on beams 61-120. Detection: the swept gap 299 -> 60 (listed last, it
  // starts the ordering) and the recess 60 -> 121 merged from its two radial gaps; they share
  // beam 60. With every point moving the same way, the ungaps are the obstacle between
  // consecutive gaps: the wall 121 -> 299 only (the shared point bounds no obstacle space).
  // None covers free space.
  std::vector<double> r(360, std::numeric_limits<double>::infinity());
  std::fill(r.begin() + 60, r.begin() + 300, 1.0);
  std::fill(r.begin() + 61, r.begin() + 121, 3.0);
  LaserScan ls;
  ls.angle_min = -kPi;
  ls.angle_increment = kTwoPi / 360;
  ls.range_min = 0.05;
  ls.range_max = 5.0;
  ls.ranges = r;
  ScanConfig keep;  // beam 60 alone is wall between free space and the recess: a spike
  keep.isolated_jump = 0.0;
  const PolarScan scan(ls, keep);
  auto gaps = simplify_gaps(scan, detect_gaps(scan, {}), {});
  ASSERT_EQ(gaps.size(), 2u);
  EXPECT_EQ(gaps[0].right().beam, 60u);
  EXPECT_EQ(gaps[0].left().beam, 121u);
  EXPECT_EQ(gaps[1].right().beam, 299u);
  EXPECT_EQ(gaps[1].left().beam, 60u);
  for (Gap& g : gaps) {
    for (Side s : kSides) g.point(s).velocity = Vec2(0.3, 0.2);
  }
  auto ungaps = detect_ungaps(gaps, true, {});
  ASSERT_EQ(ungaps.size(), 1u);
  expect_ungap(ungaps[0], 0, Side::Left, 1, Side::Right);  // wall 121 -> 299
}

TEST(Ungap, OverlappingGapsMakeNoUngapOverFreeSpace) {
  // [-0.5, 0.3] and [-0.3, 0.5] overlap: by bearing R0, R1, L0, L1. Neither (R0, R1) nor (L0, L1)
  // bounds obstacle space, and (R1, L0) is inside both gaps. On a full circle the pair across
  // +/-pi, (L1, R0), is obstacle space all the way round behind.
  const Vec2 v(0.5, 0.0);
  const std::vector<Gap> gaps{gap(pt(2.0, -0.5, v), pt(2.0, 0.3, v)),
                              gap(pt(2.0, -0.3, v), pt(2.0, 0.5, v))};
  EXPECT_TRUE(detect_ungaps(gaps, false, {}).empty());
  const auto wrap = detect_ungaps(gaps, true, {});
  ASSERT_EQ(wrap.size(), 1u);
  expect_ungap(wrap[0], 1, Side::Left, 0, Side::Right);
}

TEST(UngapProperty, RandomGapsMatchTheCriteriaBetweenConsecutiveGaps) {
  // Random non-overlapping gaps round the circle, random velocities. Expected ungaps: for each
  // gap and the next one counter-clockwise (and the last with the first on a full circle), the
  // pair (left of this, right of next) when both are fast enough and <v_i, v_j> > 0.
  std::mt19937 rng(99);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    SCOPED_TRACE("trial " + std::to_string(trial));
    const int count = 1 + static_cast<int>(u(rng) * 6);
    std::vector<double> cuts;
    for (int k = 0; k < 2 * count; ++k) cuts.push_back(-kPi + kTwoPi * u(rng));
    std::sort(cuts.begin(), cuts.end());
    auto rand_v = [&]() { return Vec2(u(rng) - 0.5, u(rng) - 0.5); };
    std::vector<Gap> by_bearing;
    for (int k = 0; k < count; ++k) {
      by_bearing.push_back(gap(pt(0.5 + 4 * u(rng), cuts[2 * k], rand_v()),
                               pt(0.5 + 4 * u(rng), cuts[2 * k + 1], rand_v())));
    }
    // List them rotated, as detection does on a full circle.
    const int shift = static_cast<int>(u(rng) * count);
    std::vector<Gap> gaps;
    for (int k = 0; k < count; ++k) gaps.push_back(by_bearing[(k + shift) % count]);
    auto listed = [&](int k) { return static_cast<std::size_t>((k - shift + count) % count); };
    const UngapConfig c;
    for (bool fullc : {false, true}) {
      std::vector<std::tuple<std::size_t, std::size_t, bool>> expected;
      const int pairs = fullc && count > 1 ? count : count - 1;
      for (int k = 0; k < pairs; ++k) {
        const GapPoint& a = by_bearing[k].left();
        const GapPoint& b = by_bearing[(k + 1) % count].right();
        if (a.velocity.norm() < c.min_speed || b.velocity.norm() < c.min_speed) continue;
        if (a.velocity.dot(b.velocity) <= 0.0) continue;
        const bool receding = a.position.dot(a.velocity) > 0.0 && b.position.dot(b.velocity) > 0.0;
        expected.push_back({listed(k), listed((k + 1) % count), receding});
      }
      std::vector<std::tuple<std::size_t, std::size_t, bool>> got;
      for (const Ungap& un : detect_ungaps(gaps, fullc, c)) {
        EXPECT_EQ(un.point(Side::Right).side, Side::Left);
        EXPECT_EQ(un.point(Side::Left).side, Side::Right);
        got.push_back({un.point(Side::Right).gap, un.point(Side::Left).gap, un.receding});
      }
      std::sort(expected.begin(), expected.end());
      std::sort(got.begin(), got.end());
      EXPECT_EQ(got, expected) << (fullc ? "full" : "partial");
    }
  }
}
