// rostest (with nav_core only): dynamic_gap/DynamicGapPlanner loaded through pluginlib as
// move_base would, fed a scan of a room (laser 0.1 m ahead of the base) and odometry, given a
// plan, and asked for velocity commands: forward toward the goal 3 m ahead, true; then with
// the goal reached and the yaw off, a turn in place until isGoalReached.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include <geometry_msgs/TransformStamped.h>
#include <nav_core/base_local_planner.h>
#include <nav_msgs/Odometry.h>
#include <pluginlib/class_loader.hpp>
#include <ros/ros.h>
#include <sensor_msgs/LaserScan.h>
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
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "plugin_load_test");
  ros::AsyncSpinner spinner(1);
  spinner.start();
  return RUN_ALL_TESTS();
}
