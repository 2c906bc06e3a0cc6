#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "array_input.hpp"
#include "bindings.hpp"
#include "dynamic_gap/scan.hpp"

namespace py = pybind11;

namespace dynamic_gap::python {

void bind_scan(py::module_& m) {
  py::class_<LaserScan>(m, "LaserScan", "A laser scan as a driver delivers it (no header).")
      .def(py::init([](double angle_min, double angle_increment, double range_min,
                       double range_max, const DoubleArray& ranges) {
             return LaserScan{angle_min, angle_increment, range_min, range_max,
                              vector_from(ranges, "ranges")};
           }),
           py::arg("angle_min"), py::arg("angle_increment"), py::arg("range_min"),
           py::arg("range_max"), py::arg("ranges"))
      .def_readwrite("angle_min", &LaserScan::angle_min)
      .def_readwrite("angle_increment", &LaserScan::angle_increment)
      .def_readwrite("range_min", &LaserScan::range_min)
      .def_readwrite("range_max", &LaserScan::range_max)
      .def_readwrite("ranges", &LaserScan::ranges);

  py::enum_<BeamKind>(m, "BeamKind")
      .value("HIT", BeamKind::Hit)
      .value("NO_RETURN", BeamKind::NoReturn)
      .value("TOO_CLOSE", BeamKind::TooClose)
      .value("FILLED", BeamKind::Filled)
      .value("BLOCKED", BeamKind::Blocked)
      .value("UNKNOWN", BeamKind::Unknown);

  py::enum_<NanMeaning>(m, "NanMeaning", "What a long run of invalid readings means (scan.nan_means).")
      .value("OBSTACLE", NanMeaning::Obstacle)
      .value("FREE", NanMeaning::Free)
      .value("UNKNOWN", NanMeaning::Unknown);

  py::class_<ScanConfig>(m, "ScanConfig")
      .def(py::init<>())
      .def_readwrite("max_fill_beams", &ScanConfig::max_fill_beams)
      .def_readwrite("nan_means", &ScanConfig::nan_means)
      .def_readwrite("unknown_range", &ScanConfig::unknown_range)
      .def_readwrite("no_return_margin", &ScanConfig::no_return_margin)
      .def_readwrite("zero_means_no_return", &ScanConfig::zero_means_no_return)
      .def_readwrite("isolated_jump", &ScanConfig::isolated_jump)
      .def_readwrite("smoothing_beams", &ScanConfig::smoothing_beams)
      .def_readwrite("smoothing_jump", &ScanConfig::smoothing_jump)
      .def_readwrite("smoothing_min_noise", &ScanConfig::smoothing_min_noise)
      .def("validate", &ScanConfig::validate);

  py::class_<PolarScan>(m, "PolarScan", "A validated scan: finite ranges, classified beams.")
      .def(py::init<const LaserScan&, const ScanConfig&>(), py::arg("scan"),
           py::arg("config") = ScanConfig{})
      .def("__len__", &PolarScan::size)
      .def("range", &PolarScan::range)
      .def("kind", &PolarScan::kind)
      .def("bearing", &PolarScan::bearing)
      .def("point", &PolarScan::point)
      .def("is_free", &PolarScan::is_free)
      .def("is_obstacle", &PolarScan::is_obstacle)
      .def("beam_at", &PolarScan::beam_at)
      .def("count", &PolarScan::count)
      .def_property_readonly("full_circle", &PolarScan::full_circle)
      .def_property_readonly("ranges", [](const PolarScan& s) {
        return py::array_t<double>(static_cast<py::ssize_t>(s.size()), s.ranges().data());
      })
      .def_property_readonly("bearings", [](const PolarScan& s) {
        py::array_t<double> out(static_cast<py::ssize_t>(s.size()));
        auto v = out.mutable_unchecked<1>();
        for (std::size_t i = 0; i < s.size(); ++i) v(static_cast<py::ssize_t>(i)) = s.bearing(i);
        return out;
      })
      .def_property_readonly("range_min", &PolarScan::range_min)
      .def_property_readonly("range_max", &PolarScan::range_max);
}

}  // namespace dynamic_gap::python
