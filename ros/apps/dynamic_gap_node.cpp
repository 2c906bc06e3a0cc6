// dynamic_gap_node: the Dynamic Gap planner as a standalone ROS node (see node.hpp).
#include <iostream>

#include <ros/ros.h>

#include "dynamic_gap_ros/node.hpp"

int main(int argc, char** argv) {
  ros::init(argc, argv, "dynamic_gap_node");
  std::unique_ptr<dynamic_gap_ros::DynamicGapNode> node;
  try {
    node = std::make_unique<dynamic_gap_ros::DynamicGapNode>(ros::NodeHandle(), ros::NodeHandle("~"));
  } catch (const dynamic_gap_ros::ParameterError& e) {
    // Straight to stderr as well: rosconsole may not print a message logged this early (before
    // the first NodeHandle is complete) or once ROS is shutting down, and exit code 2 alone
    // does not tell the user which parameter to fix.
    std::cerr << "dynamic_gap_node: invalid parameter: " << e.what() << std::endl;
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
