#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "array_input.hpp"
#include "bindings.hpp"
#include "dynamic_gap/planner.hpp"

namespace py = pybind11;

namespace dynamic_gap::python {

void bind_planner(py::module_& m) {
  py::enum_<PlannerMode>(m, "PlannerMode")
      .value("DYNAMIC_GAP_PLUS", PlannerMode::DynamicGapPlus)
      .value("DYNAMIC_GAP", PlannerMode::DynamicGap)
      .value("STATIC_GAP", PlannerMode::StaticGap);
  m.def("mode_name", &mode_name, py::arg("mode"));

  py::class_<RobotConfig>(m, "RobotConfig")
      .def(py::init<>())
      .def_readwrite("model", &RobotConfig::model)
      .def_readwrite("radius", &RobotConfig::radius)
      .def_readwrite("inflation_ratio", &RobotConfig::inflation_ratio)
      .def_readwrite("max_linear_velocity", &RobotConfig::max_linear_velocity)
      .def_readwrite("max_angular_velocity", &RobotConfig::max_angular_velocity)
      .def("validate", &RobotConfig::validate);
  py::class_<HorizonConfig>(m, "HorizonConfig")
      .def(py::init<>())
      .def_readwrite("horizon", &HorizonConfig::horizon)
      .def_readwrite("step", &HorizonConfig::step)
      .def("validate", &HorizonConfig::validate);
  py::class_<GoalConfig>(m, "GoalConfig")
      .def(py::init<>())
      .def_readwrite("waypoint_distance", &GoalConfig::waypoint_distance)
      .def_readwrite("xy_tolerance", &GoalConfig::xy_tolerance)
      .def("validate", &GoalConfig::validate);

  py::class_<PlannerConfig>(m, "PlannerConfig")
      .def(py::init<>())
      .def_readwrite("mode", &PlannerConfig::mode)
      .def_readwrite("robot", &PlannerConfig::robot)
      .def_readwrite("horizon", &PlannerConfig::horizon)
      .def_readwrite("goal", &PlannerConfig::goal)
      .def_readwrite("perception", &PlannerConfig::perception)
      .def_readwrite("manipulation", &PlannerConfig::manipulation)
      .def_readwrite("propagation", &PlannerConfig::propagation)
      .def_readwrite("feasibility", &PlannerConfig::feasibility)
      .def_readwrite("rollout", &PlannerConfig::rollout)
      .def_readwrite("scan_propagation", &PlannerConfig::scan_propagation)
      .def_readwrite("scoring", &PlannerConfig::scoring)
      .def_readwrite("switching", &PlannerConfig::switching)
      .def_readwrite("control", &PlannerConfig::control)
      .def_readwrite("projection", &PlannerConfig::projection)
      .def("resolved", &PlannerConfig::resolved)
      .def("validate", &PlannerConfig::validate);

  py::class_<Pose2>(m, "Pose2")
      .def(py::init([](const Vec2& p, double yaw) { return Pose2{p, yaw}; }),
           py::arg("position") = Vec2::Zero(), py::arg("yaw") = 0.0)
      .def_readwrite("position", &Pose2::position)
      .def_readwrite("yaw", &Pose2::yaw);

  py::class_<PlannerInput>(m, "PlannerInput")
      .def(py::init([](const LaserScan& scan, const EgoMotion& ego, const Pose2& pose,
                       const DoubleArray& path, double time, const DoubleArray& remembered) {
             return PlannerInput{scan, ego, pose, points_from(path, "path"), time,
                                 points_from(remembered, "remembered")};
           }),
           py::arg("scan"), py::arg("ego") = EgoMotion{}, py::arg("odom_pose") = Pose2{},
           py::arg("path") = py::list(), py::arg("time") = 0.0, py::arg("remembered") = py::list())
      .def_readwrite("scan", &PlannerInput::scan)
      .def_readwrite("ego", &PlannerInput::ego)
      .def_readwrite("odom_pose", &PlannerInput::odom_pose)
      .def_readwrite("path", &PlannerInput::path)
      .def_readwrite("time", &PlannerInput::time)
      .def_readwrite("remembered", &PlannerInput::remembered);

  py::class_<StageTimings>(m, "StageTimings")
      .def_readonly("perception", &StageTimings::perception)
      .def_readonly("manipulation", &StageTimings::manipulation)
      .def_readonly("propagation", &StageTimings::propagation)
      .def_readonly("feasibility", &StageTimings::feasibility)
      .def_readonly("rollout", &StageTimings::rollout)
      .def_readonly("scan_propagation", &StageTimings::scan_propagation)
      .def_readonly("scoring", &StageTimings::scoring)
      .def_readonly("control", &StageTimings::control)
      .def_readonly("total", &StageTimings::total);

  py::class_<PlannerOutput>(m, "PlannerOutput")
      .def_readonly("status", &PlannerOutput::status)
      .def_readonly("reason", &PlannerOutput::reason)
      .def_readonly("command", &PlannerOutput::command)
      .def_readonly("chosen", &PlannerOutput::chosen)
      .def_readonly("switched", &PlannerOutput::switched)
      .def_readonly("switch_decision", &PlannerOutput::switch_decision)
      .def_readonly("candidates", &PlannerOutput::candidates)
      .def_readonly("costs", &PlannerOutput::costs)
      .def_readonly("raw_gaps", &PlannerOutput::raw_gaps)
      .def_readonly("gaps", &PlannerOutput::gaps)
      .def_readonly("ungaps", &PlannerOutput::ungaps)
      .def_readonly("surfaces", &PlannerOutput::surfaces)
      .def_readonly("manipulated", &PlannerOutput::manipulated)
      .def_readonly("dropped", &PlannerOutput::dropped)
      .def_readonly("tubes", &PlannerOutput::tubes)
      .def_readonly("feasibility", &PlannerOutput::feasibility)
      .def_readonly("waypoint", &PlannerOutput::waypoint)
      .def_readonly("projection_active", &PlannerOutput::projection_active)
      .def_readonly("odometry_jump", &PlannerOutput::odometry_jump)
      .def_readonly("timings", &PlannerOutput::timings);

  py::class_<Planner>(m, "Planner", "The Dynamic Gap planner: scan, odometry and path in, command out.")
      .def(py::init<const PlannerConfig&>(), py::arg("config") = PlannerConfig{})
      .def("update", py::overload_cast<const PlannerInput&>(&Planner::update), py::arg("input"))
      .def("perceive", &Planner::perceive, py::arg("scan"), py::arg("ego") = EgoMotion{},
           py::arg("time") = 0.0, py::return_value_policy::copy,
           "The scan stage alone; its result is kept for plan().")
      .def("plan",
           [](Planner& p, const Pose2& pose, const DoubleArray& path, double time) {
             return p.plan(pose, points_from(path, "path"), time);
           },
           py::arg("odom_pose"), py::arg("path"), py::arg("time"),
           "Planning on the latest perceive() result (the robot at `time`).")
      .def_property_readonly("perceived", &Planner::perceived)
      .def("reset", &Planner::reset)
      .def_property_readonly("config", &Planner::config);
}

}  // namespace dynamic_gap::python
