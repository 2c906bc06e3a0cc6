// Gap manipulation [paper: Gap Manipulation]: radial gap conversion, gap point inflation
// and the reduction of wide gaps to convex ones. Expected values are derived by hand here.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "gap_factories.hpp"
#include "dynamic_gap/errors.hpp"
#include "dynamic_gap/manipulation.hpp"

using namespace dynamic_gap;

namespace {
GapPoint pt(double range, double bearing, Vec2 velocity = Vec2::Zero()) {
  return dynamic_gap::testing::polar_gap_point(range, bearing, velocity);
}

Gap gap(const GapPoint& right, const GapPoint& left, GapKind kind = GapKind::Swept) {
  Gap g;
  g.right() = right;
  g.left() = left;
  g.kind = kind;
  return g;
}

Vec2 mirror(const Vec2& v) { return {v.x(), -v.y()}; }
GapPoint mirror(const GapPoint& p) {
  GapPoint q = p;
  q.position = mirror(p.position);
  q.bearing = -p.bearing;
  q.velocity = mirror(p.velocity);
  q.relative_velocity = mirror(p.relative_velocity);
  return q;
}
/// Reflection about x: the left and right sides swap.
Gap mirror(const Gap& g) { return gap(mirror(g.left()), mirror(g.right()), g.kind); }

void expect_point_near(const GapPoint& a, const GapPoint& b, double tol = 1e-12) {
  EXPECT_NEAR((a.position - b.position).norm(), 0.0, tol);
  EXPECT_NEAR((a.velocity - b.velocity).norm(), 0.0, tol);
  EXPECT_NEAR(a.range, b.range, tol);
  EXPECT_NEAR(wrap_angle(a.bearing - b.bearing), 0.0, tol);
}

double ccw(double from, double to) {
  const double d = wrap_angle(to - from);
  return d < 0 ? d + kTwoPi : d;
}

std::string message_of(const ManipulationConfig& c) {
  try {
    c.validate();
  } catch (const InvalidConfig& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(ManipulationConfig, DefaultsAreTheAuthorsAndValid) {
  ManipulationConfig c;
  EXPECT_NO_THROW(c.validate());
  EXPECT_DOUBLE_EQ(c.robot_radius, 0.2);
  EXPECT_DOUBLE_EQ(c.inflation_ratio, 1.5);
  EXPECT_DOUBLE_EQ(c.radial_conversion_angle, 1.0);
  EXPECT_NEAR(c.inflated_radius(), 0.3, 1e-15);
}

TEST(ManipulationConfig, InvalidFieldsNameFieldAndValue) {
  ManipulationConfig c;
  c.inflation_ratio = 0.9;
  EXPECT_EQ(message_of(c), "manipulation.inflation_ratio must be finite and >= 1 (got 0.9)");
  c = {};
  c.robot_radius = -0.1;
  EXPECT_EQ(message_of(c), "manipulation.robot_radius must be finite and > 0 (got -0.1)");
  c = {};
  c.max_convex_span = 3.5;
  EXPECT_EQ(message_of(c), "manipulation.max_convex_span must be in (0, pi) (got 3.5)");
  c = {};
  c.radial_conversion_angle = std::nan("");
  EXPECT_NE(message_of(c).find("manipulation.radial_conversion_angle"), std::string::npos);
  c = {};
  c.max_inflation_angle = 1.6;  // h = r_infl / cos(alpha) is infinite at pi/2
  EXPECT_EQ(message_of(c), "manipulation.max_inflation_angle must be in (0, pi/2) (got 1.6)");
  c = {};
  c.inflation_ratio = 1.0;  // tau_infl in [1, inf): 1 is allowed
  EXPECT_NO_THROW(c.validate());
  EXPECT_THROW(manipulate_gaps({}, {}, ManipulationConfig{0.2, 0.5}), InvalidConfig);
}

TEST(Inflation, PointAtTwoMetresHandDerived) {
  // r_infl = 0.3 at 2 m: alpha = asin(0.15), beta = pi/2 - alpha, h = 0.3/sin(beta) = 0.3/cos(alpha).
  const double alpha = std::asin(0.15);
  const double h = 0.3 / std::cos(alpha);
  const GapPoint right = inflate_point(pt(2.0, 0.0, {0.1, 0.2}), Side::Right, 0.3);
  EXPECT_NEAR(right.position.x(), 2.0, 1e-15);
  EXPECT_NEAR(right.position.y(), h, 1e-15);  // counter-clockwise, perpendicular to the ray
  EXPECT_NEAR(right.bearing, alpha, 1e-15);
  EXPECT_NEAR(right.range, 2.0 / std::cos(alpha), 1e-15);  // right angle at p_s
  EXPECT_EQ(right.velocity, Vec2(0.1, 0.2));                // translates with the edge
  const GapPoint left = inflate_point(pt(2.0, 0.0), Side::Left, 0.3);
  EXPECT_NEAR(left.position.y(), -h, 1e-15);  // clockwise
  EXPECT_NEAR(left.bearing, -alpha, 1e-15);
  // The ray through the inflated point is tangent to the r_infl circle about p_s.
  const Vec2 ray = right.position.normalized();
  EXPECT_NEAR(std::abs(cross(ray, Vec2(2.0, 0.0))), 0.3, 1e-14);
}

TEST(Inflation, RefusesPointsWithinInflatedRadius) {
  EXPECT_THROW(inflate_point(pt(0.3, 0.0), Side::Right, 0.3), InvalidInput);
  EXPECT_THROW(inflate_point(pt(0.1, 1.0), Side::Left, 0.3), InvalidInput);
}

TEST(Inflation, GapSidesMoveInwardByAlpha) {
  const Gap g = gap(pt(2.0, -0.5, {0.3, 0.0}), pt(1.0, 0.5, {0.0, -0.2}));
  ManipulatedGap m;
  ASSERT_FALSE(inflate_gap(g, ManipulationConfig{}, m));
  const double a_r = std::asin(0.3 / 2.0), a_l = std::asin(0.3 / 1.0);
  EXPECT_NEAR(m.gap.right().bearing, -0.5 + a_r, 1e-14);
  EXPECT_NEAR(m.gap.left().bearing, 0.5 - a_l, 1e-14);
  EXPECT_NEAR(m.gap.right().range, 2.0 / std::cos(a_r), 1e-14);
  EXPECT_NEAR(m.gap.left().range, 1.0 / std::cos(a_l), 1e-14);
  EXPECT_NEAR(m.inflation_angle[0], a_r, 1e-15);
  EXPECT_NEAR(m.inflation_angle[1], a_l, 1e-15);
  EXPECT_EQ(m.gap.right().velocity, Vec2(0.3, 0.0));
  EXPECT_EQ(m.gap.left().velocity, Vec2(0.0, -0.2));
  EXPECT_FALSE(m.reduced);
}

TEST(Inflation, MirroredGapGivesMirroredResult) {
  const Gap g = gap(pt(2.0, -0.4, {0.3, 0.1}), pt(1.2, 0.9, {-0.1, -0.2}));
  ManipulatedGap a, b;
  ASSERT_FALSE(inflate_gap(g, ManipulationConfig{}, a));
  ASSERT_FALSE(inflate_gap(mirror(g), ManipulationConfig{}, b));
  expect_point_near(b.gap.right(), mirror(a.gap.left()));
  expect_point_near(b.gap.left(), mirror(a.gap.right()));
}

TEST(Inflation, UninflatableGapsAreDroppedWithReasons) {
  const std::vector<Gap> gaps = {
      gap(pt(0.25, -0.5), pt(2.0, 0.5)),  // right point inside r_infl
      gap(pt(2.0, -0.1), pt(2.0, 0.1)),   // 0.2 rad < 2 asin(0.15) = 0.301: sides cross
      gap(pt(2.0, -0.5), pt(2.0, 0.5)),   // fine
  };
  const ManipulationResult r = manipulate_gaps(gaps, {}, ManipulationConfig{});
  ASSERT_EQ(r.gaps.size(), 1u);
  EXPECT_EQ(r.gaps[0].source, 2u);
  ASSERT_EQ(r.dropped.size(), 2u);
  EXPECT_EQ(r.dropped[0].source, 0u);
  EXPECT_EQ(r.dropped[0].reason, DropReason::PointTooClose);
  EXPECT_EQ(r.dropped[1].source, 1u);
  EXPECT_EQ(r.dropped[1].reason, DropReason::SidesCross);
  EXPECT_NE(r.dropped[1].detail.find("sides_cross"), std::string::npos);
  for (Side s : kSides) EXPECT_TRUE(r.gaps[0].gap.point(s).position.allFinite());
  // Exactly at the limit r = r_infl (alpha = pi/2, h infinite): dropped, not NaN.
  EXPECT_EQ(manipulate_gaps({gap(pt(0.3, -1.0), pt(2.0, 1.0))}, {}, {}).dropped.size(), 1u);
}

TEST(Inflation, RangesJustAboveInflatedRadiusNeverBlowUp) {
  // Property over ranges just above r_infl = 0.3 m: h = r_infl / cos(alpha) grows without
  // bound as ||p_s|| -> r_infl (0.3001 m gives h = 11.6 m). Every gap that manipulation keeps
  // has its inflated points within r_infl / cos(max_inflation_angle) of the real ones
  // (2.92 r_infl at the default 70 deg); the others are dropped, with their reason.
  std::mt19937 rng(20261217);
  std::uniform_real_distribution<double> bearing(-0.6, 0.6), log_excess(-9.0, 0.0);
  const double r_infl = ManipulationConfig{}.inflated_radius();
  const double h_max = r_infl / std::cos(ManipulationConfig{}.max_inflation_angle);
  int kept = 0, dropped = 0;
  for (int i = 0; i < 2000; ++i) {
    // One side just above r_infl (excess 1e-9 .. 1 times r_infl), the other at 2 m.
    const double r = r_infl * (1.0 + std::pow(10.0, log_excess(rng)));
    const Side near = i % 2 == 0 ? Side::Right : Side::Left;
    const double b = bearing(rng);
    const GapPoint close = pt(r, near == Side::Right ? b - 1.5 : b + 1.5);
    const GapPoint far = pt(2.0, near == Side::Right ? b + 1.5 : b - 1.5);
    const Gap g = near == Side::Right ? gap(close, far) : gap(far, close);
    const ManipulationResult res = manipulate_gaps({g}, {}, ManipulationConfig{});
    ASSERT_EQ(res.gaps.size() + res.dropped.size(), 1u);
    if (!res.dropped.empty()) {
      ++dropped;
      EXPECT_EQ(res.dropped[0].reason, DropReason::InflationDegenerate) << "range " << r;
      EXPECT_NE(res.dropped[0].detail.find("inflation_degenerate"), std::string::npos);
      EXPECT_GT(r_infl / r, std::sin(ManipulationConfig{}.max_inflation_angle));
      continue;
    }
    ++kept;
    for (Side s : kSides) {
      const Vec2 inflated = res.gaps[0].gap.point(s).position;
      ASSERT_TRUE(inflated.allFinite()) << "range " << r;
      // Reduction may rotate the point about the robot: compare ranges, not positions.
      const double offset = (inflate_point(g.point(s), s, r_infl).position - g.point(s).position).norm();
      EXPECT_LE(offset, h_max + 1e-12) << "side " << static_cast<int>(s) << " range " << r
                                       << " m: inflated " << inflated.norm() << " m from the robot";
    }
  }
  // Both outcomes occur over these ranges (alpha = 70 deg at r = 0.3193 m).
  EXPECT_GT(kept, 0);
  EXPECT_GT(dropped, 0);
}

TEST(Reduction, ReflexGapReducedToConvexSpanAboutItsMiddle) {
  // Right at -2, left at +2 rad (span 4 rad through 0), both at 2 m.
  const Gap g = gap(pt(2.0, -2.0, {0.1, 0.0}), pt(2.0, 2.0));
  ManipulatedGap m;
  ASSERT_FALSE(inflate_gap(g, ManipulationConfig{}, m));
  const double a = std::asin(0.15);
  const double cut = 0.5 * (4.0 - 2.0 * a - 3.0);
  EXPECT_TRUE(m.reduced);
  EXPECT_NEAR(m.reduction_angle[0], cut, 1e-14);
  EXPECT_NEAR(m.reduction_angle[1], cut, 1e-14);
  EXPECT_NEAR(m.gap.right().bearing, -1.5, 1e-14);
  EXPECT_NEAR(m.gap.left().bearing, 1.5, 1e-14);
  EXPECT_NEAR(m.gap.angular_span(), 3.0, 1e-14);
  // Rigid rotation of the state: range kept, velocity rotated with the point.
  EXPECT_NEAR(m.gap.right().range, 2.0 / std::cos(a), 1e-14);
  EXPECT_NEAR((m.gap.right().velocity - rotation(cut) * Vec2(0.1, 0.0)).norm(), 0.0, 1e-15);
}

TEST(Reduction, WindowFollowsPreferredBearingAndStaysInTheGap) {
  const Gap g = gap(pt(2.0, -2.0), pt(2.0, 2.0));
  const double a = std::asin(0.15);
  ManipulatedGap m;
  ASSERT_FALSE(inflate_gap(g, ManipulationConfig{}, m, 1.5));
  // Centre 1.5 would put the window's left end beyond the inflated left side: clamped.
  EXPECT_NEAR(m.reduction_angle[1], 0.0, 1e-14);
  EXPECT_NEAR(m.gap.left().bearing, 2.0 - a, 1e-14);
  EXPECT_NEAR(m.gap.right().bearing, 2.0 - a - 3.0, 1e-14);
  ASSERT_FALSE(inflate_gap(g, ManipulationConfig{}, m, 0.2));
  EXPECT_NEAR(m.gap.right().bearing, 0.2 - 1.5, 1e-14);
  EXPECT_NEAR(m.gap.left().bearing, 0.2 + 1.5, 1e-14);
  // Behind the robot, nearer the right side (-2.5 is 0.5 past -2, 1.78 from +2).
  ASSERT_FALSE(inflate_gap(g, ManipulationConfig{}, m, -2.5));
  EXPECT_NEAR(m.gap.right().bearing, -2.0 + a, 1e-14);
}

TEST(Reduction, ReflexWindowAvoidsInflatedPointReachedRoundTheBack) {
  // Right point close (0.5 m: alpha_r = asin(0.6) ~ 0.64), left just clockwise of it at 3 m:
  // the gap goes almost all the way round, and its far end reaches the right point's extent.
  const Gap g = gap(pt(0.5, 0.0), pt(3.0, -0.1));
  const double a_r = std::asin(0.6);
  for (double pref : {-0.3, -0.7, 0.0, 3.0}) {
    ManipulatedGap m;
    ASSERT_FALSE(inflate_gap(g, ManipulationConfig{}, m, pref));
    EXPECT_TRUE(m.reduced);
    // Every bearing of the window clears the right point's angular extent [-a_r, a_r].
    const double start = ccw(a_r, m.gap.right().bearing);
    const double end = start + m.gap.angular_span();
    EXPECT_GE(start, -1e-12);
    EXPECT_LE(end, kTwoPi - 2.0 * a_r + 1e-12) << "preferred " << pref;
    EXPECT_LE(m.gap.angular_span(), 3.0 + 1e-12);
  }
}

TEST(Reduction, FullCircleGapFacesAwayFromItsOnlyPoint) {
  const Gap g = gap(pt(2.0, kPi - 1e-9), pt(2.0, kPi - 1e-9));  // one return behind the robot
  ManipulatedGap m;
  ASSERT_FALSE(inflate_gap(g, ManipulationConfig{}, m));
  EXPECT_NEAR(m.gap.angular_span(), 3.0, 1e-9);
  EXPECT_NEAR(wrap_angle(0.5 * (m.gap.right().bearing + m.gap.left().bearing)), 0.0, 1e-8);
}

TEST(Reduction, ReducedGapIsAFixedSubWindowOverTime) {
  // Rigid rotation about the robot keeps bearing rates: the reduced right bearing stays
  // reduction_angle ahead of the inflated right point's at every time.
  const Gap g = gap(pt(1.5, -2.2, {0.4, -0.3}), pt(2.5, 2.1, {-0.2, 0.5}));
  ManipulatedGap m;
  ASSERT_FALSE(inflate_gap(g, ManipulationConfig{}, m));
  ASSERT_TRUE(m.reduced);
  const GapPoint infl = inflate_point(g.right(), Side::Right, 0.3);
  for (double t : {0.0, 0.5, 1.7}) {
    const Vec2 a = infl.position + infl.velocity * t;
    const Vec2 b = m.gap.right().position + m.gap.right().velocity * t;
    EXPECT_NEAR(wrap_angle(bearing_of(b) - bearing_of(a)), m.reduction_angle[0], 1e-12);
    EXPECT_NEAR(b.norm(), a.norm(), 1e-12);
  }
}

TEST(RadialConversion, FarPointPivotsAboutNearPoint) {
  const Gap g = gap(pt(1.0, 0.0, {0.2, 0.1}), pt(3.0, 0.05, {-0.5, 0.0}), GapKind::Radial);
  Gap c = g;
  ASSERT_TRUE(convert_radial_gap(c, ManipulationConfig{}));
  EXPECT_EQ(c.kind, GapKind::Swept);
  expect_point_near(c.right(), g.right());  // the pivot does not move
  const Vec2 expected = g.right().position + rotation(1.0) * (g.left().position - g.right().position);
  EXPECT_NEAR((c.left().position - expected).norm(), 0.0, 1e-14);
  EXPECT_NEAR(c.left().range, expected.norm(), 1e-14);
  EXPECT_GT(c.angular_span(), g.angular_span());  // turned outward: radial -> swept
  EXPECT_EQ(c.left().velocity, Vec2(0.2, 0.1));   // rigid with the pivot
  // Swept gaps are left alone.
  Gap s = gap(pt(1.0, 0.0), pt(3.0, 0.05));
  EXPECT_FALSE(convert_radial_gap(s, ManipulationConfig{}));
}

TEST(RadialConversion, MirroredGapGivesMirroredResult) {
  const Gap g = gap(pt(1.0, 0.0, {0.2, 0.1}), pt(3.0, 0.05), GapKind::Radial);
  Gap a = g, b = mirror(g);  // near point becomes the Left one
  ASSERT_TRUE(convert_radial_gap(a, ManipulationConfig{}));
  ASSERT_TRUE(convert_radial_gap(b, ManipulationConfig{}));
  expect_point_near(b.right(), mirror(a.left()), 1e-14);
  expect_point_near(b.left(), mirror(a.right()), 1e-14);
}

TEST(RadialConversion, ScanPullsMovedPointIntoFreeSpace) {
  // 360 beams; an obstacle at 1.5 m between the old far bearing and the pivoted one.
  LaserScan raw;
  raw.angle_min = -kPi;
  raw.angle_increment = kTwoPi / 360;
  raw.range_min = 0.05;
  raw.range_max = 10.0;
  raw.ranges.assign(360, 3.0);
  for (std::size_t i = 0; i < 360; ++i) {
    const double b = raw.angle_min + i * raw.angle_increment;
    if (b > 0.3 && b < 0.4) raw.ranges[i] = 1.5;
  }
  const PolarScan scan(raw);
  const Gap g = gap(pt(1.0, 0.0), pt(3.0, 0.05), GapKind::Radial);
  Gap c = g;
  ASSERT_TRUE(convert_radial_gap(c, ManipulationConfig{}, &scan));
  const Vec2 rotated = g.right().position + rotation(1.0) * (g.left().position - g.right().position);
  EXPECT_NEAR(c.left().range, 1.5, 1e-12);
  EXPECT_NEAR(c.left().bearing, bearing_of(rotated), 1e-12);
  EXPECT_EQ(c.left().beam, static_cast<std::size_t>(scan.beam_at(bearing_of(rotated))));
}

TEST(RadialConversion, PointsOnUngapsAreNotMoved) {
  const std::vector<Gap> gaps = {gap(pt(1.0, 0.0), pt(3.0, 0.05), GapKind::Radial),
                                 gap(pt(3.0, 1.0), pt(3.0, 1.5))};
  Ungap u;  // the far (left) point of gap 0 and the right point of gap 1
  u.points = {GapPointRef{0, Side::Left}, GapPointRef{1, Side::Right}};
  ManipulationConfig c;
  const ManipulationResult with = manipulate_gaps(gaps, {u}, c);
  const ManipulationResult without = manipulate_gaps(gaps, {}, c);
  // Left radial, the 0.05 rad gap cannot fit the inflated robot and is dropped...
  ASSERT_EQ(with.dropped.size(), 1u);
  EXPECT_EQ(with.dropped[0].source, 0u);
  EXPECT_EQ(with.dropped[0].reason, DropReason::SidesCross);
  // ...converted, it opens to a swept gap that can.
  ASSERT_EQ(without.gaps.size(), 2u);
  EXPECT_EQ(without.gaps[0].source, 0u);
  EXPECT_TRUE(without.gaps[0].converted);
  EXPECT_EQ(without.gaps[0].gap.kind, GapKind::Swept);
  EXPECT_FALSE(without.gaps[1].converted);
  // A point that carries its ungap id is attached too.
  std::vector<Gap> tagged = gaps;
  tagged[0].left().ungap_id = 0;
  EXPECT_EQ(manipulate_gaps(tagged, {}, c).dropped.size(), 1u);
}
