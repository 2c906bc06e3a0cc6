#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "dynamic_gap/gap.hpp"

namespace py = pybind11;

namespace dynamic_gap::python {

void bind_gap(py::module_& m) {
  py::enum_<Side>(m, "Side").value("RIGHT", Side::Right).value("LEFT", Side::Left);

  py::class_<GapPoint>(m, "GapPoint")
      .def(py::init<>())
      .def_readwrite("beam", &GapPoint::beam)
      .def_readwrite("range", &GapPoint::range)
      .def_readwrite("bearing", &GapPoint::bearing)
      .def_readwrite("position", &GapPoint::position)
      .def_readwrite("fov_edge", &GapPoint::fov_edge)
      .def_readwrite("track_id", &GapPoint::track_id)
      .def_readwrite("relative_velocity", &GapPoint::relative_velocity)
      .def_readwrite("velocity", &GapPoint::velocity)
      .def_readwrite("position_std", &GapPoint::position_std)
      .def_readwrite("velocity_std", &GapPoint::velocity_std)
      .def_readwrite("ungap_id", &GapPoint::ungap_id)
      .def("__repr__", [](const GapPoint& p) {
        return "<GapPoint beam=" + std::to_string(p.beam) + " range=" + std::to_string(p.range) +
               " bearing=" + std::to_string(p.bearing) + " track=" + std::to_string(p.track_id) + ">";
      });

  py::enum_<GapKind>(m, "GapKind").value("RADIAL", GapKind::Radial).value("SWEPT", GapKind::Swept);

  py::class_<Gap>(m, "Gap")
      .def(py::init<>())
      .def_readwrite("kind", &Gap::kind)
      .def_property("right", [](const Gap& g) { return g.right(); },
                    [](Gap& g, const GapPoint& p) { g.right() = p; })
      .def_property("left", [](const Gap& g) { return g.left(); },
                    [](Gap& g, const GapPoint& p) { g.left() = p; })
      .def("point", [](const Gap& g, Side s) { return g.point(s); })
      .def_property_readonly("near_side", &Gap::near_side)
      .def_property_readonly("angular_span", &Gap::angular_span)
      .def_property_readonly("width", &Gap::width)
      .def("__repr__", [](const Gap& g) {
        return std::string("<Gap ") + (g.kind == GapKind::Radial ? "radial" : "swept") +
               " right=" + std::to_string(g.right().beam) + " left=" + std::to_string(g.left().beam) + ">";
      });
}

}  // namespace dynamic_gap::python
