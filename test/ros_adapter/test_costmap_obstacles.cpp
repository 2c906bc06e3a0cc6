// Costmap lethal cells -> points -> merged scan (costmap_obstacles.hpp), and the merge inside
// PlanningCycle. Expected values are worked out by hand from the cell and beam geometry.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "dynamic_gap_ros/costmap_obstacles.hpp"
#include "dynamic_gap_ros/planning_cycle.hpp"

using namespace dynamic_gap_ros;
using dynamic_gap::Vec2;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// Four beams around the robot: -pi (behind), -pi/2 (right), 0 (ahead), pi/2 (left).
dynamic_gap::LaserScan four_beams(double behind, double right, double ahead, double left) {
  dynamic_gap::LaserScan s;
  s.angle_min = -M_PI;
  s.angle_increment = M_PI / 2;
  s.range_min = 0.1;
  s.range_max = 5.0;
  s.ranges = {behind, right, ahead, left};
  return s;
}

}  // namespace

TEST(CostmapObstacles, OnlyLethalCellsBecomeTheirCentres) {
  CostmapCells c;
  c.size_x = 4;
  c.size_y = 3;
  c.resolution = 0.5;
  c.origin_x = -1.0;
  c.origin_y = -1.0;
  c.cost.assign(12, 0);
  c.cost[0 * 4 + 1] = 254;  // cell (1, 0): centre (-1 + 1.5 * 0.5, -1 + 0.5 * 0.5) = (-0.25, -0.75)
  c.cost[2 * 4 + 3] = 254;  // cell (3, 2): centre (0.75, 0.25)
  c.cost[1 * 4 + 0] = 253;  // inscribed inflation: not an obstacle point
  c.cost[1 * 4 + 1] = 255;  // no information: not an obstacle point
  const std::vector<Vec2> all = lethal_points(c, Vec2::Zero(), 10.0);
  ASSERT_EQ(all.size(), 2u);
  EXPECT_DOUBLE_EQ(all[0].x(), -0.25);
  EXPECT_DOUBLE_EQ(all[0].y(), -0.75);
  EXPECT_DOUBLE_EQ(all[1].x(), 0.75);
  EXPECT_DOUBLE_EQ(all[1].y(), 0.25);
  // |(0.75, 0.25)| = 0.79, |(-0.25, -0.75)| = 0.79: a 0.7 m radius keeps neither, about
  // (0.75, 0.25) keeps that one only
  EXPECT_TRUE(lethal_points(c, Vec2::Zero(), 0.7).empty());
  EXPECT_EQ(lethal_points(c, Vec2(0.75, 0.25), 0.1).size(), 1u);
  c.cost.pop_back();  // size mismatch: nothing, not garbage
  EXPECT_TRUE(lethal_points(c, Vec2::Zero(), 10.0).empty());
}

TEST(CostmapObstacles, PointsReplaceFartherReadingsOnTheirBeam) {
  const dynamic_gap::LaserScan scan = four_beams(kInf, 2.0, 3.0, std::nan(""));
  const dynamic_gap::LaserScan m = merge_points(scan,
                                                {Vec2(1.0, 0.0),     // ahead, 1 m < 3 m - 0.1: replaces
                                                 Vec2(0.0, -1.95),   // right, 1.95 m: within the margin of 2 m
                                                 Vec2(-2.0, 0.0),    // behind: a no-return becomes 2 m
                                                 Vec2(0.0, 2.0),     // left: NaN stays unknown
                                                 Vec2(0.05, 0.0),    // nearer than range_min: dropped
                                                 Vec2(6.0, 0.0)},    // beyond range_max: dropped
                                                0.1);
  EXPECT_DOUBLE_EQ(m.ranges[2], 1.0);
  EXPECT_DOUBLE_EQ(m.ranges[1], 2.0);
  EXPECT_DOUBLE_EQ(m.ranges[0], 2.0);
  EXPECT_TRUE(std::isnan(m.ranges[3]));
  // a -inf (too close) reading is nearer than any point
  EXPECT_EQ(merge_points(four_beams(kInf, kInf, -kInf, kInf), {Vec2(1.0, 0.0)}, 0.1).ranges[2], -kInf);
}

TEST(CostmapObstacles, PointsOutsideTheFieldOfViewAreDropped) {
  dynamic_gap::LaserScan s;  // five beams from -0.5 to 0.5 rad
  s.angle_min = -0.5;
  s.angle_increment = 0.25;
  s.range_min = 0.1;
  s.range_max = 5.0;
  s.ranges.assign(5, kInf);
  const dynamic_gap::LaserScan m = merge_points(s, {Vec2(-1.0, 0.0), Vec2(0.0, 1.0), Vec2(std::cos(0.25), std::sin(0.25))}, 0.0);
  for (int j : {0, 1, 2, 4}) EXPECT_EQ(m.ranges[j], kInf) << j;
  EXPECT_DOUBLE_EQ(m.ranges[3], 1.0);  // bearing 0.25 = beam 3
}

// The cycle merges odometry-frame points into each scan at that scan's pose: the robot at
// (1, 0) facing +y sees the odometry point (1, 2) 2 m straight ahead.
TEST(CostmapObstacles, PlanningCycleMergesAtTheScansPose) {
  SnapshotBuffer buffer(0.5, 0.5);
  PlanningCycle cycle(dynamic_gap::PlannerConfig{}, buffer);
  cycle.set_obstacle_points({Vec2(1.0, 2.0)}, 0.05);
  StampedOdometry o;
  o.odom.pose.position = Vec2(1.0, 0.0);
  o.odom.pose.yaw = M_PI / 2;
  o.stamp = 1.0;
  buffer.offer_odometry(o);
  buffer.offer_scan({four_beams(kInf, kInf, kInf, kInf), 1.0});
  ASSERT_EQ(cycle.perceive_pending(), 1u);
  ASSERT_TRUE(cycle.perceived_scan());
  const std::vector<double>& r = cycle.perceived_scan()->scan.ranges;
  EXPECT_NEAR(r[2], 2.0, 1e-12);
  EXPECT_EQ(r[0], kInf);
  EXPECT_EQ(r[1], kInf);
  EXPECT_EQ(r[3], kInf);
}

// What merge_points leaves out within range_max becomes the planner's remembered obstacles:
// a point behind a partial field of view, one on a NaN beam, one nearer than range_min.
TEST(CostmapObstacles, UnmergedPointsAreThoseTheScanCannotHold) {
  dynamic_gap::LaserScan s;  // five beams from -0.5 to 0.5 rad; beam 1 (-0.25 rad) is NaN
  s.angle_min = -0.5;
  s.angle_increment = 0.25;
  s.range_min = 0.1;
  s.range_max = 5.0;
  s.ranges.assign(5, kInf);
  s.ranges[1] = std::nan("");
  const Vec2 behind(-1.0, 0.0), on_nan(2.0 * std::cos(-0.25), 2.0 * std::sin(-0.25)), too_near(0.05, 0.0);
  const Vec2 seen(1.0, 0.0), beyond(-6.0, 0.0);
  const std::vector<Vec2> u = unmerged_points(s, {behind, on_nan, too_near, seen, beyond});
  ASSERT_EQ(u.size(), 3u);
  EXPECT_EQ(u[0], behind);
  EXPECT_EQ(u[1], on_nan);
  EXPECT_EQ(u[2], too_near);
  const dynamic_gap::LaserScan m = merge_points(s, {behind, on_nan, too_near, seen, beyond}, 0.0);
  EXPECT_DOUBLE_EQ(m.ranges[2], 1.0);  // only `seen` is merged
  EXPECT_TRUE(std::isnan(m.ranges[1]));
}

// Behind a 58 degree camera the costmap is the only memory: a lethal wall between the robot
// and a goal behind it stops the cycle's plan back to the goal (without the wall it backs up).
TEST(CostmapObstacles, PlanningCycleAvoidsRememberedPointsBehindTheCamera) {
  dynamic_gap::LaserScan camera;
  const double fov = 58.0 * M_PI / 180.0;
  camera.angle_min = -0.5 * fov;
  camera.angle_increment = fov / 63.0;
  camera.range_min = 0.45;
  camera.range_max = 5.0;
  camera.ranges.assign(64, kInf);
  auto plan_back = [&](bool wall) {
    SnapshotBuffer buffer(0.5, 0.5);
    PlanningCycle cycle(dynamic_gap::PlannerConfig{}, buffer);
    std::vector<Vec2> cells;
    if (wall) {
      for (int k = -20; k <= 20; ++k) cells.emplace_back(-1.0, 0.05 * k);
    }
    cycle.set_obstacle_points(cells, 0.05);
    StampedOdometry o;
    o.stamp = 1.0;
    buffer.offer_odometry(o);
    buffer.offer_scan({camera, 1.0});
    buffer.set_path({{Vec2(-0.5, 0.0), Vec2(-1.0, 0.0), Vec2(-2.0, 0.0)}, 1.0});
    EXPECT_EQ(cycle.perceive_pending(), 1u);
    return cycle.plan(1.0);
  };
  const CycleResult open = plan_back(false);
  ASSERT_TRUE(open.planned) << open.reason;
  EXPECT_LT(open.command.linear_velocity.x(), 0.0) << open.reason;
  const CycleResult walled = plan_back(true);
  ASSERT_TRUE(walled.planned) << walled.reason;
  EXPECT_GE(walled.command.linear_velocity.x(), -1e-9) << walled.reason;
}
