#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "dynamic_gap/association.hpp"

namespace py = pybind11;

namespace dynamic_gap::python {

void bind_association(py::module_& m) {
  py::class_<AssociationConfig>(m, "AssociationConfig")
      .def(py::init<>())
      .def_readwrite("max_distance", &AssociationConfig::max_distance)
      .def_readwrite("max_point_speed", &AssociationConfig::max_point_speed)
      .def_readwrite("gate_margin", &AssociationConfig::gate_margin)
      .def("validate", &AssociationConfig::validate);
  py::class_<PointAssociation>(m, "PointAssociation")
      .def_readonly("previous_of_current", &PointAssociation::previous_of_current)
      .def_readonly("distance", &PointAssociation::distance);
  m.def("gate_distance", &gate_distance, py::arg("config"), py::arg("dt"));
  m.def("associate_points", py::overload_cast<const std::vector<Vec2>&, const std::vector<Vec2>&, const AssociationConfig&>(&associate_points), py::arg("previous"), py::arg("current"),
        py::arg("config") = AssociationConfig{});
  m.def("compensate_ego_motion", py::overload_cast<const std::vector<Vec2>&, const Vec2&, double, double>(&compensate_ego_motion), py::arg("previous"),
        py::arg("velocity"), py::arg("omega"), py::arg("dt"));
}

}  // namespace dynamic_gap::python
