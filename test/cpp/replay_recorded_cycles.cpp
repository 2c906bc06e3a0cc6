// A recorded scene replayed through the Planner, with nothing else in the process: for
// profilers (perf, heaptrack) and for the C++ side of the Python-overhead measurement.
//   replay_recorded_cycles [FILE] [PASSES]   (default: test/data/factory_15_cycles.txt, 20)
// Prints the median of the core's own cycle timer and of the wall time of update() (µs).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "recorded_cycles.hpp"

using dynamic_gap::testing::read_recorded_cycles;
using dynamic_gap::testing::test_data_path;

int main(int argc, char** argv) {
  const std::string file = argc > 1 && *argv[1] ? argv[1] : test_data_path("factory_15_cycles.txt");
  const int passes = argc > 2 ? std::atoi(argv[2]) : 20;
  const auto rec = read_recorded_cycles(file);
  dynamic_gap::PlannerConfig config;
  config.robot.model = rec.robot == "holonomic" ? dynamic_gap::RobotModel::Holonomic
                                                : dynamic_gap::RobotModel::DifferentialDrive;
  dynamic_gap::Planner planner(config);
  dynamic_gap::PlannerOutput out;
  std::vector<double> core_us, wall_us;
  const double pass_time = rec.cycles.back().time - rec.cycles.front().time + 0.1;
  for (int p = 0; p < passes; ++p) {
    for (dynamic_gap::PlannerInput in : rec.cycles) {
      in.time += p * pass_time;
      const auto t0 = std::chrono::steady_clock::now();
      planner.update(in, out);
      const auto t1 = std::chrono::steady_clock::now();
      core_us.push_back(1000.0 * out.timings.total);
      wall_us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
    }
  }
  auto median = [](std::vector<double> v) {
    std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
    return v[v.size() / 2];
  };
  std::printf("%zu cycles: core timer median %.1f us, update() wall median %.1f us\n", core_us.size(),
              median(core_us), median(wall_us));
  return 0;
}
