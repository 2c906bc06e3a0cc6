#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "dynamic_gap/perception.hpp"

namespace py = pybind11;

namespace dynamic_gap::python {

void bind_perception(py::module_& m) {
  py::class_<PerceptionConfig>(m, "PerceptionConfig")
      .def(py::init<>())
      .def_readwrite("scan", &PerceptionConfig::scan)
      .def_readwrite("detection", &PerceptionConfig::detection)
      .def_readwrite("ungap", &PerceptionConfig::ungap)
      .def_readwrite("association", &PerceptionConfig::association)
      .def_readwrite("estimation", &PerceptionConfig::estimation)
      .def_readwrite("ego_acceleration", &PerceptionConfig::ego_acceleration)
      .def_readwrite("surfaces", &PerceptionConfig::surfaces)
      .def_readwrite("max_scan_interval", &PerceptionConfig::max_scan_interval)
      .def("validate", &PerceptionConfig::validate);
  py::class_<PerceptionInput>(m, "PerceptionInput")
      .def(py::init([](const LaserScan& scan, const EgoMotion& ego, double time) {
             return PerceptionInput{scan, ego, time};
           }),
           py::arg("scan"), py::arg("ego") = EgoMotion{}, py::arg("time") = 0.0)
      .def_readwrite("scan", &PerceptionInput::scan)
      .def_readwrite("ego", &PerceptionInput::ego)
      .def_readwrite("time", &PerceptionInput::time);
  py::class_<PerceptionOutput>(m, "PerceptionOutput")
      .def_readonly("status", &PerceptionOutput::status)
      .def_readonly("reason", &PerceptionOutput::reason)
      .def_readonly("raw_gaps", &PerceptionOutput::raw_gaps)
      .def_readonly("gaps", &PerceptionOutput::gaps)
      .def_readonly("ungaps", &PerceptionOutput::ungaps)
      .def_readonly("ego_acceleration", &PerceptionOutput::ego_acceleration)
      .def_readonly("tracks_reset", &PerceptionOutput::tracks_reset)
      .def_readonly("full_circle", &PerceptionOutput::full_circle)
      .def_readonly("surface_motion", &PerceptionOutput::surface_motion)
      .def_readonly("surfaces", &PerceptionOutput::surfaces);
  py::class_<GapPerception>(m, "GapPerception", "The scan half: gaps, tracking, ungaps.")
      .def(py::init<const PerceptionConfig&>(), py::arg("config") = PerceptionConfig{})
      .def("update", py::overload_cast<const PerceptionInput&>(&GapPerception::update), py::arg("input"))
      .def("reset", &GapPerception::reset)
      .def_property_readonly("config", &GapPerception::config)
      .def_property_readonly("track_count", &GapPerception::track_count)
      .def_property_readonly("surface_tracker", &GapPerception::surface_tracker,
                             py::return_value_policy::reference_internal)
      .def_property_readonly("range_noise", &GapPerception::range_noise,
                             "the range noise the gap-point filters assumed in the last update "
                             "(m): config.estimation.range_noise, or the scans' measured noise "
                             "when larger");
}

}  // namespace dynamic_gap::python
