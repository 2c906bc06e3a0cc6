#!/usr/bin/env bash
# Fails when a file under cpp/ includes a ROS header: the core must build without ROS.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
pattern='#include *[<"](ros/|ros\.h|sensor_msgs/|geometry_msgs/|nav_msgs/|std_msgs/|visualization_msgs/|tf2|tf/|nav_core/|costmap_2d/|pluginlib/|dynamic_reconfigure/)'
if leaks=$(grep -RnE "$pattern" cpp); then
  echo "ROS headers inside cpp/ (the core must stay ROS-free):" >&2
  echo "$leaks" >&2
  exit 1
fi
echo "core is ROS-free: no ROS header under cpp/"
