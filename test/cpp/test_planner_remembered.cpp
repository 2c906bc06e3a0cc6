// Remembered obstacles (PlannerInput::remembered): points the scan does not show, e.g. a
// costmap's lethal cells behind a depth camera's 58 degree field of view, are obstacles for
// scoring and the safety filter.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "dynamic_gap/planner.hpp"

namespace dynamic_gap {
namespace {

// A 58 degree, 64-beam scan facing +x that sees nothing: open space ahead, nothing known
// behind. The goal is 2 m behind the robot.
PlannerInput open_camera_view() {
  PlannerInput in;
  const double fov = 58.0 * kPi / 180.0;
  in.scan.angle_min = -0.5 * fov;
  in.scan.angle_increment = fov / 63.0;
  in.scan.range_min = 0.45;
  in.scan.range_max = 5.0;
  in.scan.ranges.assign(64, std::numeric_limits<double>::infinity());
  in.path = {Vec2(-0.5, 0.0), Vec2(-1.0, 0.0), Vec2(-2.0, 0.0)};
  in.time = 1.0;
  return in;
}

// A wall across the way back, 1 m behind the robot, 2 m long: points every 5 cm.
std::vector<Vec2> wall_behind() {
  std::vector<Vec2> wall;
  for (int k = -20; k <= 20; ++k) wall.emplace_back(-1.0, 0.05 * k);
  return wall;
}

const TrajectoryCost* waypoint_cost(const PlannerOutput& out) {
  for (std::size_t i = 0; i < out.candidates.size(); ++i) {
    if (out.candidates[i].source == TrajectorySource::Waypoint) return &out.costs[i];
  }
  return nullptr;
}

TEST(PlannerRemembered, AWallOutsideTheFieldOfViewBlocksTheWayBack) {
  PlannerConfig config;
  config.robot.model = RobotModel::Holonomic;
  PlannerInput in = open_camera_view();
  {  // Nothing remembered: straight back to the goal through the unseen space.
    Planner planner(config);
    const PlannerOutput out = planner.update(in);
    ASSERT_EQ(out.status, Status::Ok) << out.reason;
    const TrajectoryCost* c = waypoint_cost(out);
    ASSERT_NE(c, nullptr);
    EXPECT_TRUE(c->safe());
    EXPECT_EQ(out.chosen.source, TrajectorySource::Waypoint);
    EXPECT_LT(out.command.linear_velocity.x(), 0.0);  // backing toward the goal
  }
  {  // The costmap remembers the wall: the way back collides where it meets the wall.
    Planner planner(config);
    in.remembered = wall_behind();
    const PlannerOutput out = planner.update(in);
    const TrajectoryCost* c = waypoint_cost(out);
    ASSERT_NE(c, nullptr);
    EXPECT_FALSE(c->safe());
    ASSERT_GE(c->first_collision, 1);
    // The first colliding pose is within r_infl of the wall (x = -1 m).
    const Trajectory& t = out.candidates[static_cast<std::size_t>(c - out.costs.data())];
    const double x = t.points[static_cast<std::size_t>(c->first_collision)].position.x();
    EXPECT_LE(x, -1.0 + config.robot.radius * config.robot.inflation_ratio + 1e-9);
    EXPECT_GE(out.command.linear_velocity.x(), -1e-9);  // not backing into the wall
  }
}

TEST(PlannerRemembered, ANonFiniteRememberedPointIsRefusedByName) {
  Planner planner;
  PlannerInput in = open_camera_view();
  in.remembered = {Vec2(std::nan(""), 0.0)};
  const PlannerOutput out = planner.update(in);
  EXPECT_EQ(out.status, Status::InvalidScan);
  EXPECT_NE(out.reason.find("remembered obstacle"), std::string::npos) << out.reason;
  EXPECT_EQ(out.command.linear_velocity.norm(), 0.0);
}

}  // namespace
}  // namespace dynamic_gap
