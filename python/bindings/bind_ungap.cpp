#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "dynamic_gap/ungap.hpp"

namespace py = pybind11;

namespace dynamic_gap::python {

void bind_ungap(py::module_& m) {
  py::class_<UngapConfig>(m, "UngapConfig")
      .def(py::init<>())
      .def_readwrite("min_speed", &UngapConfig::min_speed)
      .def("validate", &UngapConfig::validate);
  py::class_<GapPointRef>(m, "GapPointRef")
      .def_readonly("gap", &GapPointRef::gap)
      .def_readonly("side", &GapPointRef::side)
      .def("__repr__", [](const GapPointRef& r) {
        return "<GapPointRef gap=" + std::to_string(r.gap) +
               (r.side == Side::Right ? " right>" : " left>");
      });
  py::class_<Ungap>(m, "Ungap")
      .def_readonly("receding", &Ungap::receding)
      .def_property_readonly("right", [](const Ungap& u) { return u.point(Side::Right); })
      .def_property_readonly("left", [](const Ungap& u) { return u.point(Side::Left); });
  m.def("detect_ungaps", py::overload_cast<const std::vector<Gap>&, bool, const UngapConfig&>(&detect_ungaps), py::arg("gaps"), py::arg("full_circle"),
        py::arg("config") = UngapConfig{});
}

}  // namespace dynamic_gap::python
