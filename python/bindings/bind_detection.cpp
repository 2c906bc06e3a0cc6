#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "dynamic_gap/detection.hpp"

namespace py = pybind11;

namespace dynamic_gap::python {

void bind_detection(py::module_& m) {
  py::class_<DetectionConfig>(m, "DetectionConfig")
      .def(py::init<>())
      .def_readwrite("min_gap_width", &DetectionConfig::min_gap_width)
      .def_readwrite("keep_swept_span", &DetectionConfig::keep_swept_span)
      .def("validate", &DetectionConfig::validate);
  m.def("detect_gaps", py::overload_cast<const PolarScan&, const DetectionConfig&>(&detect_gaps), py::arg("scan"), py::arg("config") = DetectionConfig{},
        "Raw radial and swept gaps of a PolarScan, counter-clockwise.");
  m.def("simplify_gaps", py::overload_cast<const PolarScan&, const std::vector<Gap>&, const DetectionConfig&>(&simplify_gaps), py::arg("scan"), py::arg("raw"),
        py::arg("config") = DetectionConfig{}, "Merges redundant raw gaps.");
  m.def("segment_is_free", &segment_is_free, py::arg("scan"), py::arg("a"), py::arg("b"));
}

}  // namespace dynamic_gap::python
