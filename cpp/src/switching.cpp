#include "dynamic_gap/switching.hpp"

#include <cmath>
#include <sstream>

#include "dynamic_gap/errors.hpp"

namespace dynamic_gap {

void SwitchingConfig::validate() const {
  require_config(std::isfinite(finish_time_margin) && finish_time_margin >= 0.0,
                 "switching.finish_time_margin", "finite and >= 0", finish_time_margin);
  require_config(std::isfinite(finish_distance) && finish_distance >= 0.0,
                 "switching.finish_distance", "finite and >= 0", finish_distance);
  require_config(std::isfinite(rescore_lookahead) && rescore_lookahead >= 0.0,
                 "switching.rescore_lookahead", "finite and >= 0", rescore_lookahead);
  require_config(new_goal_distance > 0.0, "switching.new_goal_distance", "> 0", new_goal_distance);
}

std::string switch_reason_name(SwitchReason r) {
  switch (r) {
    case SwitchReason::NoCurrent: return "no_current";
    case SwitchReason::NewGoal: return "new_goal";
    case SwitchReason::FinishedTime: return "finished_time";
    case SwitchReason::FinishedDistance: return "finished_distance";
    case SwitchReason::CollisionCourse: return "collision_course";
    case SwitchReason::Infeasible: return "infeasible";
    case SwitchReason::Keep: return "keep";
  }
  return "unknown";
}

SwitchDecision decide_switch(const std::optional<CurrentTrajectory>& current,
                             const SwitchingConfig& config) {
  config.validate();
  auto decide = [](bool sw, SwitchReason r, const std::string& detail) {
    return SwitchDecision{sw, r, switch_reason_name(r) + (detail.empty() ? "" : ": " + detail)};
  };
  if (!current || current->trajectory.empty()) {
    return decide(true, SwitchReason::NoCurrent, "");
  }
  const CurrentTrajectory& c = *current;
  std::ostringstream os;
  if (c.goal_moved > config.new_goal_distance) {
    os << "the goal moved " << c.goal_moved << " m > " << config.new_goal_distance << " m";
    return decide(true, SwitchReason::NewGoal, os.str());
  }
  const double duration = c.trajectory.duration();
  if (c.elapsed >= duration - config.finish_time_margin) {
    os << "elapsed " << c.elapsed << " s >= duration " << duration << " s - margin "
       << config.finish_time_margin << " s";
    return decide(true, SwitchReason::FinishedTime, os.str());
  }
  const double to_end = (c.trajectory.points.back().position - c.robot_position).norm();
  if (to_end <= config.finish_distance) {
    os << to_end << " m from its end <= " << config.finish_distance << " m";
    return decide(true, SwitchReason::FinishedDistance, os.str());
  }
  if (!std::isfinite(c.cost)) {
    os << "re-scored cost " << c.cost;
    return decide(true, SwitchReason::CollisionCourse, os.str());
  }
  if (!c.feasible) return decide(true, SwitchReason::Infeasible, "its gap is no longer feasible");
  return decide(false, SwitchReason::Keep, "");
}

}  // namespace dynamic_gap
