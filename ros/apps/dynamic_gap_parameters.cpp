// dynamic_gap_parameters: prints every parameter of the node and the plugin (the core's
// dotted names and the ROS layer's) with type, default, unit and meaning.
//   --markdown   the rows as a markdown table (docs/parameters.md is generated from the table itself)
//   (default)    tab-separated name, type, default, unit, meaning (read by the tests)
#include <iostream>
#include <string>

#include "dynamic_gap_ros/parameter_table.hpp"
#include "dynamic_gap_ros/parameters.hpp"

int main(int argc, char** argv) {
  const bool markdown = argc > 1 && std::string(argv[1]) == "--markdown";
  const dynamic_gap::PlannerConfig defaults;
  const auto line = [&](const std::string& name, const std::string& type, const std::string& value,
                        const std::string& unit, const std::string& meaning) {
    if (markdown) {
      std::cout << "| `" << name << "` | " << type << " | " << value << " | " << unit << " | " << meaning << " |\n";
    } else {
      std::cout << name << '\t' << type << '\t' << value << '\t' << unit << '\t' << meaning << '\n';
    }
  };
  if (markdown) std::cout << "| name | type | default | unit | meaning |\n|---|---|---|---|---|\n";
  for (const dynamic_gap_ros::ParameterInfo& row : dynamic_gap_ros::parameter_table()) {
    line(row.name, dynamic_gap_ros::type_name(row.type), dynamic_gap_ros::value_text(row, defaults), row.unit,
         row.meaning);
  }
  for (const dynamic_gap_ros::RosParameterInfo& row : dynamic_gap_ros::ros_parameter_table()) {
    line(row.name, row.type, row.default_value, row.unit, row.meaning);
  }
  return 0;
}
