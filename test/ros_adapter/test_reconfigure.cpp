// dynamic_reconfigure's values <-> PlannerConfig (no server, no master): every cfg name maps
// to its dotted parameter, both ways.
#include <gtest/gtest.h>

#include <boost/any.hpp>
#include <algorithm>
#include <set>
#include <string>

#include <dynamic_reconfigure/BoolParameter.h>
#include <dynamic_reconfigure/DoubleParameter.h>
#include <dynamic_reconfigure/IntParameter.h>

#include "dynamic_gap_ros/parameter_table.hpp"
#include "dynamic_gap_ros/reconfigure.hpp"

using namespace dynamic_gap_ros;

TEST(Reconfigure, EveryTunableReachesItsDottedParameter) {
  dynamic_gap::PlannerConfig c;
  c.robot.max_linear_velocity = 0.7;
  c.perception.estimation.bearing_noise = 0.02;
  dynamic_gap::DynamicGapConfig values = reconfigure_values(c);
  EXPECT_EQ(values.robot_max_linear_velocity, 0.7);
  EXPECT_EQ(values.perception_estimation_bearing_noise, 0.02);
  EXPECT_EQ(values.horizon_horizon, c.horizon.horizon);

  values.scoring_terminal_weight = 3.0;
  values.robot_inflation_ratio = 1.25;
  values.horizon_horizon = 4.0;
  const dynamic_gap::PlannerConfig back = apply_reconfigure(values, c);
  EXPECT_EQ(back.scoring.terminal_weight, 3.0);
  EXPECT_EQ(back.robot.inflation_ratio, 1.25);
  EXPECT_EQ(back.horizon.horizon, 4.0);
  EXPECT_EQ(back.robot.max_linear_velocity, 0.7);
  EXPECT_EQ(back.robot.radius, c.robot.radius);  // not a tunable: untouched
}

TEST(Reconfigure, RoundTripKeepsEveryValue) {
  // Distinct values in every tunable (doubles, ints and flags) survive
  // PlannerConfig -> cfg -> PlannerConfig.
  dynamic_gap::DynamicGapConfig values = reconfigure_values(dynamic_gap::PlannerConfig{});
  double v = 0.1;
  int n = 3;
  for (const auto& desc : dynamic_gap::DynamicGapConfig::__getParamDescriptions__()) {
    dynamic_reconfigure::Config msg;
    if (desc->type == "double") {
      dynamic_reconfigure::DoubleParameter p;
      p.name = desc->name;
      p.value = (v += 0.01);
      msg.doubles.push_back(p);
    } else if (desc->type == "int") {
      dynamic_reconfigure::IntParameter p;
      p.name = desc->name;
      p.value = ++n;
      msg.ints.push_back(p);
    } else {
      ASSERT_EQ(desc->type, "bool") << desc->name;
      dynamic_reconfigure::BoolParameter p;
      p.name = desc->name;
      p.value = false;  // every flag defaults to true
      msg.bools.push_back(p);
    }
    values.__fromMessage__(msg);
  }
  const dynamic_gap::DynamicGapConfig again = reconfigure_values(apply_reconfigure(values, dynamic_gap::PlannerConfig{}));
  for (const auto& desc : dynamic_gap::DynamicGapConfig::__getParamDescriptions__()) {
    boost::any a, b;
    desc->getValue(values, a);
    desc->getValue(again, b);
    if (desc->type == "double") EXPECT_EQ(boost::any_cast<double>(a), boost::any_cast<double>(b)) << desc->name;
    if (desc->type == "int") EXPECT_EQ(boost::any_cast<int>(a), boost::any_cast<int>(b)) << desc->name;
    if (desc->type == "bool") EXPECT_EQ(boost::any_cast<bool>(a), boost::any_cast<bool>(b)) << desc->name;
  }
}

TEST(Reconfigure, CoversEveryRunTimeRowOfTheTable) {
  // cfg/DynamicGap.cfg is made from parameters.yaml: every run-time row, by type, and no other.
  std::set<std::string> cfg, table;
  for (const auto& desc : dynamic_gap::DynamicGapConfig::__getParamDescriptions__()) cfg.insert(desc->name);
  for (const ParameterInfo& row : parameter_table()) {
    std::string flat = row.name;
    std::replace(flat.begin(), flat.end(), '.', '_');
    if (row.run_time != RunTime::Startup) table.insert(flat);
  }
  EXPECT_EQ(cfg, table);
  EXPECT_GT(cfg.size(), 50u);  // about 60 run-time rows; the hand-written cfg had 12
  dynamic_gap::PlannerConfig c;
  c.perception.scan.max_fill_beams = 7;
  c.projection.enabled = false;
  const dynamic_gap::DynamicGapConfig values = reconfigure_values(c);
  EXPECT_EQ(values.perception_scan_max_fill_beams, 7);
  EXPECT_FALSE(values.projection_enabled);
}

TEST(Reconfigure, OnlyPerceptionChangesRestartTheTracks) {
  const dynamic_gap::PlannerConfig before;
  dynamic_gap::PlannerConfig after = before;
  after.scoring.terminal_weight = 2.0;
  after.robot.max_linear_velocity = 0.3;
  after.projection.enabled = false;
  EXPECT_FALSE(restarts_tracks(before, after));
  after.perception.estimation.range_noise = 0.05;
  EXPECT_TRUE(restarts_tracks(before, after));
}
