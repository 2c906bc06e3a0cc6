#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "dynamic_gap/goals.hpp"

namespace py = pybind11;

namespace dynamic_gap::python {

void bind_goals(py::module_& m) {
  py::class_<GapGoal>(m, "GapGoal")
      .def(py::init<>())
      .def_readwrite("position", &GapGoal::position)
      .def_readwrite("velocity", &GapGoal::velocity)
      .def_readwrite("kappa", &GapGoal::kappa);
  m.def("goal_kappa", &goal_kappa, py::arg("right"), py::arg("left"),
        py::arg("waypoint") = py::none());
  m.def("place_gap_goal", &place_gap_goal, py::arg("gap"), py::arg("waypoint") = py::none());
  m.def("place_ungap_goal", &place_ungap_goal, py::arg("right_end"), py::arg("left_end"),
        py::arg("inflated_radius"), py::arg("waypoint") = py::none());
}

}  // namespace dynamic_gap::python
