#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "dynamic_gap/gap_tube.hpp"

namespace py = pybind11;

namespace dynamic_gap::python {

// Trajectory types are bound in bind_trajectory.cpp.
void bind_gap_tube(py::module_& m) {
  py::class_<TubeSegment>(m, "TubeSegment", "One (gap, lifespan) piece of a gap tube.")
      .def(py::init([](const Gap& gap, double start, double lifespan, bool available) {
             return TubeSegment{gap, start, lifespan, available};
           }),
           py::arg("gap") = Gap{}, py::arg("start") = 0.0, py::arg("lifespan") = 0.0,
           py::arg("available") = true)
      .def_readwrite("gap", &TubeSegment::gap)
      .def_readwrite("start", &TubeSegment::start)
      .def_readwrite("lifespan", &TubeSegment::lifespan)
      .def_readwrite("available", &TubeSegment::available)
      .def_property_readonly("end", [](const TubeSegment& s) { return s.start + s.lifespan; })
      .def("__repr__", [](const TubeSegment& s) {
        return std::string("<TubeSegment ") + (s.available ? "open" : "closed") +
               " start=" + std::to_string(s.start) + " lifespan=" + std::to_string(s.lifespan) + ">";
      });
  py::class_<GapTube>(m, "GapTube", "How one gap at t = 0 evolves over the horizon.")
      .def(py::init([](std::vector<TubeSegment> segments, std::size_t source, bool truncated) {
             GapTube t;
             t.segments = std::move(segments);
             t.source = source;
             t.truncated = truncated;
             return t;
           }),
           py::arg("segments") = std::vector<TubeSegment>{}, py::arg("source") = 0,
           py::arg("truncated") = false)
      .def_readwrite("segments", &GapTube::segments)
      .def_readwrite("source", &GapTube::source)
      .def_readwrite("truncated", &GapTube::truncated)
      .def_property_readonly("horizon", &GapTube::horizon)
      .def("__len__", [](const GapTube& t) { return t.segments.size(); })
      .def("__repr__", [](const GapTube& t) {
        return "<GapTube source=" + std::to_string(t.source) +
               " segments=" + std::to_string(t.segments.size()) + ">";
      });
}

}  // namespace dynamic_gap::python
