// The /diagnostics message of a window: keys, values, level (no master needed).
#include <gtest/gtest.h>

#include <map>
#include <string>

#include "dynamic_gap_ros/cycle_diagnostics.hpp"

using namespace dynamic_gap_ros;

namespace {
std::map<std::string, std::string> values(const diagnostic_msgs::DiagnosticStatus& s) {
  std::map<std::string, std::string> m;
  for (const auto& kv : s.values) m[kv.key] = kv.value;
  return m;
}

WindowSummary window(double cycle_max) {
  WindowSummary w;
  w.start = 10.0;
  w.end = 11.0;
  w.cycles = 10;
  w.last_status = "ok";
  w.stages = {{"cycle", 10, 1.25, cycle_max}, {"perception", 9, 0.0123, 0.05}, {"total", 9, 0.5, 0.75}};
  return w;
}
}  // namespace

TEST(CycleDiagnostics, MessageCarriesEveryStageAndTheCounts) {
  const diagnostic_msgs::DiagnosticArray a = diagnostics_message(window(2.0), 0.1, "/dynamic_gap", ros::Time(11.0));
  EXPECT_EQ(a.header.stamp, ros::Time(11.0));
  ASSERT_EQ(a.status.size(), 1u);
  const diagnostic_msgs::DiagnosticStatus& s = a.status[0];
  EXPECT_EQ(s.name, "dynamic_gap: planning cycle");
  EXPECT_EQ(s.hardware_id, "/dynamic_gap");
  EXPECT_EQ(s.level, diagnostic_msgs::DiagnosticStatus::OK);
  EXPECT_EQ(s.message, "cycle median 1.25 ms, max 2 ms");
  const auto v = values(s);
  EXPECT_EQ(v.at("cycles"), "10");
  EXPECT_EQ(v.at("planned cycles"), "9");
  EXPECT_EQ(v.at("window (s)"), "1");
  EXPECT_EQ(v.at("planning period (ms)"), "100");
  EXPECT_EQ(v.at("cycle median (ms)"), "1.25");
  EXPECT_EQ(v.at("cycle max (ms)"), "2");
  EXPECT_EQ(v.at("perception median (ms)"), "0.0123");  // microseconds keep their digits
  EXPECT_EQ(v.at("total max (ms)"), "0.75");
  EXPECT_EQ(v.at("last status"), "ok");
}

TEST(CycleDiagnostics, WarnsWhenACycleOverranThePlanningPeriod) {
  const auto over = diagnostics_message(window(120.0), 0.1, "n", ros::Time(11.0)).status[0];
  EXPECT_EQ(over.level, diagnostic_msgs::DiagnosticStatus::WARN);
  EXPECT_EQ(over.message, "slowest cycle 120 ms exceeds the planning period 100 ms");
  // Exactly the period still fits.
  EXPECT_EQ(diagnostics_message(window(100.0), 0.1, "n", ros::Time(11.0)).status[0].level,
            diagnostic_msgs::DiagnosticStatus::OK);
  // An unknown period (0) never warns.
  EXPECT_EQ(diagnostics_message(window(120.0), 0.0, "n", ros::Time(11.0)).status[0].level,
            diagnostic_msgs::DiagnosticStatus::OK);
}

TEST(CycleDiagnostics, SamplesOfARefusedAndOfAPlannedCycle) {
  CycleResult refused;
  refused.reason = "no goal";
  const std::vector<StageSample> r = cycle_samples(refused, 0.3);
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0], StageSample("cycle", 0.3));

  CycleResult planned;
  planned.planned = true;
  planned.output.timings.perception = 0.01;
  planned.output.timings.scoring = 0.2;
  planned.output.timings.total = 0.5;
  const std::vector<StageSample> p = cycle_samples(planned, 0.7);
  ASSERT_EQ(p.size(), 10u);  // the cycle and the nine fields of StageTimings
  EXPECT_EQ(p[0], StageSample("cycle", 0.7));
  EXPECT_EQ(p[1], StageSample("perception", 0.01));
  EXPECT_EQ(p[7], StageSample("scoring", 0.2));
  EXPECT_EQ(p[9], StageSample("total", 0.5));
}
