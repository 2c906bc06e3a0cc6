#include "dynamic_gap_ros/rigid_transform.hpp"

#include <cmath>

namespace dynamic_gap_ros {
namespace {

Eigen::Quaterniond quaternion(const geometry_msgs::Quaternion& q) {
  Eigen::Quaterniond e(q.w, q.x, q.y, q.z);
  // An all-zero quaternion (a common "unset" orientation in hand-written messages) is taken
  // as the identity rather than producing NaN.
  if (e.squaredNorm() < 1e-12) return Eigen::Quaterniond::Identity();
  return e.normalized();
}

}  // namespace

Eigen::Isometry3d to_isometry(const geometry_msgs::Transform& t) {
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.linear() = quaternion(t.rotation).toRotationMatrix();
  out.translation() = Eigen::Vector3d(t.translation.x, t.translation.y, t.translation.z);
  return out;
}

Eigen::Isometry3d to_isometry(const geometry_msgs::Pose& p) {
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.linear() = quaternion(p.orientation).toRotationMatrix();
  out.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  return out;
}

dynamic_gap::Pose2 planar(const Eigen::Isometry3d& t) {
  const Eigen::Vector3d x_axis = t.linear().col(0);
  return dynamic_gap::Pose2{dynamic_gap::Vec2(t.translation().x(), t.translation().y()),
                            std::atan2(x_axis.y(), x_axis.x())};
}

double yaw_of(const geometry_msgs::Quaternion& q) {
  const Eigen::Vector3d x_axis = quaternion(q).toRotationMatrix().col(0);
  return std::atan2(x_axis.y(), x_axis.x());
}

dynamic_gap::Vec2 to_robot_frame(const dynamic_gap::Pose2& robot, const dynamic_gap::Vec2& p) {
  return dynamic_gap::rotation(-robot.yaw) * (p - robot.position);
}

}  // namespace dynamic_gap_ros
