#include "dynamic_gap_planner.hpp"

#include <chrono>
#include <limits>

#include <costmap_2d/costmap_2d_ros.h>
#include <nav_msgs/Path.h>
#include <pluginlib/class_list_macros.hpp>
#include <std_msgs/Bool.h>
#include <std_msgs/String.h>
#include <visualization_msgs/MarkerArray.h>

#include "dynamic_gap/geometry.hpp"
#include "dynamic_gap_ros/costmap_obstacles.hpp"
#include "dynamic_gap_ros/markers.hpp"
#include "dynamic_gap_ros/path_messages.hpp"
#include "dynamic_gap_ros/rigid_transform.hpp"

PLUGINLIB_EXPORT_CLASS(dynamic_gap_ros::DynamicGapPlanner, nav_core::BaseLocalPlanner)

namespace dynamic_gap_ros {

GoalCheck::Settings DynamicGapPlanner::goal_settings() const {
  GoalCheck::Settings g;
  g.yaw_tolerance = params_->ros.yaw_goal_tolerance;
  g.min_turn_rate = params_->ros.min_in_place_angular_velocity;
  g.latch_xy = params_->ros.latch_xy_goal_tolerance;
  return g;
}

void DynamicGapPlanner::initialize(std::string name, tf2_ros::Buffer* tf, costmap_2d::Costmap2DROS* costmap) {
  if (cycle_) {
    ROS_WARN("dynamic_gap: %s already initialized", name.c_str());
    return;
  }
  ros::NodeHandle private_nh("~/" + name);
  ros::NodeHandle nh;
  try {
    params_ = load_parameters(private_nh);
  } catch (const ParameterError& e) {
    // move_base has no way to refuse a plugin: it stays loaded, never drives, and says why.
    init_error_ = std::string("invalid parameter: ") + e.what();
    ROS_ERROR("dynamic_gap: %s", init_error_.c_str());
    return;
  }
  for (const std::string& ignored : params_->ignored) {
    ROS_WARN("dynamic_gap: parameter %s/%s is not one of ours; ignored", private_nh.getNamespace().c_str(),
             ignored.c_str());
  }
  buffer_ = std::make_unique<SnapshotBuffer>(params_->ros.scan_timeout, params_->ros.odom_timeout);
  buffer_->set_pairing_tolerance(params_->ros.transform_tolerance);
  cycle_ = std::make_unique<PlanningCycle>(params_->planner, *buffer_);
  inputs_ = std::make_unique<InputSubscriber>(nh, *tf, *buffer_, params_->ros, /*with_goal=*/false);
  reconfigure_ = std::make_unique<Reconfigurator>(private_nh, params_->planner);
  costmap_ = costmap;
  goal_.emplace(goal_settings());
  patience_.emplace(params_->ros.refusal_patience);
  // A cycle must fit into move_base's controller period (its own default, 20 Hz).
  double controller_frequency = 20.0;
  ros::NodeHandle("~").param("controller_frequency", controller_frequency, controller_frequency);
  diagnostics_ = std::make_unique<CycleDiagnostics>(
      nh, params_->ros.diagnostics_period, controller_frequency > 0.0 ? 1.0 / controller_frequency : 0.0,
      ros::this_node::getName() + "/" + name);
  markers_pub_ = private_nh.advertise<visualization_msgs::MarkerArray>("markers", 1);
  status_pub_ = private_nh.advertise<std_msgs::String>("status", 10);
  goal_reached_pub_ = private_nh.advertise<std_msgs::Bool>("goal_reached", 1, /*latch=*/true);
  local_plan_pub_ = private_nh.advertise<nav_msgs::Path>("local_plan", 1);
  // Latched, as move_base's planners publish their plans: a subscriber that comes later (RViz
  // opened during a goal) still gets the plan in use, which changes only on setPlan.
  global_plan_pub_ = private_nh.advertise<nav_msgs::Path>("global_plan", 1, /*latch=*/true);
  ROS_INFO("dynamic_gap: %s initialized (mode %s, frames %s / %s)", name.c_str(),
           dynamic_gap::mode_name(params_->planner.mode).c_str(), params_->ros.base_frame.c_str(),
           params_->ros.odom_frame.c_str());
}

std::string DynamicGapPlanner::update_costmap_points() {
  if (!costmap_ || !params_->ros.use_costmap) return "";
  costmap_2d::Costmap2D* map = costmap_->getCostmap();
  CostmapCells cells;
  {
    // The costmap's update thread writes the cells under this lock: copy, then release.
    std::unique_lock<costmap_2d::Costmap2D::mutex_t> lock(*map->getMutex());
    cells.size_x = map->getSizeInCellsX();
    cells.size_y = map->getSizeInCellsY();
    cells.resolution = map->getResolution();
    cells.origin_x = map->getOriginX();
    cells.origin_y = map->getOriginY();
    const unsigned char* data = map->getCharMap();
    cells.cost.assign(data, data + static_cast<std::size_t>(cells.size_x) * cells.size_y);
  }
  // Every lethal cell of the window: merge_points drops those beyond the scan's range.
  std::vector<dynamic_gap::Vec2> points =
      lethal_points(cells, dynamic_gap::Vec2::Zero(), std::numeric_limits<double>::infinity());
  const std::string& frame = costmap_->getGlobalFrameID();
  if (frame != params_->ros.odom_frame) {  // a local costmap in another frame than odometry
    std::string error;
    const auto to_odom = inputs_->lookup(params_->ros.odom_frame, frame, ros::Time::now(), error);
    if (!to_odom) {
      cycle_->set_obstacle_points({}, 0.0);
      return "costmap not used: " + error;
    }
    for (dynamic_gap::Vec2& p : points) {
      const Eigen::Vector3d q = *to_odom * Eigen::Vector3d(p.x(), p.y(), 0.0);
      p = dynamic_gap::Vec2(q.x(), q.y());
    }
  }
  // A cell centre is within half a diagonal of the laser's return that marked it: a laser
  // reading is replaced only by a point nearer by more than one cell.
  cycle_->set_obstacle_points(std::move(points), cells.resolution);
  return "";
}

bool DynamicGapPlanner::setPlan(const std::vector<geometry_msgs::PoseStamped>& plan) {
  if (!inputs_) {
    ROS_ERROR_THROTTLE(1.0, "dynamic_gap: setPlan before a successful initialize: %s", init_error_.c_str());
    return false;
  }
  if (plan.empty()) {
    ROS_WARN_THROTTLE(1.0, "dynamic_gap: empty plan refused");
    return false;
  }
  // Only stored: it is placed in the odometry frame each cycle (computeVelocityCommands),
  // where a tf miss leads to move_base's recoveries instead of aborting the goal.
  plan_ = plan;
  const geometry_msgs::PoseStamped& end = plan.back();
  const std::string& frame = end.header.frame_id.empty() ? plan.front().header.frame_id : end.header.frame_id;
  const dynamic_gap::Pose2 goal = planar(to_isometry(end.pose));
  goal_->new_plan(PlanGoal{frame, goal.position.x(), goal.position.y(), goal.yaw});
  nav_msgs::Path path;
  path.header = plan.front().header;
  path.poses = plan;
  global_plan_pub_.publish(path);
  return true;
}

void DynamicGapPlanner::publish_status(const std::string& text) {
  std_msgs::String status;
  status.data = text;
  status_pub_.publish(status);
}

bool DynamicGapPlanner::refuse(geometry_msgs::Twist& cmd_vel, const std::string& why) {
  cmd_vel = geometry_msgs::Twist();
  if (goal_) goal_->clear_reached();
  publish_goal_reached(false);
  ROS_WARN_THROTTLE(1.0, "dynamic_gap: no safe command: %s", why.c_str());
  publish_status(why);
  return false;
}

bool DynamicGapPlanner::computeVelocityCommands(geometry_msgs::Twist& cmd_vel) {
  if (!cycle_) return refuse(cmd_vel, "not initialized: " + init_error_);
  if (std::optional<PendingConfig> changed = reconfigure_->take_pending()) {
    cycle_->reconfigure(changed->config, changed->restart_tracks);
  }
  const ros::Time now = ros::Time::now();
  if (plan_.empty()) return refuse(cmd_vel, "refused: no plan from move_base yet");
  std::string error;
  // The newest global -> odometry transform, no older than transform_tolerance: the plan
  // follows the localisation's corrections cycle by cycle.
  if (!inputs_->set_path(plan_, plan_.front().header.frame_id, now, error)) {
    return refuse(cmd_vel, "refused: plan not placed in " + params_->ros.odom_frame + ": " + error);
  }
  const auto started = std::chrono::steady_clock::now();  // the cycle: costmap, perception, planning
  const std::string costmap_problem = update_costmap_points();
  if (!costmap_problem.empty()) ROS_WARN_THROTTLE(5.0, "dynamic_gap: %s", costmap_problem.c_str());
  cycle_->perceive_pending();
  const CycleResult result = cycle_->plan(now.toSec());
  diagnostics_->record(now.toSec(), result,
                       std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started).count());
  if (result.planned) {
    const ros::Time stamp(result.scan_stamp);
    if (params_->ros.markers.enabled && markers_pub_.getNumSubscribers() > 0) {
      markers_pub_.publish(build_markers(result.output, params_->ros.markers, params_->ros.base_frame, stamp));
    }
    if (local_plan_pub_.getNumSubscribers() > 0) {
      local_plan_pub_.publish(trajectory_path(result.output.chosen, params_->ros.base_frame, stamp));
    }
  }
  // Missing or stale data: nothing to wait for inside the planner; move_base decides.
  if (!result.planned) return refuse(cmd_vel, result.summary());
  // Once latched at the goal's position the robot only turns (safe for the round robot the
  // planner assumes), whatever the planner makes of the scan.
  if (!result.ok() && !goal_->xy_latched()) {
    goal_->clear_reached();
    publish_goal_reached(false);
    const PatienceVerdict verdict = patience_->refuse(now.toSec(), result.summary());
    if (!verdict.hold) return refuse(cmd_vel, verdict.status);
    cmd_vel = geometry_msgs::Twist();  // the planner's own command on a refusal: stop
    ROS_WARN_THROTTLE(1.0, "dynamic_gap: %s", verdict.status.c_str());
    publish_status(verdict.status);
    return true;
  }
  patience_->succeed();
  const std::optional<double> goal_yaw = inputs_->goal_yaw();
  const std::optional<double> yaw_error =
      goal_yaw ? std::optional<double>(dynamic_gap::wrap_angle(*goal_yaw - result.pose.yaw)) : std::nullopt;
  const GoalDecision at_goal =
      goal_->update(result.goal_reached(), yaw_error, cycle_->config().robot.max_angular_velocity);
  publish_goal_reached(at_goal.reached);
  publish_status(at_goal.at_position && !result.goal_reached() ? "goal_reached: xy tolerance latched, turning"
                                                                : result.summary());
  cmd_vel = geometry_msgs::Twist();
  if (at_goal.at_position) {
    // The planner controls position only: the goal's heading is reached by turning in place.
    cmd_vel.angular.z = at_goal.turn_rate;
    return true;
  }
  cmd_vel.linear.x = result.command.linear_velocity.x();
  cmd_vel.linear.y = result.command.linear_velocity.y();
  cmd_vel.angular.z = result.command.angular_velocity;
  return true;
}

bool DynamicGapPlanner::isGoalReached() { return goal_ && goal_->reached(); }

void DynamicGapPlanner::publish_goal_reached(bool reached) {
  if (published_goal_reached_ == reached) return;
  published_goal_reached_ = reached;
  std_msgs::Bool msg;
  msg.data = reached;
  goal_reached_pub_.publish(msg);
}

}  // namespace dynamic_gap_ros
