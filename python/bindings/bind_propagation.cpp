#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "dynamic_gap/propagation.hpp"

namespace py = pybind11;

namespace dynamic_gap::python {

void bind_propagation(py::module_& m) {
  py::class_<PropagationConfig>(m, "PropagationConfig")
      .def(py::init<>())
      .def_readwrite("horizon", &PropagationConfig::horizon)
      .def_readwrite("step", &PropagationConfig::step)
      .def_readwrite("event_tolerance", &PropagationConfig::event_tolerance)
      .def_readwrite("truncate_at_first_change", &PropagationConfig::truncate_at_first_change)
      .def("validate", &PropagationConfig::validate);
  py::class_<PropagatedGap>(m, "PropagatedGap")
      .def_readonly("right", &PropagatedGap::right)
      .def_readonly("left", &PropagatedGap::left)
      .def_readonly("available", &PropagatedGap::available)
      .def("__repr__", [](const PropagatedGap& g) {
        return "<PropagatedGap right=" + std::to_string(g.right) + " left=" +
               std::to_string(g.left) + (g.available ? " open>" : " closed>");
      });
  m.def("propagate_point", &propagate_point, py::arg("point"), py::arg("t"));
  m.def("extract_propagated_gaps", &extract_propagated_gaps, py::arg("gaps"), py::arg("t"),
        py::arg("full_circle"));
  m.def("propagate_gaps",
        py::overload_cast<const std::vector<Gap>&, bool, const PropagationConfig&>(&propagate_gaps),
        py::arg("gaps"), py::arg("full_circle"),
        py::arg("config") = PropagationConfig{});
}

}  // namespace dynamic_gap::python
