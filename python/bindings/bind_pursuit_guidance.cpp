#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "dynamic_gap/pursuit_guidance.hpp"

namespace py = pybind11;

namespace dynamic_gap::python {

void bind_pursuit_guidance(py::module_& m) {
  py::class_<Interception>(m, "Interception")
      .def_readonly("feasible", &Interception::feasible)
      .def_readonly("reason", &Interception::reason)
      .def_readonly("heading", &Interception::heading)
      .def_readonly("time", &Interception::time)
      .def_readonly("point", &Interception::point)
      .def_readonly("theta_e", &Interception::theta_e)
      .def_readonly("theta_g", &Interception::theta_g)
      .def("__bool__", [](const Interception& i) { return i.feasible; })
      .def("__repr__", [](const Interception& i) {
        return i.feasible ? "<Interception heading=" + std::to_string(i.heading) +
                                " time=" + std::to_string(i.time) + ">"
                          : "<Interception infeasible: " + i.reason + ">";
      });
  m.def("parallel_navigation", &parallel_navigation, py::arg("goal"), py::arg("goal_velocity"),
        py::arg("robot_speed"));
  m.def("passes_between", &passes_between, py::arg("goal"), py::arg("right"),
        py::arg("right_velocity"), py::arg("left"), py::arg("left_velocity"),
        py::arg("intercept_time"));
}

}  // namespace dynamic_gap::python
