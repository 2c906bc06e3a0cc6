// MovingObstacles: the clearance of a trajectory to the moving points of the propagated
// scans (early evasion). Expected values are derived by hand from the scene.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "dynamic_gap/moving_clearance.hpp"
#include "dynamic_gap/scan.hpp"
#include "dynamic_gap/scan_propagation.hpp"
#include "gap_factories.hpp"
#include "synthetic_scene.hpp"

using namespace dynamic_gap;
using dynamic_gap::testing::at_beam;

namespace {
constexpr double kDeg = kPi / 180.0;

/// 360 one-degree beams from -180 deg; an obstacle at 2 m over beams 175..185 (ahead,
/// bearings -5..+5 deg) and a wall at 3 m over beams 260..280 (to the left).
PolarScan scene() {
  std::vector<double> r(360, std::numeric_limits<double>::infinity());
  for (int i = 175; i <= 185; ++i) r[static_cast<std::size_t>(i)] = 2.0;
  for (int i = 260; i <= 280; ++i) r[static_cast<std::size_t>(i)] = 3.0;
  return PolarScan(LaserScan{-kPi, kDeg, 0.05, 5.0, r});
}

ScanPropagationConfig one_second_steps() {
  ScanPropagationConfig c;
  c.step = 1.0;
  c.horizon = 2.0;
  return c;
}

/// scene()'s obstacle (its edge beams 175 and 185) moving at `velocity`, propagated over
/// one-second steps.
PropagatedScans obstacle_moving(const PolarScan& scan, const Vec2& velocity) {
  return propagate_scan(scan, {at_beam(scan, 175, velocity), at_beam(scan, 185, velocity)}, one_second_steps());
}

/// The robot standing at `p` for 2 s, one pose a second.
Trajectory standing_at(const Vec2& p) {
  Trajectory t;
  for (double time : {0.0, 1.0, 2.0}) t.points.push_back({time, p, 0.0, Vec2::Zero()});
  return t;
}
}  // namespace

TEST(MovingObstacles, OnlyPointsFasterThanTheThresholdCount) {
  const PolarScan scan = scene();
  const Vec2 toward(-0.5, 0.0);  // the obstacle walks at the robot
  const PropagatedScans scans = obstacle_moving(scan, toward);
  MovingObstacles moving;
  moving.gather(scans, 0.1);
  ASSERT_TRUE(moving.any());
  // The edge points 2 (cos 5 deg, +-sin 5 deg) move by (-0.5 t, 0): at bearings +-6.66 deg at
  // t = 1 s and +-9.96 deg at t = 2 s, the beams between filled from the segment joining
  // them: beams -5..5, -7..7 and -10..10 deg. The wall never counts.
  const std::size_t expected[] = {11, 15, 21};
  for (std::size_t k = 0; k < scans.steps(); ++k) EXPECT_EQ(moving.count(k), expected[k]) << k;
  moving.gather(scans, 0.6);  // faster than the obstacle: nothing moves
  EXPECT_FALSE(moving.any());
  EXPECT_EQ(moving.clearance(standing_at(Vec2::Zero())), std::numeric_limits<double>::infinity());
}

TEST(MovingObstacles, ClearanceIsTheNearestMovingPointOverPosesAfterTheFirst) {
  const PolarScan scan = scene();
  const Vec2 toward(-0.5, 0.0);
  const PropagatedScans scans = obstacle_moving(scan, toward);
  MovingObstacles moving;
  moving.gather(scans, 0.1);
  // Standing at the origin: the obstacle's nearest point (beam 180, straight ahead) is at
  // 2 - 0.5 t: 1.5 m at t = 1 s, 1.0 m at t = 2 s. Pose 0 (t = 0, 2 m) does not count.
  EXPECT_NEAR(moving.clearance(standing_at(Vec2::Zero())), 1.0, 1e-9);
  // Standing 1 m to the right of the origin, the nearest is the right edge point at t = 2 s,
  // 2 (cos 5 deg, -sin 5 deg) + (-1, 0) = (0.9924, -0.1743).
  const Vec2 edge = 2.0 * Vec2(std::cos(5.0 * kDeg), -std::sin(5.0 * kDeg)) + Vec2(-1.0, 0.0);
  EXPECT_NEAR(moving.clearance(standing_at(Vec2(0.0, -1.0))), (edge - Vec2(0.0, -1.0)).norm(), 1e-9);
  // A trajectory of one pose has no pose after the first.
  Trajectory now;
  now.points.push_back({0.0, Vec2::Zero(), 0.0, Vec2::Zero()});
  EXPECT_EQ(moving.clearance(now), std::numeric_limits<double>::infinity());
}

TEST(MovingObstacles, AStaticSceneHasNoMovingPoints) {
  const PolarScan scan = scene();
  const PropagatedScans scans = propagate_scan(scan, {}, one_second_steps());
  MovingObstacles moving;
  moving.gather(scans, 0.1);
  EXPECT_FALSE(moving.any());
}

TEST(MovingObstacles, SomeoneWalkingAwayOrAlongsideIsNoThreat) {
  const PolarScan scan = scene();
  MovingObstacles moving;
  // Walking away at 0.5 m/s: never nearer than 2 m, and not toward the robot: no clearance.
  const Vec2 away(0.5, 0.0);
  const PropagatedScans receding = obstacle_moving(scan, away);
  moving.gather(receding, 0.1);
  ASSERT_TRUE(moving.any());
  EXPECT_EQ(moving.clearance(standing_at(Vec2::Zero())), std::numeric_limits<double>::infinity());
  // Crossing to the left at 0.5 m/s (across the line of sight): toward the origin at
  // 0.5 sin(angle of the point right of the line) < 0.1 m/s for all its points, no threat;
  // seen from a pose 1 m to its left, the crossing points walk at it.
  const Vec2 left(0.0, 0.5);
  const PropagatedScans crossing = obstacle_moving(scan, left);
  moving.gather(crossing, 0.1);
  ASSERT_TRUE(moving.any());
  EXPECT_EQ(moving.clearance(standing_at(Vec2::Zero())), std::numeric_limits<double>::infinity());
  EXPECT_LT(moving.clearance(standing_at(Vec2(2.0, 2.0))), 2.0);
}

TEST(MovingObstacles, APersonPassingThroughBetweenSamplesIsNoClearance) {
  // A pole (r = 0.05) walks down through the standing robot at 1.6 m/s: centre
  // (0, 1.2 - 1.6 t), over the robot at t = 0.75, between the samples of 0.5 s steps. At
  // t = 0.5 its near side is 0.35 m away and walking at the robot; at t = 1 it is 0.35 m past,
  // walking away (no threat). Its points pass within 0.05 m (their offsets across the line).
  const PolarScan scan(dynamic_gap::testing::Scene{{{{0.0, 1.2}, 0.05}}, {}}.full_scan(1440));
  const PropagatedScans scans =
      propagate_scan(scan, dynamic_gap::testing::run_edges(scan, {0.0, -1.6}), ScanPropagationConfig{});
  MovingObstacles moving;
  moving.gather(scans, 0.1);
  Trajectory standing;
  for (int k = 0; k <= 4; ++k) standing.points.push_back({0.5 * k, Vec2::Zero(), 0.0, Vec2::Zero()});
  EXPECT_LE(moving.clearance(standing), 0.05);
  // Looking no further than the first sample, only the approach to it counts: 0.35 m.
  EXPECT_NEAR(moving.clearance(standing, 0.5), 0.35, 0.01);
}

namespace {
/// Standing at `p` from `from` seconds (driving there before at 1 m/s from the origin, if
/// elsewhere) until t = 2 s, one pose a second.
Trajectory stopping_at(const Vec2& p, double from) {
  Trajectory t;
  for (double time : {0.0, 1.0, 2.0}) {
    const bool stopped = time >= from;
    const Vec2 at = stopped ? p : Vec2(p * (time / from));
    t.points.push_back({time, at, 0.0, stopped ? Vec2::Zero() : Vec2(p / from)});
  }
  return t;
}
}  // namespace

TEST(MovingObstacles, AtRestTheClearanceIsHowNearPeopleWalkOnPastWhereTheRobotStops) {
  // The obstacle of scene() walks at the robot at 0.5 m/s along x: its points at bearing
  // th in -5..5 deg keep their lateral offset 2 sin th. A robot that stops on that line
  // (1 m back, at (-1, 0)) is walked into: beam 180's point comes to 0. One that stops 0.6 m
  // aside keeps 0.6 - 2 sin 5 deg = 0.4257 m from the nearest point's line, reached at
  // x = 0 at t = 2 cos 5 deg / 0.5 = 3.98 s: within the stop plus a 5 s wait, not within
  // a 1 s one (then the nearest, at t = 3 s, is the point at bearing 5 deg, 2 cos 5 deg -
  // 1.5 = 0.4924 m ahead and 0.4257 m across).
  const PolarScan scan = scene();
  const Vec2 toward(-0.5, 0.0);
  const PropagatedScans scans = obstacle_moving(scan, toward);
  MovingObstacles moving;
  moving.gather(scans, 0.1);
  const double offset = 2.0 * std::sin(5.0 * kDeg);
  EXPECT_NEAR(moving.clearance_at_rest(standing_at(Vec2(-1.0, 0.0)), 5.0), 0.0, 1e-9);
  EXPECT_NEAR(moving.clearance_at_rest(standing_at(Vec2(0.0, 0.6)), 5.0), 0.6 - offset, 1e-9);
  EXPECT_NEAR(moving.clearance_at_rest(standing_at(Vec2(0.0, 0.6)), 1.0),
              std::hypot(2.0 * std::cos(5.0 * kDeg) - 1.5, 0.6 - offset), 1e-9);
  // What tells the two apart: driving back, the robot keeps the obstacle farther over the
  // trajectory itself than stepping aside does.
  EXPECT_GT(moving.clearance(stopping_at(Vec2(-1.0, 0.0), 1.0)), moving.clearance(stopping_at(Vec2(0.0, 0.6), 1.0)));
  EXPECT_LT(moving.clearance_at_rest(stopping_at(Vec2(-1.0, 0.0), 1.0), 5.0),
            moving.clearance_at_rest(stopping_at(Vec2(0.0, 0.6), 1.0), 5.0));
  // Behind the obstacle (walking away from where the robot stops) nothing counts.
  EXPECT_EQ(moving.clearance_at_rest(standing_at(Vec2(3.0, 0.0)), 5.0), std::numeric_limits<double>::infinity());
  // A trajectory still driving back at its end (at (-2, 0) at t = 2, 1 m/s) is left there:
  // beam 180's point, at 2 - 0.5 t, is 0.5 m short of it at t = 7 and walks through it at 8.
  Trajectory driving;
  for (double time : {0.0, 1.0, 2.0}) driving.points.push_back({time, Vec2(-time, 0.0), 0.0, Vec2(-1.0, 0.0)});
  EXPECT_NEAR(moving.clearance_at_rest(driving, 5.0), 0.5, 1e-9);
  EXPECT_NEAR(moving.clearance_at_rest(driving, 7.0), 0.0, 1e-9);
}

TEST(MovingObstacles, AtRestCountsFromWhereTheRobotStopsNotFromTheTrajectorysEnd) {
  // Walking at 1.5 m/s, the obstacle passes x = 0 at t = 2 cos th / 1.5, 1.33 s: after a
  // robot driving 0.6 m aside stops there at t = 1, before the trajectory's end at t = 2,
  // by when it walks away from it. Counted from the stop: 0.6 - 2 sin 5 deg, to within the
  // centimetre by which L_1's whole-degree beams sample the moved obstacle's edge (at
  // bearing 19.5 deg, the outermost beam at 19 deg).
  const PolarScan scan = scene();
  const Vec2 toward(-1.5, 0.0);
  const PropagatedScans scans = obstacle_moving(scan, toward);
  MovingObstacles moving;
  moving.gather(scans, 0.1);
  EXPECT_NEAR(moving.clearance_at_rest(stopping_at(Vec2(0.0, 0.6), 1.0), 5.0), 0.6 - 2.0 * std::sin(5.0 * kDeg),
              0.01);
}
