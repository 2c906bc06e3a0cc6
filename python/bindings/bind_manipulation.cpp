#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "dynamic_gap/manipulation.hpp"

namespace py = pybind11;

namespace dynamic_gap::python {

void bind_manipulation(py::module_& m) {
  py::class_<ManipulationConfig>(m, "ManipulationConfig")
      .def(py::init<>())
      .def_readwrite("robot_radius", &ManipulationConfig::robot_radius)
      .def_readwrite("inflation_ratio", &ManipulationConfig::inflation_ratio)
      .def_readwrite("radial_conversion_angle", &ManipulationConfig::radial_conversion_angle)
      .def_readwrite("max_convex_span", &ManipulationConfig::max_convex_span)
      .def_readwrite("max_inflation_angle", &ManipulationConfig::max_inflation_angle)
      .def_property_readonly("inflated_radius", &ManipulationConfig::inflated_radius)
      .def("validate", &ManipulationConfig::validate);
  py::enum_<DropReason>(m, "DropReason")
      .value("POINT_TOO_CLOSE", DropReason::PointTooClose)
      .value("SIDES_CROSS", DropReason::SidesCross)
      .value("INFLATION_DEGENERATE", DropReason::InflationDegenerate);
  py::class_<DroppedGap>(m, "DroppedGap")
      .def_readonly("source", &DroppedGap::source)
      .def_readonly("reason", &DroppedGap::reason)
      .def_readonly("detail", &DroppedGap::detail)
      .def("__repr__", [](const DroppedGap& d) { return "<DroppedGap " + d.detail + ">"; });
  py::class_<ManipulatedGap>(m, "ManipulatedGap")
      .def_readonly("gap", &ManipulatedGap::gap)
      .def_readonly("source", &ManipulatedGap::source)
      .def_readonly("converted", &ManipulatedGap::converted)
      .def_readonly("reduced", &ManipulatedGap::reduced)
      .def_readonly("inflation_angle", &ManipulatedGap::inflation_angle)
      .def_readonly("reduction_angle", &ManipulatedGap::reduction_angle);
  py::class_<ManipulationResult>(m, "ManipulationResult")
      .def_readonly("gaps", &ManipulationResult::gaps)
      .def_readonly("dropped", &ManipulationResult::dropped);

  m.def(
      "convert_radial_gap",
      [](Gap gap, const ManipulationConfig& config, const PolarScan* scan) {
        const bool converted = convert_radial_gap(gap, config, scan);
        return py::make_tuple(gap, converted);
      },
      py::arg("gap"), py::arg("config") = ManipulationConfig{}, py::arg("scan") = nullptr,
      "Returns (gap, converted).");
  m.def("inflate_point", &inflate_point, py::arg("point"), py::arg("side"),
        py::arg("inflated_radius"));
  m.def(
      "inflate_gap",
      [](const Gap& gap, const ManipulationConfig& config,
         std::optional<double> preferred_bearing) -> py::object {
        config.validate();
        ManipulatedGap out;
        const auto why = inflate_gap(gap, config, out, preferred_bearing);
        if (why) return py::cast(*why);
        return py::cast(out);
      },
      py::arg("gap"), py::arg("config") = ManipulationConfig{},
      py::arg("preferred_bearing") = py::none(),
      "Returns a ManipulatedGap, or the DropReason when the gap cannot be inflated.");
  m.def("manipulate_gaps", py::overload_cast<const std::vector<Gap>&, const std::vector<Ungap>&, const ManipulationConfig&, const PolarScan*, std::optional<Vec2>>(&manipulate_gaps), py::arg("gaps"), py::arg("ungaps") = std::vector<Ungap>{},
        py::arg("config") = ManipulationConfig{}, py::arg("scan") = nullptr,
        py::arg("waypoint") = py::none());
}

}  // namespace dynamic_gap::python
