// PlanningCycle: the node's and plugin's cycle on buffered data, without ROS: refusals for
// missing or stale data, a real plan on good data, a safe stop on a NaN-only scan.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "dynamic_gap_ros/planning_cycle.hpp"
#include "synthetic_scene.hpp"

using namespace dynamic_gap_ros;
using dynamic_gap::Vec2;

namespace {

dynamic_gap::LaserScan room_scan() {
  dynamic_gap::testing::Scene s;
  s.segments = {{{-1.5, -2.5}, {6.5, -2.5}}, {{6.5, -2.5}, {6.5, 2.5}}, {{6.5, 2.5}, {-1.5, 2.5}},
                {{-1.5, 2.5}, {-1.5, -2.5}}};
  return s.full_scan(512);
}

StampedOdometry still(double t) {
  StampedOdometry o;
  o.stamp = t;
  return o;
}

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

}  // namespace

TEST(PlanningCycle, RefusesUntilEverythingArrivedThenDrives) {
  SnapshotBuffer buffer(0.5, 0.5);
  PlanningCycle cycle(dynamic_gap::PlannerConfig{}, buffer);
  CycleResult r = cycle.plan(0.0);
  EXPECT_FALSE(r.planned);
  EXPECT_EQ(r.summary(), "refused: no scan received yet");
  EXPECT_EQ(r.command.linear_velocity, Vec2::Zero());

  buffer.offer_scan({room_scan(), 1.0});
  r = cycle.plan(1.0);
  EXPECT_EQ(r.reason, "no odometry received yet");

  buffer.offer_odometry(still(1.0));
  EXPECT_EQ(cycle.perceive_pending(), 1u);
  r = cycle.plan(1.05);
  EXPECT_EQ(r.reason, "no goal or path received yet");

  buffer.set_path({{Vec2(4.0, 0.0)}, 1.0});
  r = cycle.plan(1.1);
  ASSERT_TRUE(r.planned) << r.reason;
  EXPECT_EQ(r.output.status, dynamic_gap::Status::Ok) << r.reason;
  EXPECT_TRUE(r.ok());
  EXPECT_GT(r.command.linear_velocity.x(), 0.0);
  EXPECT_EQ(r.scan_stamp, 1.0);
}

TEST(PlanningCycle, StaleScanStopsTheRobot) {
  SnapshotBuffer buffer(0.5, 0.5);
  PlanningCycle cycle(dynamic_gap::PlannerConfig{}, buffer);
  buffer.offer_scan({room_scan(), 1.0});
  buffer.offer_odometry(still(1.0));
  buffer.set_path({{Vec2(4.0, 0.0)}, 1.0});
  cycle.perceive_pending();
  ASSERT_TRUE(cycle.plan(1.2).ok());
  buffer.offer_odometry(still(2.0));  // odometry keeps coming, the laser went silent
  const CycleResult r = cycle.plan(2.0);
  EXPECT_FALSE(r.planned);
  EXPECT_TRUE(contains(r.reason, "newest scan 1 s old (scan_timeout = 0.5 s)")) << r.reason;
  EXPECT_EQ(r.command.linear_velocity, Vec2::Zero());
  EXPECT_EQ(r.command.angular_velocity, 0.0);
}

TEST(PlanningCycle, NaNOnlyScanIsASafeStopWithAReason) {
  SnapshotBuffer buffer(0.5, 0.5);
  PlanningCycle cycle(dynamic_gap::PlannerConfig{}, buffer);
  dynamic_gap::LaserScan nan_scan = room_scan();
  std::fill(nan_scan.ranges.begin(), nan_scan.ranges.end(), std::numeric_limits<double>::quiet_NaN());
  buffer.offer_scan({nan_scan, 1.0});
  buffer.offer_odometry(still(1.0));
  buffer.set_path({{Vec2(4.0, 0.0)}, 1.0});
  cycle.perceive_pending();
  const CycleResult r = cycle.plan(1.1);
  ASSERT_TRUE(r.planned);
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.output.status, dynamic_gap::Status::NoSafeTrajectory);
  EXPECT_FALSE(r.reason.empty());
  EXPECT_EQ(r.command.linear_velocity, Vec2::Zero());
}

TEST(PlanningCycle, ScanWithoutOdometryAtItsStampIsNotPerceived) {
  SnapshotBuffer buffer(0.5, 0.2);
  PlanningCycle cycle(dynamic_gap::PlannerConfig{}, buffer);
  buffer.offer_odometry(still(0.0));
  buffer.offer_scan({room_scan(), 1.0});  // odometry 1 s older than the scan
  EXPECT_EQ(cycle.perceive_pending(), 0u);
  buffer.offer_odometry(still(1.0));
  const CycleResult r = cycle.plan(1.0);
  EXPECT_FALSE(r.planned);
  EXPECT_TRUE(contains(r.reason, "not perceived")) << r.reason;
  EXPECT_TRUE(contains(r.reason, "odom_timeout")) << r.reason;
}

TEST(PlanningCycle, GoalWithinToleranceIsReachedWithAZeroCommand) {
  SnapshotBuffer buffer(0.5, 0.5);
  PlanningCycle cycle(dynamic_gap::PlannerConfig{}, buffer);
  StampedOdometry o = still(1.0);
  o.odom.pose.position = Vec2(3.9, 0.0);
  buffer.offer_scan({room_scan(), 1.0});
  buffer.offer_odometry(o);
  buffer.set_path({{Vec2(4.0, 0.05)}, 1.0});
  cycle.perceive_pending();
  const CycleResult r = cycle.plan(1.0);
  EXPECT_TRUE(r.goal_reached()) << r.summary();
  EXPECT_TRUE(r.ok());
  EXPECT_EQ(r.command.linear_velocity, Vec2::Zero());
}

TEST(PlanningCycle, ReconfigureKeepsThePerceptionUnlessTheTracksMustRestart) {
  SnapshotBuffer buffer(0.5, 0.5);
  PlanningCycle cycle(dynamic_gap::PlannerConfig{}, buffer);
  buffer.offer_scan({room_scan(), 1.0});
  buffer.offer_odometry(still(1.0));
  buffer.set_path({{Vec2(4.0, 0.0)}, 1.0});
  ASSERT_EQ(cycle.perceive_pending(), 1u);
  dynamic_gap::PlannerConfig c;
  c.scoring.terminal_weight = 2.0;
  cycle.reconfigure(c, /*restart_tracks=*/false);
  EXPECT_EQ(cycle.config().scoring.terminal_weight, 2.0);
  CycleResult r = cycle.plan(1.05);
  EXPECT_TRUE(r.planned) << r.reason;  // no new scan needed: the perception was kept
  c.perception.estimation.range_noise = 0.05;
  cycle.reconfigure(c, /*restart_tracks=*/true);
  r = cycle.plan(1.1);
  EXPECT_FALSE(r.planned);
  EXPECT_EQ(r.reason, "no scan perceived yet");
}
