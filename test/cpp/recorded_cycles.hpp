/// @file recorded_cycles.hpp
/// @brief Test utility: planner inputs recorded in the simulator
///        (python/dynamic_gap/recorded_cycles.py writes them; its docstring has the format).
#pragma once

#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "dynamic_gap/planner.hpp"

namespace dynamic_gap::testing {

/// The directory of the recorded data (test/data), set by test/cpp/CMakeLists.txt.
inline std::string test_data_path(const std::string& name) {
  return std::string(DYNAMIC_GAP_TEST_DATA) + "/" + name;
}

struct RecordedCycles {
  std::string planner, robot;   ///< the recipe: "dgap+", "holonomic", ...
  std::vector<PlannerInput> cycles;
};

namespace recorded_detail {
inline double range_value(const std::string& token) {
  if (token == "n") return std::numeric_limits<double>::quiet_NaN();
  if (token == "i") return std::numeric_limits<double>::infinity();
  if (token == "-i") return -std::numeric_limits<double>::infinity();
  return std::stod(token) / 1000.0;
}
inline std::istringstream expect(const std::string& line, const std::string& tag) {
  std::istringstream in(line);
  std::string got;
  in >> got;
  if (got != tag) throw std::runtime_error("recorded cycles: expected '" + tag + "', got '" + got + "'");
  return in;
}
}  // namespace recorded_detail

/// Reads a recorded-cycles file; throws std::runtime_error on a malformed one.
inline RecordedCycles read_recorded_cycles(const std::string& path) {
  std::ifstream file(path);
  if (!file) throw std::runtime_error("recorded cycles: cannot open " + path);
  std::string line;
  std::getline(file, line);
  if (line != "dynamic_gap-cycles 1") throw std::runtime_error("recorded cycles: not a v1 file: " + path);
  RecordedCycles rec;
  std::getline(file, line);
  recorded_detail::expect(line, "recipe") >> rec.planner >> rec.robot;
  std::getline(file, line);
  LaserScan geometry;
  std::size_t beams = 0;
  recorded_detail::expect(line, "scan") >> geometry.angle_min >> geometry.angle_increment >>
      geometry.range_min >> geometry.range_max >> beams;
  while (std::getline(file, line)) {
    PlannerInput in;
    in.scan = geometry;
    std::size_t path_points = 0;
    std::istringstream head = recorded_detail::expect(line, "cycle");
    head >> in.time >> in.odom_pose.position.x() >> in.odom_pose.position.y() >> in.odom_pose.yaw >>
        in.ego.linear_velocity.x() >> in.ego.linear_velocity.y() >> in.ego.angular_velocity >> path_points;
    in.path.resize(path_points);
    for (Vec2& p : in.path) head >> p.x() >> p.y();
    if (!head || !std::getline(file, line)) throw std::runtime_error("recorded cycles: truncated cycle in " + path);
    std::istringstream ranges = recorded_detail::expect(line, "ranges");
    std::string token;
    while (ranges >> token) in.scan.ranges.push_back(recorded_detail::range_value(token));
    if (in.scan.ranges.size() != beams) throw std::runtime_error("recorded cycles: wrong beam count in " + path);
    rec.cycles.push_back(std::move(in));
  }
  return rec;
}

}  // namespace dynamic_gap::testing
