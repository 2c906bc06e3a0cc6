// Odometry (twist in the child frame) and paths (odometry frame -> robot frame).
#include <gtest/gtest.h>

#include <cmath>

#include "dynamic_gap/geometry.hpp"
#include "dynamic_gap_ros/odometry.hpp"
#include "dynamic_gap_ros/path_transform.hpp"

using namespace dynamic_gap_ros;
using dynamic_gap::Vec2;

namespace {

nav_msgs::Odometry odometry(double x, double y, double yaw, double vx, double vy, double w) {
  nav_msgs::Odometry m;
  m.pose.pose.position.x = x;
  m.pose.pose.position.y = y;
  m.pose.pose.orientation.z = std::sin(yaw / 2);
  m.pose.pose.orientation.w = std::cos(yaw / 2);
  m.twist.twist.linear.x = vx;
  m.twist.twist.linear.y = vy;
  m.twist.twist.angular.z = w;
  return m;
}

}  // namespace

TEST(Odometry, ChildFrameIsTheBase) {
  const OdometrySample s = from_odometry(odometry(1.0, 2.0, 0.5, 0.3, -0.1, 0.2));
  EXPECT_NEAR(s.pose.position.x(), 1.0, 1e-12);
  EXPECT_NEAR(s.pose.position.y(), 2.0, 1e-12);
  EXPECT_NEAR(s.pose.yaw, 0.5, 1e-12);
  EXPECT_NEAR(s.ego.linear_velocity.x(), 0.3, 1e-12);
  EXPECT_NEAR(s.ego.linear_velocity.y(), -0.1, 1e-12);
  EXPECT_NEAR(s.ego.angular_velocity, 0.2, 1e-12);
}

TEST(Odometry, TwistOfAnOffsetChildFrameIsCarriedToTheBase) {
  // Child frame 0.5 m ahead of the base. The child turns on the spot at 1 rad/s: the base
  // origin, 0.5 m behind it, moves at omega x (-0.5, 0) = (0, -0.5) m/s.
  Eigen::Isometry3d child = Eigen::Isometry3d::Identity();
  child.translation() = Eigen::Vector3d(0.5, 0.0, 0.0);
  OdometrySample s = from_odometry(odometry(2.0, 0.0, 0.0, 0.0, 0.0, 1.0), child);
  EXPECT_NEAR(s.ego.linear_velocity.x(), 0.0, 1e-12);
  EXPECT_NEAR(s.ego.linear_velocity.y(), -0.5, 1e-12);
  EXPECT_NEAR(s.ego.angular_velocity, 1.0, 1e-12);
  EXPECT_NEAR(s.pose.position.x(), 1.5, 1e-12);  // the base is 0.5 m behind the child
  // A child frame turned by 90 degrees: its x velocity is the base's y velocity.
  child = Eigen::Isometry3d::Identity();
  child.linear() = Eigen::AngleAxisd(dynamic_gap::kPi / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  s = from_odometry(odometry(0.0, 0.0, dynamic_gap::kPi / 2, 0.4, 0.0, 0.0), child);
  EXPECT_NEAR(s.ego.linear_velocity.x(), 0.0, 1e-12);
  EXPECT_NEAR(s.ego.linear_velocity.y(), 0.4, 1e-12);
  EXPECT_NEAR(s.pose.yaw, 0.0, 1e-12);
}

TEST(PathTransform, LoneGoalBecomesAStraightSampledSegment) {
  const std::vector<Vec2> path = path_in_robot_frame({Vec2(3.0, 4.0)}, dynamic_gap::Pose2{});
  ASSERT_EQ(path.size(), 50u);  // 5 m every 0.1 m
  EXPECT_NEAR((path.front() - Vec2(0.06, 0.08)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((path.back() - Vec2(3.0, 4.0)).norm(), 0.0, 1e-12);
  // Robot at (1, 0) facing +y; goal (1, 2) in odom is 2 m straight ahead.
  const std::vector<Vec2> ahead = path_in_robot_frame({Vec2(1.0, 2.0)}, {Vec2(1.0, 0.0), dynamic_gap::kPi / 2});
  EXPECT_NEAR((ahead.back() - Vec2(2.0, 0.0)).norm(), 0.0, 1e-12);
}

TEST(PathTransform, DrivenPartOfAPathIsDropped) {
  const std::vector<Vec2> odom = {Vec2(0, 0), Vec2(1, 0), Vec2(2, 0), Vec2(3, 0)};
  const std::vector<Vec2> path = path_in_robot_frame(odom, {Vec2(2.1, 0.0), 0.0});
  ASSERT_EQ(path.size(), 2u);
  EXPECT_NEAR((path[0] - Vec2(-0.1, 0.0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((path[1] - Vec2(0.9, 0.0)).norm(), 0.0, 1e-12);
}

TEST(PathTransform, PathMessageFrameIsCarriedIntoOdom) {
  geometry_msgs::PoseStamped p;
  p.pose.position.x = 1.0;
  Eigen::Isometry3d map_in_odom = Eigen::Isometry3d::Identity();
  map_in_odom.translation() = Eigen::Vector3d(0.0, 2.0, 0.0);
  map_in_odom.linear() = Eigen::AngleAxisd(dynamic_gap::kPi / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const std::vector<Vec2> odom = path_in_odom({p}, map_in_odom);
  EXPECT_NEAR((odom[0] - Vec2(0.0, 3.0)).norm(), 0.0, 1e-12);
}
