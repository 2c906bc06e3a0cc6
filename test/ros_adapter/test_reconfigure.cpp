// dynamic_reconfigure's values <-> PlannerConfig (no server, no master): every cfg name maps
// to its dotted parameter, both ways.
#include <gtest/gtest.h>

#include <boost/any.hpp>
#include <dynamic_reconfigure/DoubleParameter.h>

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
  // Distinct values in every tunable survive PlannerConfig -> cfg -> PlannerConfig.
  dynamic_gap::DynamicGapConfig values = reconfigure_values(dynamic_gap::PlannerConfig{});
  double v = 0.1;
  for (const auto& desc : dynamic_gap::DynamicGapConfig::__getParamDescriptions__()) {
    dynamic_reconfigure::Config msg;
    dynamic_reconfigure::DoubleParameter p;
    p.name = desc->name;
    p.value = (v += 0.01);
    msg.doubles.push_back(p);
    values.__fromMessage__(msg);
  }
  const dynamic_gap::DynamicGapConfig again = reconfigure_values(apply_reconfigure(values, dynamic_gap::PlannerConfig{}));
  for (const auto& desc : dynamic_gap::DynamicGapConfig::__getParamDescriptions__()) {
    boost::any a, b;
    desc->getValue(values, a);
    desc->getValue(again, b);
    EXPECT_EQ(boost::any_cast<double>(a), boost::any_cast<double>(b)) << desc->name;
  }
}
