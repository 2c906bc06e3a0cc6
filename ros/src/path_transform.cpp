#include "dynamic_gap_ros/path_transform.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "dynamic_gap_ros/rigid_transform.hpp"

namespace dynamic_gap_ros {

std::vector<dynamic_gap::Vec2> path_in_odom(const std::vector<geometry_msgs::PoseStamped>& poses,
                                            const Eigen::Isometry3d& frame_in_odom) {
  std::vector<dynamic_gap::Vec2> out;
  out.reserve(poses.size());
  for (const geometry_msgs::PoseStamped& p : poses) {
    const Eigen::Vector3d q = frame_in_odom * Eigen::Vector3d(p.pose.position.x, p.pose.position.y, p.pose.position.z);
    out.emplace_back(q.x(), q.y());
  }
  return out;
}

std::vector<dynamic_gap::Vec2> path_in_robot_frame(const std::vector<dynamic_gap::Vec2>& odom_points,
                                                   const dynamic_gap::Pose2& robot) {
  std::vector<dynamic_gap::Vec2> out;
  if (odom_points.size() == 1) {
    const dynamic_gap::Vec2 goal = to_robot_frame(robot, odom_points.front());
    const double length = goal.norm();
    if (!std::isfinite(length)) return {goal};  // the core names the non-finite point
    const int pieces = std::max(1, static_cast<int>(std::ceil(length / kStraightPathSpacing)));
    for (int i = 1; i <= pieces; ++i) out.push_back(goal * (static_cast<double>(i) / pieces));
    return out;
  }
  // The part already driven is dropped (from the point nearest to the robot on): the core
  // takes the first point at least goal.waypoint_distance away as p*, which must lie ahead.
  std::size_t nearest = 0;
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < odom_points.size(); ++i) {
    const double d = (odom_points[i] - robot.position).squaredNorm();
    if (d < best) best = d, nearest = i;
  }
  out.reserve(odom_points.size() - nearest);
  for (std::size_t i = nearest; i < odom_points.size(); ++i) out.push_back(to_robot_frame(robot, odom_points[i]));
  return out;
}

}  // namespace dynamic_gap_ros
