// Parameter loading from a parameter tree (what a NodeHandle's namespace holds), without a
// master: defaults, nested names, and errors that name the parameter and the value.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <string>

#include "dynamic_gap_ros/parameter_table.hpp"
#include "dynamic_gap_ros/parameters.hpp"

using namespace dynamic_gap_ros;
using XmlRpc::XmlRpcValue;

namespace {

std::string load_error(const XmlRpcValue& tree) {
  try {
    load_parameters(tree, "~");
  } catch (const ParameterError& e) {
    return e.what();
  }
  return "no throw";
}

}  // namespace

TEST(Parameters, NothingSetGivesTheDefaults) {
  const LoadedParameters p = load_parameters(XmlRpcValue(), "~");
  const dynamic_gap::PlannerConfig defaults;
  EXPECT_EQ(p.planner.robot.radius, defaults.robot.radius);
  EXPECT_EQ(p.planner.mode, dynamic_gap::PlannerMode::DynamicGapPlus);
  EXPECT_EQ(p.ros.base_frame, "base_link");
  EXPECT_EQ(p.ros.odom_frame, "odom");
  EXPECT_EQ(p.ros.scan_timeout, 0.5);
  EXPECT_EQ(p.ros.plan_rate, 10.0);
  EXPECT_TRUE(p.ros.markers.enabled);
  EXPECT_TRUE(p.ignored.empty());
}

TEST(Parameters, NestedNamesSetTheCoreAndRosFields) {
  XmlRpcValue t;
  t["robot"]["radius"] = 0.15;
  t["robot"]["model"] = std::string("diffdrive");
  t["robot"]["max_linear_velocity"] = 1;  // an int for a double: YAML writes 1, not 1.0
  t["mode"] = std::string("static-gap");
  t["perception"]["estimation"]["process_noise"] = 0.2;
  t["perception"]["scan"]["max_fill_beams"] = 5;
  t["projection"]["enabled"] = false;
  t["base_frame"] = std::string("base_footprint");
  t["markers"]["tubes"] = false;
  t["scan_timeout"] = 0.25;
  const LoadedParameters p = load_parameters(t, "~");
  EXPECT_EQ(p.planner.robot.radius, 0.15);
  EXPECT_EQ(p.planner.robot.model, dynamic_gap::RobotModel::DifferentialDrive);
  EXPECT_EQ(p.planner.robot.max_linear_velocity, 1.0);
  EXPECT_EQ(p.planner.mode, dynamic_gap::PlannerMode::StaticGap);
  EXPECT_EQ(p.planner.perception.estimation.process_noise, 0.2);
  EXPECT_EQ(p.planner.perception.scan.max_fill_beams, 5);
  EXPECT_FALSE(p.planner.projection.enabled);
  EXPECT_EQ(p.ros.base_frame, "base_footprint");
  EXPECT_FALSE(p.ros.markers.tubes);
  EXPECT_TRUE(p.ros.markers.chosen);
  EXPECT_EQ(p.ros.scan_timeout, 0.25);
}

TEST(Parameters, BadValuesNameTheParameterAndTheValue) {
  XmlRpcValue t;
  t["robot"]["radius"] = -0.1;
  EXPECT_EQ(load_error(t), "~robot.radius must be finite and > 0 (got -0.1)");

  t = XmlRpcValue();
  t["robot"]["radius"] = std::string("big");
  EXPECT_EQ(load_error(t), "~robot.radius must be a number (got 'big')");

  t = XmlRpcValue();
  t["perception"]["scan"]["max_fill_beams"] = 2.5;
  EXPECT_EQ(load_error(t), "~perception.scan.max_fill_beams must be an integer (got 2.5)");

  t = XmlRpcValue();
  t["projection"]["enabled"] = std::string("yes");
  EXPECT_EQ(load_error(t), "~projection.enabled must be true or false (got 'yes')");

  t = XmlRpcValue();
  t["mode"] = std::string("fast");
  EXPECT_EQ(load_error(t), "~mode must be one of dgap+, dgap, static-gap (got 'fast')");

  t = XmlRpcValue();
  t["horizon"]["step"] = 6.0;  // a combination: step > horizon (5 s)
  EXPECT_EQ(load_error(t), "~horizon.step must be <= horizon.horizon (got 6)");

  t = XmlRpcValue();
  t["scan_timeout"] = -1.0;
  EXPECT_EQ(load_error(t), "~scan_timeout must be finite and > 0 (got -1)");

  t = XmlRpcValue();
  t["markers"]["enabled"] = 1;
  EXPECT_EQ(load_error(t), "~markers.enabled must be true or false (got 1)");
}

TEST(Parameters, TyposInOurGroupsAreErrorsOtherNamesAreReported) {
  XmlRpcValue t;
  t["robot"]["radus"] = 0.2;
  EXPECT_EQ(load_error(t), "unknown parameter '~robot.radus' (a typo? every name is in docs/parameters.md)");
  t = XmlRpcValue();
  t["markers"]["gapz"] = true;
  EXPECT_NE(load_error(t).find("unknown parameter '~markers.gapz'"), std::string::npos);
  t = XmlRpcValue();
  t["robot_max_linear_velocity"] = 0.3;  // a dynamic_reconfigure name left on the server
  t["some_tool"]["setting"] = 1;
  const LoadedParameters p = load_parameters(t, "~");
  // The reconfigure server's own copy is silently left alone (it does not set the value);
  // a name that is nobody's is reported.
  EXPECT_EQ(p.ignored, (std::vector<std::string>{"some_tool.setting"}));
  EXPECT_EQ(p.planner.robot.max_linear_velocity, dynamic_gap::PlannerConfig{}.robot.max_linear_velocity);
}

TEST(ParameterTable, EveryRowReachesItsOwnFieldOnce) {
  // Writing a distinct value through each row and reading all rows back: a row pointing at
  // another row's field (a copy-paste slip) would read back the wrong value.
  dynamic_gap::PlannerConfig c;
  std::set<std::string> names;
  double v = 1.0;
  for (const ParameterInfo& row : parameter_table()) {
    EXPECT_TRUE(names.insert(row.name).second) << row.name << " twice";
    if (row.type == ParameterType::Double) row.as_double(c) = (v += 1.0);
  }
  v = 1.0;
  for (const ParameterInfo& row : parameter_table()) {
    if (row.type == ParameterType::Double) EXPECT_EQ(row.as_double(c), (v += 1.0)) << row.name;
  }
  EXPECT_GE(names.size(), 70u);
}

// The plugin's goal and refusal settings: 0 switches the floor / the patience off, a
// negative value is an error naming the parameter; the values reach the ROS-layer config.
TEST(Parameters, PluginGoalAndPatienceSettings) {
  XmlRpcValue t;
  t["refusal_patience"] = 0.0;
  t["min_in_place_angular_velocity"] = 0.6;
  t["latch_xy_goal_tolerance"] = true;
  t["use_costmap"] = false;
  const LoadedParameters p = load_parameters(t);
  EXPECT_EQ(p.ros.refusal_patience, 0.0);
  EXPECT_EQ(p.ros.min_in_place_angular_velocity, 0.6);
  EXPECT_TRUE(p.ros.latch_xy_goal_tolerance);
  EXPECT_FALSE(p.ros.use_costmap);
  EXPECT_TRUE(p.ignored.empty());

  t = XmlRpcValue();
  t["refusal_patience"] = -0.5;
  EXPECT_EQ(load_error(t), "~refusal_patience must be finite and >= 0 (got -0.5)");
  t = XmlRpcValue();
  t["min_in_place_angular_velocity"] = -0.5;
  EXPECT_EQ(load_error(t), "~min_in_place_angular_velocity must be finite and >= 0 (got -0.5)");
  t = XmlRpcValue();
  t["latch_xy_goal_tolerance"] = 1;
  EXPECT_EQ(load_error(t), "~latch_xy_goal_tolerance must be true or false (got 1)");
}

// diagnostics_period: 1 s by default, 0 switches the publication off, a negative or
// non-finite value is an error naming the parameter and the value.
TEST(Parameters, DiagnosticsPeriod) {
  EXPECT_EQ(load_parameters(XmlRpcValue(), "~").ros.diagnostics_period, 1.0);
  XmlRpcValue t;
  t["diagnostics_period"] = 0.0;
  EXPECT_EQ(load_parameters(t).ros.diagnostics_period, 0.0);
  t["diagnostics_period"] = 2.5;
  EXPECT_EQ(load_parameters(t).ros.diagnostics_period, 2.5);
  t["diagnostics_period"] = -1.0;
  EXPECT_EQ(load_error(t), "~diagnostics_period must be finite and >= 0 (got -1)");
  t["diagnostics_period"] = "often";
  EXPECT_EQ(load_error(t), "~diagnostics_period must be a number (got 'often')");
}
