/// @file node.hpp
/// @brief dynamic_gap_node: scan + odometry + goal/path in, cmd_vel out, without move_base.
///
/// Threads: roscpp's spinner runs the message callbacks (InputSubscriber) and the
/// dynamic_reconfigure callback; each only copies data under a short lock. One planning
/// thread, started by start(), owns the planner: right after a scan arrives (at most
/// plan_rate cycles per second of ROS time, so use_sim_time works; after one period without
/// a scan as well) it applies a pending reconfiguration, perceives every scan that arrived
/// since the previous cycle (in stamp order, each with the odometry at its stamp), plans
/// once on the newest perception and publishes. A slow cycle therefore delays the next
/// cycle, never a callback. The planning thread also publishes the cycle timings on
/// /diagnostics (CycleDiagnostics).
#pragma once

#include <atomic>
#include <memory>
#include <thread>

#include <ros/ros.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include "dynamic_gap_ros/cycle_diagnostics.hpp"
#include "dynamic_gap_ros/input_subscriber.hpp"
#include "dynamic_gap_ros/parameters.hpp"
#include "dynamic_gap_ros/planning_cycle.hpp"
#include "dynamic_gap_ros/reconfigure.hpp"
#include "dynamic_gap_ros/snapshot_buffer.hpp"

namespace dynamic_gap_ros {

class DynamicGapNode {
 public:
  /// @brief Reads and validates the parameters (throws ParameterError naming a bad one).
  DynamicGapNode(ros::NodeHandle nh, ros::NodeHandle private_nh);
  ~DynamicGapNode();
  /// @brief Starts the planning thread; returns at once (the caller spins).
  void start();
  /// @brief Stops the planning thread (also done by the destructor).
  void stop();

 private:
  void planning_loop();
  void publish(const CycleResult& result);

  ros::NodeHandle nh_, private_nh_;
  LoadedParameters params_;
  tf2_ros::Buffer tf_;
  tf2_ros::TransformListener tf_listener_;
  SnapshotBuffer buffer_;
  PlanningCycle cycle_;
  std::unique_ptr<InputSubscriber> inputs_;
  std::unique_ptr<Reconfigurator> reconfigure_;
  std::unique_ptr<CycleDiagnostics> diagnostics_;
  ros::Publisher cmd_pub_, status_pub_, goal_reached_pub_, markers_pub_, local_plan_pub_;
  std::optional<bool> goal_reached_;
  std::atomic<bool> running_{false};
  std::thread thread_;
};

}  // namespace dynamic_gap_ros
