#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "dynamic_gap/rollout.hpp"

namespace py = pybind11;

namespace dynamic_gap::python {

// Trajectory / TrajectoryPoint are bound in bind_trajectory.cpp, GapTube by propagation.
void bind_rollout(py::module_& m) {
  py::enum_<RobotModel>(m, "RobotModel")
      .value("HOLONOMIC", RobotModel::Holonomic)
      .value("DIFFERENTIAL_DRIVE", RobotModel::DifferentialDrive);

  py::enum_<Drive>(m, "Drive", "Nose first, or tail first (a differential drive's reverse escape).")
      .value("FORWARD", Drive::Forward)
      .value("REVERSE", Drive::Reverse);

  py::class_<RolloutConfig>(m, "RolloutConfig")
      .def(py::init<>())
      .def_readwrite("step", &RolloutConfig::step)
      .def_readwrite("horizon", &RolloutConfig::horizon)
      .def_readwrite("max_speed", &RolloutConfig::max_speed)
      .def_readwrite("model", &RolloutConfig::model)
      .def_readwrite("max_angular_velocity", &RolloutConfig::max_angular_velocity)
      .def_readwrite("heading_gain", &RolloutConfig::heading_gain)
      .def_readwrite("integration_step", &RolloutConfig::integration_step)
      .def_readwrite("pass_distance", &RolloutConfig::pass_distance)
      .def_readwrite("trail_gain", &RolloutConfig::trail_gain)
      .def_readwrite("max_linear_acceleration", &RolloutConfig::max_linear_acceleration)
      .def_readwrite("max_angular_acceleration", &RolloutConfig::max_angular_acceleration)
      .def_readwrite("max_reverse_speed", &RolloutConfig::max_reverse_speed)
      .def("validate", &RolloutConfig::validate);

  py::class_<StartMotion>(m, "StartMotion", "The robot's motion at planning time (body frame).")
      .def(py::init([](const Vec2& velocity, double angular_velocity) {
             return StartMotion{velocity, angular_velocity};
           }),
           py::arg("velocity") = Vec2::Zero(), py::arg("angular_velocity") = 0.0)
      .def_readwrite("velocity", &StartMotion::velocity)
      .def_readwrite("angular_velocity", &StartMotion::angular_velocity);
  const auto no_start = py::arg("start") = py::none();

  m.def("rollout_goal", &rollout_goal, py::arg("goal"), py::arg("config") = RolloutConfig{}, no_start);
  m.def("rollout_tube",
        py::overload_cast<const GapTube&, const std::vector<GapGoal>&, const RolloutConfig&,
                          const std::optional<StartMotion>&>(&rollout_tube),
        py::arg("tube"), py::arg("goals"), py::arg("config") = RolloutConfig{}, no_start);
  m.def("rollout_tube",
        py::overload_cast<const GapTube&, const RolloutConfig&, std::optional<Vec2>,
                          const std::optional<StartMotion>&>(&rollout_tube),
        py::arg("tube"), py::arg("config") = RolloutConfig{}, py::arg("waypoint") = py::none(), no_start);
  m.def("rollout_ungap", &rollout_ungap, py::arg("ungap_goal"), py::arg("config") = RolloutConfig{}, no_start);
  m.def("rollout_to_rest", &rollout_to_rest, py::arg("point"), py::arg("config") = RolloutConfig{}, no_start,
        py::arg("drive") = Drive::Forward);
  m.def("idle_trajectory", &idle_trajectory, py::arg("config") = RolloutConfig{});
}

}  // namespace dynamic_gap::python
