#include "dynamic_gap_ros/odometry.hpp"

#include "dynamic_gap_ros/rigid_transform.hpp"

namespace dynamic_gap_ros {

OdometrySample from_odometry(const nav_msgs::Odometry& msg, const Eigen::Isometry3d& child_in_base) {
  const Eigen::Vector3d v_child(msg.twist.twist.linear.x, msg.twist.twist.linear.y, msg.twist.twist.linear.z);
  const Eigen::Vector3d w_child(msg.twist.twist.angular.x, msg.twist.twist.angular.y,
                                msg.twist.twist.angular.z);
  const Eigen::Matrix3d& R = child_in_base.linear();
  const Eigen::Vector3d w = R * w_child;
  // Velocity of the base origin: the child's velocity plus omega x (base origin - child origin).
  const Eigen::Vector3d v = R * v_child + w.cross(-child_in_base.translation());
  OdometrySample out;
  out.ego.linear_velocity = dynamic_gap::Vec2(v.x(), v.y());
  out.ego.angular_velocity = w.z();
  out.pose = planar(to_isometry(msg.pose.pose) * child_in_base.inverse());
  return out;
}

}  // namespace dynamic_gap_ros
