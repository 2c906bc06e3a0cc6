#include "dynamic_gap_ros/path_messages.hpp"

#include <cmath>

namespace dynamic_gap_ros {

nav_msgs::Path trajectory_path(const dynamic_gap::Trajectory& trajectory, const std::string& frame,
                               const ros::Time& stamp) {
  nav_msgs::Path path;
  path.header.frame_id = frame;
  path.header.stamp = stamp;
  path.poses.reserve(trajectory.points.size());
  for (const dynamic_gap::TrajectoryPoint& p : trajectory.points) {
    geometry_msgs::PoseStamped pose;
    pose.header = path.header;
    pose.pose.position.x = p.position.x();
    pose.pose.position.y = p.position.y();
    pose.pose.orientation.z = std::sin(0.5 * p.heading);
    pose.pose.orientation.w = std::cos(0.5 * p.heading);
    path.poses.push_back(pose);
  }
  return path;
}

}  // namespace dynamic_gap_ros
