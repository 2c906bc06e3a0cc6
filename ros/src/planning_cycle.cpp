#include "dynamic_gap_ros/planning_cycle.hpp"

#include "dynamic_gap_ros/costmap_obstacles.hpp"
#include "dynamic_gap_ros/path_transform.hpp"
#include "dynamic_gap_ros/rigid_transform.hpp"

namespace dynamic_gap_ros {

std::string CycleResult::summary() const {
  if (!planned) return "refused: " + reason;
  return dynamic_gap::to_string(output.status) + (reason.empty() ? "" : ": " + reason);
}

PlanningCycle::PlanningCycle(const dynamic_gap::PlannerConfig& config, SnapshotBuffer& buffer)
    : buffer_(buffer), planner_(config) {}

std::size_t PlanningCycle::perceive_pending() {
  std::size_t perceived = 0;
  for (StampedScan& scan : buffer_.take_scans()) {
    const OrRefusal<OdometrySample> odom = buffer_.odometry_at(scan.stamp);
    if (!odom.value) {
      skipped_ = "scan at " + std::to_string(scan.stamp) + " s not perceived: " + odom.refusal;
      continue;
    }
    if (!obstacle_points_.empty()) {
      std::vector<dynamic_gap::Vec2> in_robot;
      in_robot.reserve(obstacle_points_.size());
      for (const dynamic_gap::Vec2& p : obstacle_points_) in_robot.push_back(to_robot_frame(odom.value->pose, p));
      scan.scan = merge_points(scan.scan, in_robot, obstacle_margin_);
    }
    dynamic_gap::EgoMotion ego = odom.value->ego;
    ego.pose = odom.value->pose;  // surface tracking takes each step from the pose difference
    planner_.perceive(scan.scan, ego, scan.stamp);
    perceived_odom_ = *odom.value;
    perceived_scan_ = std::move(scan);
    skipped_.clear();
    ++perceived;
  }
  return perceived;
}

CycleResult PlanningCycle::plan(double now) {
  CycleResult result;
  const auto refuse = [&](std::string why) {
    result.reason = std::move(why);
    return result;
  };
  const std::string stale = buffer_.staleness(now);
  if (!stale.empty()) return refuse(stale);
  if (!skipped_.empty()) return refuse(skipped_);
  if (!perceived_scan_) return refuse("no scan perceived yet");
  const OrRefusal<StampedPath> path = buffer_.path();
  if (!path.value) return refuse(path.refusal);

  result.scan_stamp = perceived_scan_->stamp;
  result.pose = perceived_odom_.pose;
  const std::vector<dynamic_gap::Vec2> robot_path = path_in_robot_frame(path.value->points, result.pose);
  // The costmap's points the scan could not hold (behind a partial field of view, on NaN
  // beams, too near) are the planner's only memory of them: remembered obstacles.
  std::vector<dynamic_gap::Vec2> in_robot;
  in_robot.reserve(obstacle_points_.size());
  for (const dynamic_gap::Vec2& p : obstacle_points_) in_robot.push_back(to_robot_frame(result.pose, p));
  remembered_ = unmerged_points(perceived_scan_->scan, in_robot);
  planner_.plan(result.pose, robot_path, result.scan_stamp, result.output, remembered_);
  result.planned = true;
  result.reason = result.output.reason;
  result.command = result.output.command;
  return result;
}

void PlanningCycle::set_obstacle_points(std::vector<dynamic_gap::Vec2> odom_points, double margin) {
  obstacle_points_ = std::move(odom_points);
  obstacle_margin_ = margin;
}

void PlanningCycle::reconfigure(const dynamic_gap::PlannerConfig& config, bool restart_tracks) {
  if (!restart_tracks) {
    planner_.retune(config);
    return;
  }
  planner_ = dynamic_gap::Planner(config);
  perceived_scan_.reset();  // the new planner has perceived nothing; the next scan restarts it
}

}  // namespace dynamic_gap_ros
