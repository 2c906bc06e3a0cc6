// rostest (with nav_core only): dynamic_gap/DynamicGapPlanner loaded through pluginlib as
// move_base would, fed a scan of a room (laser 0.1 m ahead of the base) and odometry, given a
// plan, and asked for velocity commands: forward toward the goal 3 m ahead, true; then with
// the goal reached and the yaw off, a turn in place until isGoalReached, kept through a
// re-plan to the same goal. Then what move_base relies on: a plan whose frame tf cannot place
// fails the cycle, not setPlan; a refusal is held for refusal_patience, then handed over;
// ~global_plan is latched.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include <geometry_msgs/TransformStamped.h>
#include <costmap_2d/cost_values.h>
#include <costmap_2d/costmap_2d_ros.h>
#include <nav_core/base_local_planner.h>
#include <nav_msgs/Path.h>
#include <nav_msgs/Odometry.h>
#include <pluginlib/class_loader.hpp>
#include <ros/ros.h>
#include <sensor_msgs/LaserScan.h>
#include <std_msgs/String.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/static_transform_broadcaster.h>
#include <tf2_ros/transform_listener.h>

namespace {

/// The room x in [-1.5, 6.5], y in [-2.5, 2.5] around the base, seen by a laser at (0.1, 0).
sensor_msgs::LaserScan room_scan(const ros::Time& stamp) {
  sensor_msgs::LaserScan s;
  s.header.stamp = stamp;
  s.header.frame_id = "laser";
  s.angle_min = -M_PI;
  s.angle_increment = 2 * M_PI / 360;
  s.angle_max = s.angle_min + 359 * s.angle_increment;
  s.range_min = 0.05;
  s.range_max = 5.0;
  for (int i = 0; i < 360; ++i) {
    const double th = s.angle_min + i * s.angle_increment, c = std::cos(th), sn = std::sin(th);
    double r = std::numeric_limits<double>::infinity();
    if (c > 1e-9) r = std::min(r, (6.5 - 0.1) / c);
    if (c < -1e-9) r = std::min(r, (-1.5 - 0.1) / c);
    if (sn > 1e-9) r = std::min(r, 2.5 / sn);
    if (sn < -1e-9) r = std::min(r, -2.5 / sn);
    s.ranges.push_back(r > s.range_max ? std::numeric_limits<float>::infinity() : static_cast<float>(r));
  }
  return s;
}

nav_msgs::Odometry odometry(const ros::Time& stamp, double x, double yaw) {
  nav_msgs::Odometry o;
  o.header.stamp = stamp;
  o.header.frame_id = "odom";
  o.child_frame_id = "base_link";
  o.pose.pose.position.x = x;
  o.pose.pose.orientation.z = std::sin(yaw / 2);
  o.pose.pose.orientation.w = std::cos(yaw / 2);
  return o;
}

geometry_msgs::PoseStamped pose(double x, double yaw) {
  geometry_msgs::PoseStamped p;
  p.header.frame_id = "odom";
  p.pose.position.x = x;
  p.pose.orientation.z = std::sin(yaw / 2);
  p.pose.orientation.w = std::cos(yaw / 2);
  return p;
}

/// A planner as move_base loads it, the laser mounting in tf, scan/odometry publishers and
/// the plugin's ~status.
struct Fixture {
  ros::NodeHandle nh;
  ros::NodeHandle pnh{"~"};  // the plugins' namespaces are ~/<name>, as in move_base
  tf2_ros::Buffer tf;
  tf2_ros::TransformListener listener{tf};
  tf2_ros::StaticTransformBroadcaster broadcaster;
  geometry_msgs::TransformStamped mount;
  pluginlib::ClassLoader<nav_core::BaseLocalPlanner> loader{"nav_core", "nav_core::BaseLocalPlanner"};
  boost::shared_ptr<nav_core::BaseLocalPlanner> planner;
  ros::Publisher scan_pub, odom_pub;
  ros::Subscriber status_sub;
  std::mutex mutex;
  std::string status;

  Fixture() {
    mount.header.frame_id = "base_link";
    mount.child_frame_id = "laser";
    mount.transform.translation.x = 0.1;
    mount.transform.rotation.w = 1.0;
    broadcaster.sendTransform(mount);
    planner = loader.createInstance("dynamic_gap/DynamicGapPlanner");
    planner->initialize("DynamicGapPlanner", &tf, nullptr);
    scan_pub = nh.advertise<sensor_msgs::LaserScan>("scan", 5);
    odom_pub = nh.advertise<nav_msgs::Odometry>("odom", 5);
    status_sub = pnh.subscribe<std_msgs::String>("DynamicGapPlanner/status", 10, [this](const std_msgs::String::ConstPtr& m) {
      std::lock_guard<std::mutex> lock(mutex);
      status = m->data;
    });
    ros::Duration(1.0).sleep();  // connections and the static transform
  }
  /// Publishes odometry (at x) and the scan, waits a cycle, asks for a command.
  bool cycle(double x, const sensor_msgs::LaserScan& scan, geometry_msgs::Twist& cmd) {
    odom_pub.publish(odometry(scan.header.stamp, x, 0.0));
    scan_pub.publish(scan);
    ros::Duration(0.1).sleep();
    const bool ok = planner->computeVelocityCommands(cmd);
    ros::Duration(0.02).sleep();  // the status message comes back
    return ok;
  }
  std::string last_status() {
    std::lock_guard<std::mutex> lock(mutex);
    return status;
  }
  bool status_contains(const std::string& part) { return last_status().find(part) != std::string::npos; }
};

}  // namespace

TEST(PluginLoad, LoadsPlansAndReachesTheGoal) {
  ros::NodeHandle nh;
  tf2_ros::Buffer tf;
  tf2_ros::TransformListener listener(tf);
  tf2_ros::StaticTransformBroadcaster broadcaster;
  geometry_msgs::TransformStamped mount;
  mount.header.frame_id = "base_link";
  mount.child_frame_id = "laser";
  mount.transform.translation.x = 0.1;
  mount.transform.rotation.w = 1.0;
  broadcaster.sendTransform(mount);

  pluginlib::ClassLoader<nav_core::BaseLocalPlanner> loader("nav_core", "nav_core::BaseLocalPlanner");
  boost::shared_ptr<nav_core::BaseLocalPlanner> planner = loader.createInstance("dynamic_gap/DynamicGapPlanner");
  ASSERT_TRUE(planner);
  planner->initialize("DynamicGapPlanner", &tf, nullptr);

  ros::Publisher scan_pub = nh.advertise<sensor_msgs::LaserScan>("scan", 5);
  ros::Publisher odom_pub = nh.advertise<nav_msgs::Odometry>("odom", 5);
  ros::Duration(1.0).sleep();  // connections and the static transform

  geometry_msgs::Twist cmd;
  EXPECT_FALSE(planner->computeVelocityCommands(cmd));  // nothing received yet
  EXPECT_EQ(cmd.linear.x, 0.0);

  ASSERT_TRUE(planner->setPlan({pose(0.0, 0.0), pose(1.5, 0.0), pose(3.0, M_PI / 2)}));
  bool drove = false;
  for (int k = 0; k < 20 && !drove; ++k) {
    const ros::Time now = ros::Time::now();
    odom_pub.publish(odometry(now, 0.0, 0.0));
    scan_pub.publish(room_scan(now));
    ros::Duration(0.1).sleep();
    drove = planner->computeVelocityCommands(cmd) && cmd.linear.x > 0.0;
  }
  EXPECT_TRUE(drove) << "no forward command toward the goal 3 m ahead";
  EXPECT_LE(std::hypot(cmd.linear.x, cmd.linear.y), 0.4 + 1e-9);
  EXPECT_FALSE(planner->isGoalReached());

  // At the goal's position, facing 90 degrees away from its heading: turn in place (left).
  bool turned = false;
  for (int k = 0; k < 20 && !turned; ++k) {
    const ros::Time now = ros::Time::now();
    odom_pub.publish(odometry(now, 3.0, 0.0));
    scan_pub.publish(room_scan(now));
    ros::Duration(0.1).sleep();
    turned = planner->computeVelocityCommands(cmd) && cmd.angular.z > 0.0;
  }
  EXPECT_TRUE(turned);
  EXPECT_EQ(cmd.linear.x, 0.0);
  EXPECT_FALSE(planner->isGoalReached());
  // Facing the goal's heading: reached.
  bool reached = false;
  for (int k = 0; k < 20 && !reached; ++k) {
    const ros::Time now = ros::Time::now();
    odom_pub.publish(odometry(now, 3.0, M_PI / 2 - 0.1));
    scan_pub.publish(room_scan(now));
    ros::Duration(0.1).sleep();
    reached = planner->computeVelocityCommands(cmd) && planner->isGoalReached();
  }
  EXPECT_TRUE(reached);
  // move_base re-plans before it asks isGoalReached: the same goal keeps it, another clears it.
  ASSERT_TRUE(planner->setPlan({pose(2.0, 0.0), pose(3.0, M_PI / 2)}));
  EXPECT_TRUE(planner->isGoalReached()) << "a new plan to the same goal cleared the goal-reached flag";
  ASSERT_TRUE(planner->setPlan({pose(2.0, 0.0), pose(4.0, M_PI / 2)}));
  EXPECT_FALSE(planner->isGoalReached());
  EXPECT_FALSE(planner->setPlan({}));  // an empty plan is the only one refused
}

// ~global_plan is latched and published on every accepted setPlan: a subscriber that comes
// after setPlan (RViz opened during a goal) gets the plan in use, and a new plan replaces it.
TEST(PluginLoad, GlobalPlanIsLatchedForALateSubscriber) {
  Fixture f;
  ASSERT_TRUE(f.planner->setPlan({pose(0.0, 0.0), pose(1.0, 0.0), pose(3.0, 0.0)}));  // nobody subscribed
  std::mutex m;
  std::vector<nav_msgs::Path> received;
  ros::Subscriber sub = f.pnh.subscribe<nav_msgs::Path>("DynamicGapPlanner/global_plan", 10,
                                                        [&m, &received](const nav_msgs::Path::ConstPtr& path) {
                                                          std::lock_guard<std::mutex> lock(m);
                                                          received.push_back(*path);
                                                        });
  const auto count = [&m, &received] {
    std::lock_guard<std::mutex> lock(m);
    return received.size();
  };
  for (int k = 0; k < 40 && count() < 1; ++k) ros::Duration(0.05).sleep();
  ASSERT_EQ(count(), 1u) << "the plan given before the subscription was not latched";
  ASSERT_TRUE(f.planner->setPlan({pose(0.0, 0.0), pose(2.0, 0.0)}));
  for (int k = 0; k < 40 && count() < 2; ++k) ros::Duration(0.05).sleep();
  std::lock_guard<std::mutex> lock(m);
  ASSERT_EQ(received.size(), 2u);
  EXPECT_EQ(received[0].poses.size(), 3u);
  EXPECT_EQ(received[0].header.frame_id, "odom");
  EXPECT_DOUBLE_EQ(received[0].poses.back().pose.position.x, 3.0);
  EXPECT_EQ(received[1].poses.size(), 2u);
  EXPECT_DOUBLE_EQ(received[1].poses.back().pose.position.x, 2.0);
}

// The global plan's frame has no transform yet: setPlan still accepts the plan (move_base
// would abort the goal otherwise) and the cycle fails instead, naming the transform; once tf
// has map -> odom the plugin drives.
TEST(PluginLoad, AMissingPlanTransformFailsTheCycleNotThePlan) {
  Fixture f;
  geometry_msgs::PoseStamped a = pose(0.0, 0.0), b = pose(3.0, 0.0);
  a.header.frame_id = b.header.frame_id = "plugin_test_map";
  ASSERT_TRUE(f.planner->setPlan({a, b}));
  geometry_msgs::Twist cmd;
  bool failed = false;
  for (int k = 0; k < 10 && !failed; ++k) failed = !f.cycle(0.0, room_scan(ros::Time::now()), cmd);
  EXPECT_TRUE(failed);
  EXPECT_TRUE(f.status_contains("plan not placed in odom")) << f.last_status();
  geometry_msgs::TransformStamped map_to_odom;
  map_to_odom.header.frame_id = "plugin_test_map";
  map_to_odom.child_frame_id = "odom";
  map_to_odom.transform.rotation.w = 1.0;
  f.broadcaster.sendTransform({f.mount, map_to_odom});
  bool drove = false;
  for (int k = 0; k < 20 && !drove; ++k) drove = f.cycle(0.0, room_scan(ros::Time::now()), cmd) && cmd.linear.x > 0.0;
  EXPECT_TRUE(drove) << f.last_status();
}

// A refusal (NaN-only scans: no safe trajectory) is answered with the plugin's own stop
// command and true for refusal_patience (1 s in plugin_load.test), then with false.
TEST(PluginLoad, RefusalPatienceHoldsThenHandsOver) {
  Fixture f;
  ASSERT_TRUE(f.planner->setPlan({pose(0.0, 0.0), pose(3.0, 0.0)}));
  geometry_msgs::Twist cmd;
  bool drove = false;
  for (int k = 0; k < 20 && !drove; ++k) drove = f.cycle(0.0, room_scan(ros::Time::now()), cmd) && cmd.linear.x > 0.0;
  ASSERT_TRUE(drove) << f.last_status();
  std::optional<ros::Time> first_refusal;
  bool held = false, handed_over = false;
  for (int k = 0; k < 40 && !handed_over; ++k) {
    const ros::Time now = ros::Time::now();
    sensor_msgs::LaserScan blind = room_scan(now);
    std::fill(blind.ranges.begin(), blind.ranges.end(), std::numeric_limits<float>::quiet_NaN());
    const bool ok = f.cycle(0.0, blind, cmd);
    if (!f.status_contains("no_safe_trajectory")) continue;  // the scan before the blind one
    if (!first_refusal) first_refusal = now;
    const double waited = (now - *first_refusal).toSec();
    if (ok) {
      EXPECT_LT(waited, 1.0 + 0.15) << "held past refusal_patience";
      EXPECT_EQ(cmd.linear.x, 0.0);
      EXPECT_EQ(cmd.angular.z, 0.0);
      EXPECT_TRUE(f.status_contains("of refusal_patience")) << f.last_status();
      held = true;
    } else {
      EXPECT_GT(waited, 1.0 - 0.15) << "handed over before refusal_patience";
      EXPECT_TRUE(f.status_contains("handed to move_base")) << f.last_status();
      handed_over = true;
    }
  }
  EXPECT_TRUE(held);
  EXPECT_TRUE(handed_over);
}

// A real costmap_2d (no layers, no update thread: its cells are set here) with a lethal
// wall the laser does not see, 1 m ahead across the room: the plugin that reads the costmap
// keeps its local plan short of the wall; the same plugin without the costmap drives through
// towards the goal 3 m ahead.
TEST(PluginLoad, CostmapLethalCellsStopThePlanAtTheWall) {
  Fixture f;
  geometry_msgs::TransformStamped odom_to_base;  // the costmap waits for odom -> base_link
  odom_to_base.header.frame_id = "odom";
  odom_to_base.child_frame_id = "base_link";
  odom_to_base.transform.rotation.w = 1.0;
  f.broadcaster.sendTransform({f.mount, odom_to_base});
  costmap_2d::Costmap2DROS costmap("plugin_test_costmap", f.tf);
  costmap.stop();  // no layer updates: only the cells set below
  costmap_2d::Costmap2D* grid = costmap.getCostmap();
  unsigned wall_cells = 0;
  for (double y = -2.4; y <= 2.4; y += 0.5 * grid->getResolution()) {
    unsigned mx = 0, my = 0;
    if (grid->worldToMap(1.0, y, mx, my)) {
      grid->setCost(mx, my, costmap_2d::LETHAL_OBSTACLE);
      ++wall_cells;
    }
  }
  ASSERT_GT(wall_cells, 50u);

  boost::shared_ptr<nav_core::BaseLocalPlanner> with = f.loader.createInstance("dynamic_gap/DynamicGapPlanner");
  boost::shared_ptr<nav_core::BaseLocalPlanner> without = f.loader.createInstance("dynamic_gap/DynamicGapPlanner");
  with->initialize("WithCostmap", &f.tf, &costmap);
  without->initialize("WithoutCostmap", &f.tf, &costmap);  // use_costmap: false in plugin_load.test
  std::mutex m;
  double farthest_with = 0.0, farthest_without = 0.0;
  const auto keep_farthest = [&m](double& farthest) {
    return [&m, &farthest](const nav_msgs::Path::ConstPtr& path) {
      std::lock_guard<std::mutex> lock(m);
      for (const auto& p : path->poses) farthest = std::max(farthest, p.pose.position.x);
    };
  };
  ros::Subscriber a = f.pnh.subscribe<nav_msgs::Path>("WithCostmap/local_plan", 10, keep_farthest(farthest_with));
  ros::Subscriber b = f.pnh.subscribe<nav_msgs::Path>("WithoutCostmap/local_plan", 10, keep_farthest(farthest_without));
  ros::Duration(0.5).sleep();
  for (auto* p : {&with, &without}) ASSERT_TRUE((*p)->setPlan({pose(0.0, 0.0), pose(3.0, 0.0)}));
  geometry_msgs::Twist cmd;
  for (int k = 0; k < 20; ++k) {
    const ros::Time now = ros::Time::now();
    f.odom_pub.publish(odometry(now, 0.0, 0.0));
    f.scan_pub.publish(room_scan(now));
    ros::Duration(0.1).sleep();
    with->computeVelocityCommands(cmd);
    without->computeVelocityCommands(cmd);
  }
  ros::Duration(0.1).sleep();
  std::lock_guard<std::mutex> lock(m);
  EXPECT_GT(farthest_without, 1.0) << "without the costmap the plan should run on towards the goal";
  // the wall at 1 m, the robot's radius 0.2 m: the trajectory stays short of 0.8 m
  EXPECT_LT(farthest_with, 0.8) << "the local plan crosses the costmap's wall";
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "plugin_load_test");
  ros::AsyncSpinner spinner(1);
  spinner.start();
  return RUN_ALL_TESTS();
}
