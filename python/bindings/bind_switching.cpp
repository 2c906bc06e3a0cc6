#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "dynamic_gap/switching.hpp"

namespace py = pybind11;

namespace dynamic_gap::python {

void bind_switching(py::module_& m) {
  py::class_<SwitchingConfig>(m, "SwitchingConfig")
      .def(py::init<>())
      .def_readwrite("finish_time_margin", &SwitchingConfig::finish_time_margin)
      .def_readwrite("finish_distance", &SwitchingConfig::finish_distance)
      .def_readwrite("new_goal_distance", &SwitchingConfig::new_goal_distance)
      .def_readwrite("evasion_clearance", &SwitchingConfig::evasion_clearance)
      .def_readwrite("evasion_lookahead", &SwitchingConfig::evasion_lookahead)
      .def_readwrite("evasion_speed", &SwitchingConfig::evasion_speed)
      .def_readwrite("evasion_tolerance", &SwitchingConfig::evasion_tolerance)
      .def_readwrite("rescore_lookahead", &SwitchingConfig::rescore_lookahead)
      .def("validate", &SwitchingConfig::validate);

  py::enum_<SwitchReason>(m, "SwitchReason")
      .value("NO_CURRENT", SwitchReason::NoCurrent)
      .value("NEW_GOAL", SwitchReason::NewGoal)
      .value("FINISHED_TIME", SwitchReason::FinishedTime)
      .value("FINISHED_DISTANCE", SwitchReason::FinishedDistance)
      .value("COLLISION_COURSE", SwitchReason::CollisionCourse)
      .value("EVADE", SwitchReason::Evade)
      .value("INFEASIBLE", SwitchReason::Infeasible)
      .value("KEEP", SwitchReason::Keep);
  m.def("switch_reason_name", &switch_reason_name, py::arg("reason"));

  py::class_<CurrentTrajectory>(m, "CurrentTrajectory")
      .def(py::init<>())
      .def_readwrite("trajectory", &CurrentTrajectory::trajectory)
      .def_readwrite("elapsed", &CurrentTrajectory::elapsed)
      .def_readwrite("robot_position", &CurrentTrajectory::robot_position)
      .def_readwrite("cost", &CurrentTrajectory::cost)
      .def_readwrite("feasible", &CurrentTrajectory::feasible)
      .def_readwrite("goal_moved", &CurrentTrajectory::goal_moved)
      .def_readwrite("moving_clearance", &CurrentTrajectory::moving_clearance)
      .def_readwrite("alternative_clearance", &CurrentTrajectory::alternative_clearance);

  py::class_<SwitchDecision>(m, "SwitchDecision")
      .def_readonly("switch_trajectory", &SwitchDecision::switch_trajectory)
      .def_readonly("reason", &SwitchDecision::reason)
      .def_readonly("detail", &SwitchDecision::detail)
      .def("__repr__", [](const SwitchDecision& d) { return "<SwitchDecision " + d.detail + ">"; });

  m.def("decide_switch", py::overload_cast<const std::optional<CurrentTrajectory>&, const SwitchingConfig&>(&decide_switch), py::arg("current"),
        py::arg("config") = SwitchingConfig{}, "current may be None (nothing tracked).");
}

}  // namespace dynamic_gap::python
