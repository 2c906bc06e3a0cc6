// trajectory_path: the ~local_plan message.
#include <gtest/gtest.h>

#include <cmath>

#include "dynamic_gap_ros/path_messages.hpp"

using namespace dynamic_gap_ros;

TEST(PathMessages, TrajectoryPointsBecomePosesInTheRobotFrame) {
  dynamic_gap::Trajectory t;
  dynamic_gap::TrajectoryPoint a, b;
  a.position = dynamic_gap::Vec2(0.0, 0.0);
  a.heading = 0.0;
  b.position = dynamic_gap::Vec2(0.5, -0.2);
  b.heading = M_PI / 2;
  t.points = {a, b};
  const nav_msgs::Path p = trajectory_path(t, "base_footprint", ros::Time(12.5));
  EXPECT_EQ(p.header.frame_id, "base_footprint");
  EXPECT_DOUBLE_EQ(p.header.stamp.toSec(), 12.5);
  ASSERT_EQ(p.poses.size(), 2u);
  EXPECT_EQ(p.poses[1].header.frame_id, "base_footprint");
  EXPECT_DOUBLE_EQ(p.poses[1].pose.position.x, 0.5);
  EXPECT_DOUBLE_EQ(p.poses[1].pose.position.y, -0.2);
  EXPECT_NEAR(p.poses[1].pose.orientation.z, std::sqrt(0.5), 1e-12);  // yaw pi/2
  EXPECT_NEAR(p.poses[1].pose.orientation.w, std::sqrt(0.5), 1e-12);
  EXPECT_DOUBLE_EQ(p.poses[0].pose.orientation.w, 1.0);
  EXPECT_TRUE(trajectory_path(dynamic_gap::Trajectory(), "b", ros::Time(1.0)).poses.empty());
}
