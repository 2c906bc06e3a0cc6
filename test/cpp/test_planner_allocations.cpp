// Issue 14: the planning cycle allocates nothing on the heap in steady state. A recorded
// Factory scene with 15 agents (test/data/factory_15_cycles.txt, 200 cycles) is replayed
// twice through one Planner; the second pass, which sees nothing the first did not (the
// same scans, tracks and candidates), is counted.
#include <gtest/gtest.h>

#include "allocation_counter.hpp"
#include "dynamic_gap/planner.hpp"
#include "recorded_cycles.hpp"

namespace dynamic_gap::testing {
namespace {

PlannerConfig recorded_config(const RecordedCycles& rec) {
  PlannerConfig config;
  config.mode = PlannerMode::DynamicGapPlus;
  config.robot.model = rec.robot == "holonomic" ? RobotModel::Holonomic : RobotModel::DifferentialDrive;
  return config;
}

TEST(PlannerAllocations, RecordedSceneIsReadAsRecorded) {
  const RecordedCycles rec = read_recorded_cycles(test_data_path("factory_15_cycles.txt"));
  ASSERT_EQ(rec.cycles.size(), 200u);
  EXPECT_EQ(rec.planner, "dgap+");
  EXPECT_EQ(rec.robot, "holonomic");
  for (const PlannerInput& in : rec.cycles) {
    ASSERT_EQ(in.scan.ranges.size(), 512u);
    ASSERT_FALSE(in.path.empty());
  }
  // The Factory's start and first cycle, as the simulator recorded them.
  EXPECT_DOUBLE_EQ(rec.cycles[0].odom_pose.position.x(), 2.0);
  EXPECT_DOUBLE_EQ(rec.cycles[0].odom_pose.position.y(), 2.5);
  EXPECT_NEAR(rec.cycles[1].time - rec.cycles[0].time, 0.1, 1e-9);
}

TEST(PlannerAllocations, NoneInSteadyStateOverARecordedScene) {
  if (!kAllocationCounterAvailable) GTEST_SKIP() << "AddressSanitizer owns malloc: nothing to count";
  const RecordedCycles rec = read_recorded_cycles(test_data_path("factory_15_cycles.txt"));
  Planner planner(recorded_config(rec));
  PlannerOutput out;
  PlannerInput in = rec.cycles.front();
  const double pass = rec.cycles.back().time - rec.cycles.front().time + 0.1;
  auto replay = [&](double time_offset, int& ok_cycles, long& candidates) {
    for (const PlannerInput& c : rec.cycles) {
      in.scan.ranges = c.scan.ranges;  // same size: no allocation
      in.ego = c.ego;
      in.odom_pose = c.odom_pose;
      in.path.assign(c.path.begin(), c.path.end());  // within the capacity reserved below
      in.time = c.time + time_offset;
      planner.update(in, out);
      ok_cycles += out.status == Status::Ok;
      candidates += static_cast<long>(out.candidates.size());
    }
  };
  std::size_t longest_path = 0;
  for (const PlannerInput& c : rec.cycles) longest_path = std::max(longest_path, c.path.size());
  in.path.reserve(longest_path);

  int warm_ok = 0;
  long warm_candidates = 0;
  replay(0.0, warm_ok, warm_candidates);
  int ok = 0;
  long candidates = 0;
  long allocations = 0;
  {
    CountedAllocations counted;
    replay(pass, ok, candidates);
    allocations = counted.count();
  }
  // The counted pass planned for real: most cycles Ok, with candidates to score.
  EXPECT_GE(ok, 150);
  EXPECT_GE(candidates, 3 * 150);
  EXPECT_EQ(allocations, 0) << "heap allocations in 200 steady-state cycles";
}

}  // namespace
}  // namespace dynamic_gap::testing
