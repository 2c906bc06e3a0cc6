#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "dynamic_gap/control.hpp"

namespace py = pybind11;

namespace dynamic_gap::python {

void bind_control(py::module_& m) {
  py::class_<ControlConfig>(m, "ControlConfig")
      .def(py::init<>())
      .def_readwrite("model", &ControlConfig::model)
      .def_readwrite("max_linear_velocity", &ControlConfig::max_linear_velocity)
      .def_readwrite("max_angular_velocity", &ControlConfig::max_angular_velocity)
      .def_readwrite("max_reverse_velocity", &ControlConfig::max_reverse_velocity)
      .def_readwrite("max_linear_acceleration", &ControlConfig::max_linear_acceleration)
      .def_readwrite("max_angular_acceleration", &ControlConfig::max_angular_acceleration)
      .def_readwrite("control_period", &ControlConfig::control_period)
      .def_readwrite("odometry_latency", &ControlConfig::odometry_latency)
      .def_readwrite("odometry_jump_distance", &ControlConfig::odometry_jump_distance)
      .def_readwrite("odometry_jump_angle", &ControlConfig::odometry_jump_angle)
      .def_readwrite("position_gain", &ControlConfig::position_gain)
      .def_readwrite("heading_gain", &ControlConfig::heading_gain)
      .def_readwrite("gain_x", &ControlConfig::gain_x)
      .def_readwrite("gain_y", &ControlConfig::gain_y)
      .def_readwrite("gain_theta", &ControlConfig::gain_theta)
      .def_readwrite("look_ahead", &ControlConfig::look_ahead)
      .def_readwrite("rotate_in_place_angle", &ControlConfig::rotate_in_place_angle)
      .def_readwrite("position_tolerance", &ControlConfig::position_tolerance)
      .def("validate", &ControlConfig::validate);

  py::class_<RobotState>(m, "RobotState")
      .def(py::init([](const Vec2& position, double yaw, const Vec2& velocity, double angular_velocity) {
             return RobotState{position, yaw, velocity, angular_velocity};
           }),
           py::arg("position") = Vec2::Zero(), py::arg("yaw") = 0.0,
           py::arg("velocity") = Vec2::Zero(), py::arg("angular_velocity") = 0.0)
      .def_readwrite("position", &RobotState::position)
      .def_readwrite("yaw", &RobotState::yaw)
      .def_readwrite("velocity", &RobotState::velocity)
      .def_readwrite("angular_velocity", &RobotState::angular_velocity);

  py::class_<Command>(m, "Command")
      .def(py::init([](const Vec2& linear_velocity, double angular_velocity) {
             return Command{linear_velocity, angular_velocity};
           }),
           py::arg("linear_velocity") = Vec2::Zero(), py::arg("angular_velocity") = 0.0)
      .def_readwrite("linear_velocity", &Command::linear_velocity)
      .def_readwrite("angular_velocity", &Command::angular_velocity)
      .def("__repr__", [](const Command& c) {
        return "<Command v=(" + std::to_string(c.linear_velocity.x()) + ", " +
               std::to_string(c.linear_velocity.y()) + ") w=" + std::to_string(c.angular_velocity) + ">";
      });

  py::class_<Reference>(m, "Reference")
      .def_readonly("position", &Reference::position)
      .def_readonly("velocity", &Reference::velocity)
      .def_readonly("heading", &Reference::heading)
      .def_readonly("yaw_rate", &Reference::yaw_rate);

  m.def("reference_at", &reference_at, py::arg("trajectory"), py::arg("time"));
  m.def("remaining_in_robot_frame", py::overload_cast<const Trajectory&, double, const Vec2&, double>(&remaining_in_robot_frame), py::arg("planned"), py::arg("elapsed"),
        py::arg("position"), py::arg("yaw"));
  m.def("track", &track, py::arg("trajectory"), py::arg("time"), py::arg("state"),
        py::arg("config") = ControlConfig{});
}

}  // namespace dynamic_gap::python
