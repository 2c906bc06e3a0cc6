// dynamic_gap_node: the Dynamic Gap planner as a standalone ROS node (see node.hpp).
#include <ros/ros.h>

#include "dynamic_gap_ros/node.hpp"

int main(int argc, char** argv) {
  ros::init(argc, argv, "dynamic_gap_node");
  std::unique_ptr<dynamic_gap_ros::DynamicGapNode> node;
  try {
    node = std::make_unique<dynamic_gap_ros::DynamicGapNode>(ros::NodeHandle(), ros::NodeHandle("~"));
  } catch (const dynamic_gap_ros::ParameterError& e) {
    ROS_FATAL("dynamic_gap: invalid parameter: %s", e.what());
    return 2;
  }
  node->start();
  // Callbacks on two threads: a burst of scans never waits behind odometry or reconfigure.
  ros::AsyncSpinner spinner(2);
  spinner.start();
  ros::waitForShutdown();
  node->stop();
  return 0;
}
