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
      .def("validate", &RolloutConfig::validate);

  m.def("rollout_goal", &rollout_goal, py::arg("goal"), py::arg("config") = RolloutConfig{});
  m.def("rollout_tube",
        py::overload_cast<const GapTube&, const std::vector<GapGoal>&, const RolloutConfig&>(
            &rollout_tube),
        py::arg("tube"), py::arg("goals"), py::arg("config") = RolloutConfig{});
  m.def("rollout_tube",
        py::overload_cast<const GapTube&, const RolloutConfig&, std::optional<Vec2>>(&rollout_tube),
        py::arg("tube"), py::arg("config") = RolloutConfig{}, py::arg("waypoint") = py::none());
  m.def("rollout_ungap", &rollout_ungap, py::arg("ungap_goal"), py::arg("config") = RolloutConfig{});
  m.def("idle_trajectory", &idle_trajectory, py::arg("config") = RolloutConfig{});
}

}  // namespace dynamic_gap::python
