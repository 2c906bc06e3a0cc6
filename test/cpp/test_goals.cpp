// Gap goal placement [paper: Gap Goal Placement]: convex combination of the side states,
// biased toward the local waypoint; ungap goals inflated inward.
#include <gtest/gtest.h>

#include <cmath>

#include "gap_factories.hpp"
#include "dynamic_gap/errors.hpp"
#include "dynamic_gap/goals.hpp"

using namespace dynamic_gap;

namespace {
GapPoint pt(double range, double bearing, Vec2 velocity = Vec2::Zero()) {
  return dynamic_gap::testing::polar_gap_point(range, bearing, velocity);
}
Gap gap(const GapPoint& right, const GapPoint& left) {
  return dynamic_gap::testing::make_gap(right, left, GapKind::Radial);
}
Vec2 mirror(const Vec2& v) { return {v.x(), -v.y()}; }
GapPoint mirror(const GapPoint& p) {
  GapPoint q = p;
  q.position = mirror(p.position);
  q.bearing = -p.bearing;
  q.velocity = mirror(p.velocity);
  return q;
}
}  // namespace

TEST(GapGoal, WithoutWaypointIsTheMidpointState) {
  const Gap g = gap(pt(2.0, -0.5, {0.2, 0.0}), pt(1.0, 0.5, {0.0, 0.4}));
  const GapGoal goal = place_gap_goal(g);
  EXPECT_DOUBLE_EQ(goal.kappa, 0.5);
  EXPECT_NEAR((goal.position - 0.5 * (g.left().position + g.right().position)).norm(), 0, 1e-15);
  EXPECT_NEAR((goal.velocity - Vec2(0.1, 0.2)).norm(), 0.0, 1e-15);
}

TEST(GapGoal, WaypointBearingHandDerived) {
  // Waypoint straight ahead; right at (2, -0.5 rad), left at (1, 0.5 rad):
  // cross(p_r, x) = 2 sin 0.5, cross(p_l, x) = -sin 0.5, kappa = 2/(2+1) = 2/3,
  // p_g = (4/3 cos 0.5, 0): on the waypoint's bearing.
  const Gap g = gap(pt(2.0, -0.5, {0.3, 0.0}), pt(1.0, 0.5, {0.0, 0.3}));
  const GapGoal goal = place_gap_goal(g, Vec2(5.0, 0.0));
  EXPECT_NEAR(goal.kappa, 2.0 / 3.0, 1e-15);
  EXPECT_NEAR(goal.position.x(), 4.0 / 3.0 * std::cos(0.5), 1e-15);
  EXPECT_NEAR(goal.position.y(), 0.0, 1e-15);
  EXPECT_NEAR((goal.velocity - Vec2(0.1, 0.2)).norm(), 0.0, 1e-15);
}

TEST(GapGoal, WaypointOutsideGapClampsToNearerSide) {
  const Gap g = gap(pt(2.0, -0.5), pt(2.0, 0.5));
  EXPECT_DOUBLE_EQ(place_gap_goal(g, polar_point(3.0, 0.9)).kappa, 1.0);
  EXPECT_DOUBLE_EQ(place_gap_goal(g, polar_point(3.0, -1.2)).kappa, 0.0);
  EXPECT_DOUBLE_EQ(place_gap_goal(g, polar_point(3.0, 2.9)).kappa, 1.0);   // behind, nearer left
  EXPECT_DOUBLE_EQ(place_gap_goal(g, polar_point(3.0, -2.9)).kappa, 0.0);  // behind, nearer right
  EXPECT_DOUBLE_EQ(place_gap_goal(g, polar_point(3.0, 0.5)).kappa, 1.0);
  EXPECT_DOUBLE_EQ(place_gap_goal(g, Vec2::Zero()).kappa, 0.5);  // no direction: midpoint
}

TEST(GapGoal, GoalStaysOnWaypointBearingInsideGap) {
  const Gap g = gap(pt(1.3, -0.9), pt(2.6, 0.7));
  for (double b = -0.85; b < 0.7; b += 0.05) {
    const GapGoal goal = place_gap_goal(g, polar_point(4.0, b));
    EXPECT_GE(goal.kappa, 0.0);
    EXPECT_LE(goal.kappa, 1.0);
    EXPECT_NEAR(bearing_of(goal.position), b, 1e-12);
  }
}

TEST(GapGoal, MirroredGapGivesMirroredGoal) {
  const Gap g = gap(pt(1.3, -0.9, {0.1, 0.3}), pt(2.6, 0.7, {-0.4, 0.1}));
  const Gap m = gap(mirror(g.left()), mirror(g.right()));
  const Vec2 wp = polar_point(4.0, 0.2);
  const GapGoal a = place_gap_goal(g, wp), b = place_gap_goal(m, mirror(wp));
  EXPECT_NEAR(b.kappa, 1.0 - a.kappa, 1e-12);
  EXPECT_NEAR((b.position - mirror(a.position)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((b.velocity - mirror(a.velocity)).norm(), 0.0, 1e-12);
}

TEST(GapGoal, NonConvexGapIsRefused) {
  EXPECT_THROW(place_gap_goal(gap(pt(2.0, -2.0), pt(2.0, 2.0))), InvalidInput);
  EXPECT_THROW(place_gap_goal(gap(pt(2.0, 1.0), pt(2.0, 1.0))), InvalidInput);
}

TEST(UngapGoal, InflatedInwardTowardTheRobot) {
  // Obstacle seen between bearings -0.125 and 0.125 at 2 m, receding at 0.5 m/s.
  const GapPoint a = pt(2.0, -0.125, {0.5, 0.0}), b = pt(2.0, 0.125, {0.5, 0.0});
  const double width = 4.0 * std::sin(0.125);
  const auto goal = place_ungap_goal(a, b, 0.3);
  ASSERT_TRUE(goal);
  EXPECT_NEAR(goal->position.x(), 2.0 * std::cos(0.125) - 0.3 - 0.5 * width, 1e-14);
  EXPECT_NEAR(goal->position.y(), 0.0, 1e-14);
  EXPECT_EQ(goal->velocity, Vec2(0.5, 0.0));
  // A person-sized disc (0.25 m) centred 2 m away: the goal clears its surface by r_infl.
  const double R = 0.25, D = 2.0, tangent = std::asin(R / D);
  const double edge = std::sqrt(D * D - R * R);
  const auto person = place_ungap_goal(pt(edge, -tangent), pt(edge, tangent), 0.3);
  ASSERT_TRUE(person);
  EXPECT_GE((person->position - Vec2(D, 0.0)).norm() - R, 0.3 - 1e-12);
}

TEST(UngapGoal, TooCloseOrNonConvexGivesNone) {
  EXPECT_FALSE(place_ungap_goal(pt(0.4, -0.3), pt(0.4, 0.3), 0.3));
  EXPECT_FALSE(place_ungap_goal(pt(2.0, -2.0), pt(2.0, 2.0), 0.3));
  EXPECT_THROW(place_ungap_goal(pt(2.0, -0.1), pt(2.0, 0.1), 0.0), InvalidInput);
}

TEST(GapGoal, TryPlaceDeclinesExactlyWherePlaceThrows) {
  // Non-convex, empty, at the robot, not finite; and convex ones with and without a waypoint.
  GapPoint at_robot = pt(1.0, 0.0);
  at_robot.position = Vec2::Zero();
  GapPoint not_finite = pt(1.0, 0.3);
  not_finite.position.x() = std::nan("");
  const Gap refused[] = {gap(pt(2.0, -2.0), pt(2.0, 2.0)), gap(pt(2.0, 1.0), pt(2.0, 1.0)),
                         gap(at_robot, pt(2.0, 0.5)), gap(pt(2.0, -0.5), not_finite)};
  for (const Gap& g : refused) {
    EXPECT_THROW(place_gap_goal(g, Vec2(3.0, 0.0)), InvalidInput);
    EXPECT_FALSE(try_place_gap_goal(g, Vec2(3.0, 0.0)).has_value());
  }
  const Gap g = gap(pt(2.0, -0.4, Vec2(0.1, 0.2)), pt(3.0, 0.6, Vec2(-0.3, 0.0)));
  for (const std::optional<Vec2>& w : {std::optional<Vec2>(), std::optional<Vec2>(Vec2(3.0, 1.0)),
                                       std::optional<Vec2>(Vec2(-1.0, -3.0))}) {
    const GapGoal expected = place_gap_goal(g, w);
    const std::optional<GapGoal> got = try_place_gap_goal(g, w);
    ASSERT_TRUE(got.has_value());
    EXPECT_EQ(got->position, expected.position);
    EXPECT_EQ(got->velocity, expected.velocity);
    EXPECT_EQ(got->kappa, expected.kappa);
  }
}
