#!/usr/bin/env bash
# Installs every Debian package dynamic_gap needs to build, run and test.
# Debian 12 (bookworm) and 13 (trixie) ship ROS 1 under these names; there is no
# ROS apt repository and no rosdep database, so the list is spelled out here and
# in the README. Safe to run again: apt skips what is already installed.
set -euo pipefail

PACKAGES=(
  # toolchain and the core's dependencies
  build-essential cmake git pkg-config libeigen3-dev pybind11-dev googletest libgtest-dev
  # catkin + colcon
  catkin python3-catkin-pkg python3-empy colcon python3-colcon-core python3-colcon-ros
  python3-colcon-cmake python3-colcon-library-path python3-colcon-test-result
  python3-colcon-package-selection python3-colcon-output python3-colcon-metadata
  python3-colcon-parallel-executor python3-colcon-defaults
  # ROS 1 from Debian (roscpp, rospy, pluginlib, tf2, dynamic_reconfigure, rostest, msgs)
  ros-base-dev libtf2-ros-dev libtf2-geometry-msgs-dev liblaser-geometry-dev
  python3-rospy python3-rostest python3-rosunit python3-roslaunch rosbash
  python3-dynamic-reconfigure python3-tf2-ros
  # ROS layer in C++ (ros/, plugins/): dynamic_gap_node, the move_base plugin, their tests
  libroscpp-dev libsensor-msgs-dev libnav-msgs-dev libgeometry-msgs-dev libvisualization-msgs-dev
  libstd-msgs-dev libxmlrpcpp-dev libdynamic-reconfigure-config-init-mutex-dev pluginlib-dev librostest-dev
  python3-sensor-msgs python3-nav-msgs python3-geometry-msgs python3-rosgraph-msgs
  # the planning cycle's timings on /diagnostics (C++ publisher, rostest and benchmark readers)
  libdiagnostic-msgs-dev python3-diagnostic-msgs
  # sim_node, launch files, rostest end-to-end (rospy message classes, RViz)
  python3-std-msgs python3-visualization-msgs python3-tf2-msgs python3-rostopic rviz
  # Python side: tests, tooling, plots
  python3-dev python3-numpy python3-scipy python3-pytest python3-matplotlib python3-pil python3-yaml
  # reliability: property-based fuzz tests (test/python/test_fuzz_*.py)
  python3-hypothesis
  # benchmark campaigns on a Dask cluster (`bench ... --backend dask`, docs/benchmark_campaigns.md)
  python3-distributed
)

if [ "$(id -u)" -ne 0 ]; then SUDO=sudo; else SUDO=; fi
export DEBIAN_FRONTEND=noninteractive
missing=()
for p in "${PACKAGES[@]}"; do
  status=$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null || true)
  [ "$status" = "install ok installed" ] || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  $SUDO apt-get update -qq
  # A name that this Debian release does not ship (the lists differ between 12 and 13) is
  # reported and skipped instead of failing the whole install; the build then says what
  # is really missing.
  available=()
  for p in "${missing[@]}"; do
    if apt-cache show "$p" > /dev/null 2>&1; then
      available+=("$p")
    else
      echo "install_deps: package '$p' is not available on this Debian release; skipped" >&2
    fi
  done
  if [ ${#available[@]} -gt 0 ]; then
    $SUDO apt-get install -y -qq --no-install-recommends "${available[@]}"
  fi
fi
