#include "dynamic_gap/switching.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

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
  require_config(std::isfinite(evasion_clearance) && evasion_clearance >= 0.0, "switching.evasion_clearance",
                 "finite and >= 0", evasion_clearance);
  require_config(std::isfinite(evasion_lookahead) && evasion_lookahead > 0.0, "switching.evasion_lookahead",
                 "finite and > 0", evasion_lookahead);
  require_config(std::isfinite(evasion_speed) && evasion_speed >= 0.0, "switching.evasion_speed",
                 "finite and >= 0", evasion_speed);
  require_config(std::isfinite(evasion_tolerance) && evasion_tolerance >= 0.0, "switching.evasion_tolerance",
                 "finite and >= 0", evasion_tolerance);
}

namespace {
const char* reason_text(SwitchReason r) {
  switch (r) {
    case SwitchReason::NoCurrent: return "no_current";
    case SwitchReason::NewGoal: return "new_goal";
    case SwitchReason::FinishedTime: return "finished_time";
    case SwitchReason::FinishedDistance: return "finished_distance";
    case SwitchReason::CollisionCourse: return "collision_course";
    case SwitchReason::Evade: return "evade";
    case SwitchReason::Infeasible: return "infeasible";
    case SwitchReason::Keep: return "keep";
  }
  return "unknown";
}
}  // namespace

std::string switch_reason_name(SwitchReason r) { return reason_text(r); }

SwitchDecision decide_switch(const std::optional<CurrentTrajectory>& current,
                             const SwitchingConfig& config) {
  SwitchDecision out;
  decide_switch(current, config, out);
  return out;
}

namespace {
/// out = {sw, r, "<reason name>[: <detail>]"}, the detail printf-formatted into out.detail's
/// own buffer: a switch happens every few cycles and must not allocate.
template <typename... Args>
void decide(SwitchDecision& out, bool sw, SwitchReason r, const char* format = nullptr, Args... args) {
  out.switch_trajectory = sw;
  out.reason = r;
  char text[224];
  int n = std::snprintf(text, sizeof text, "%s", reason_text(r));
  if (format != nullptr) {
    n += std::snprintf(text + n, sizeof text - static_cast<std::size_t>(n), ": ");
    n += std::snprintf(text + n, sizeof text - static_cast<std::size_t>(n), format, args...);
  }
  out.detail.assign(text, static_cast<std::size_t>(std::clamp(n, 0, static_cast<int>(sizeof text) - 1)));
}
}  // namespace

void decide_switch(const std::optional<CurrentTrajectory>& current, const SwitchingConfig& config,
                   SwitchDecision& out) {
  config.validate();
  if (!current || current->trajectory.empty()) return decide(out, true, SwitchReason::NoCurrent);
  const CurrentTrajectory& c = *current;
  if (c.goal_moved > config.new_goal_distance) {
    return decide(out, true, SwitchReason::NewGoal, "the goal moved %g m > %g m", c.goal_moved,
                  config.new_goal_distance);
  }
  const double duration = c.trajectory.duration();
  if (c.elapsed >= duration - config.finish_time_margin) {
    return decide(out, true, SwitchReason::FinishedTime, "elapsed %g s >= duration %g s - margin %g s",
                  c.elapsed, duration, config.finish_time_margin);
  }
  const double to_end = (c.trajectory.points.back().position - c.robot_position).norm();
  if (to_end <= config.finish_distance) {
    return decide(out, true, SwitchReason::FinishedDistance, "%g m from its end <= %g m", to_end,
                  config.finish_distance);
  }
  if (!std::isfinite(c.cost)) return decide(out, true, SwitchReason::CollisionCourse, "re-scored cost %g", c.cost);
  const bool clearer = c.alternative_clearance > c.moving_clearance &&
                       c.alternative_clearance >= c.moving_clearance + config.evasion_tolerance;
  if (c.moving_clearance < config.evasion_clearance && clearer) {
    return decide(out, true, SwitchReason::Evade, "%g m from a moving obstacle < %g m; an alternative keeps %g m",
                  c.moving_clearance, config.evasion_clearance, c.alternative_clearance);
  }
  if (!c.feasible) return decide(out, true, SwitchReason::Infeasible, "%s", "its gap is no longer feasible");
  return decide(out, false, SwitchReason::Keep);
}

}  // namespace dynamic_gap
