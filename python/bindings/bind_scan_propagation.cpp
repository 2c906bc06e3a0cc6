#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "dynamic_gap/scan_propagation.hpp"

namespace py = pybind11;

namespace dynamic_gap::python {

void bind_scan_propagation(py::module_& m) {
  py::class_<ScanPropagationConfig>(m, "ScanPropagationConfig")
      .def(py::init<>())
      .def_readwrite("step", &ScanPropagationConfig::step)
      .def_readwrite("horizon", &ScanPropagationConfig::horizon)
      .def_readwrite("min_speed", &ScanPropagationConfig::min_speed)
      .def_readwrite("surface_jump", &ScanPropagationConfig::surface_jump)
      .def_readwrite("moving_extent", &ScanPropagationConfig::moving_extent)
      .def_readwrite("unknown_depth", &ScanPropagationConfig::unknown_depth)
      .def_readwrite("uncertainty_gain", &ScanPropagationConfig::uncertainty_gain)
      .def_readwrite("converged_velocity_std", &ScanPropagationConfig::converged_velocity_std)
      .def_readwrite("max_uncertainty_reach", &ScanPropagationConfig::max_uncertainty_reach)
      .def("validate", &ScanPropagationConfig::validate);

  py::class_<BeamDynamics>(m, "BeamDynamics")
      .def_readonly("dynamic", &BeamDynamics::dynamic)
      .def_readonly("velocity", &BeamDynamics::velocity)
      .def_readonly("range_rate", &BeamDynamics::range_rate)
      .def_readonly("bearing_rate", &BeamDynamics::bearing_rate)
      .def_readonly("right_neighbour", &BeamDynamics::right_neighbour)
      .def_readonly("left_neighbour", &BeamDynamics::left_neighbour)
      .def_readonly("model_point", &BeamDynamics::model_point)
      .def_readonly("velocity_std", &BeamDynamics::velocity_std);

  m.def("assign_scan_dynamics",
        py::overload_cast<const PolarScan&, const std::vector<GapPoint>&,
                          const ScanPropagationConfig&>(&assign_scan_dynamics), py::arg("scan"), py::arg("points"),
        py::arg("config") = ScanPropagationConfig{});

  py::class_<PropagatedScans>(m, "PropagatedScans", "Future scans L_0..L_K on the scan's beams.")
      .def_property_readonly("steps", &PropagatedScans::steps)
      .def_property_readonly("beams", &PropagatedScans::beams)
      .def_property_readonly("step", &PropagatedScans::step)
      .def_property_readonly("times", [](const PropagatedScans& s) {
        return py::array_t<double>(static_cast<py::ssize_t>(s.steps()), s.times().data());
      })
      .def("time", &PropagatedScans::time)
      .def("index_at", &PropagatedScans::index_at)
      .def("ranges", [](const PropagatedScans& s, std::size_t k) {
        if (k >= s.steps()) throw py::index_error("scan index out of range");
        return py::array_t<double>(static_cast<py::ssize_t>(s.beams()), s.ranges(k));
      }, py::arg("k"))
      .def("occupied_mask", [](const PropagatedScans& s, std::size_t k) {
        if (k >= s.steps()) throw py::index_error("scan index out of range");
        py::array_t<bool> out(static_cast<py::ssize_t>(s.beams()));
        auto v = out.mutable_unchecked<1>();
        for (std::size_t b = 0; b < s.beams(); ++b) v(static_cast<py::ssize_t>(b)) = s.occupied(k, b);
        return out;
      }, py::arg("k"))
      .def("points", [](const PropagatedScans& s, std::size_t k) {
        if (k >= s.steps()) throw py::index_error("scan index out of range");
        std::vector<std::size_t> idx;
        for (std::size_t b = 0; b < s.beams(); ++b) if (s.occupied(k, b)) idx.push_back(b);
        py::array_t<double> out({static_cast<py::ssize_t>(idx.size()), py::ssize_t{2}});
        auto v = out.mutable_unchecked<2>();
        for (std::size_t j = 0; j < idx.size(); ++j) {
          v(static_cast<py::ssize_t>(j), 0) = s.point(k, idx[j]).x();
          v(static_cast<py::ssize_t>(j), 1) = s.point(k, idx[j]).y();
        }
        return out;
      }, py::arg("k"), "Nx2 array of the obstacle points of L_k (m).")
      .def("range", &PropagatedScans::range, py::arg("k"), py::arg("beam"))
      .def("occupied", &PropagatedScans::occupied, py::arg("k"), py::arg("beam"))
      .def("point", &PropagatedScans::point, py::arg("k"), py::arg("beam"))
      .def("source", &PropagatedScans::source, py::arg("k"), py::arg("beam"))
      .def("background", &PropagatedScans::background, py::arg("k"), py::arg("beam"))
      .def("reach", &PropagatedScans::reach, py::arg("k"), py::arg("beam"))
      .def("max_reach", &PropagatedScans::max_reach, py::arg("k"))
      .def("background_mask", [](const PropagatedScans& s, std::size_t k) {
        if (k >= s.steps()) throw py::index_error("scan index out of range");
        py::array_t<bool> out(static_cast<py::ssize_t>(s.beams()));
        auto v = out.mutable_unchecked<1>();
        for (std::size_t b = 0; b < s.beams(); ++b) v(static_cast<py::ssize_t>(b)) = s.background(k, b);
        return out;
      }, py::arg("k"), "True where the beam holds the background of a vacated beam.")
      .def("hidden", [](const PropagatedScans& s, std::size_t k) {
        if (k >= s.steps()) throw py::index_error("scan index out of range");
        const auto m = static_cast<py::ssize_t>(s.hidden_count(k));
        py::array_t<double> out({m, py::ssize_t{2}});
        auto v = out.mutable_unchecked<2>();
        for (py::ssize_t j = 0; j < m; ++j) {
          v(j, 0) = s.hidden(k)[j].x();
          v(j, 1) = s.hidden(k)[j].y();
        }
        return out;
      }, py::arg("k"), "Mx2 array of the static points moving ones cover at t_k (m).")
      .def("velocity", &PropagatedScans::velocity, py::arg("k"), py::arg("beam"))
      .def_property_readonly("dynamics", &PropagatedScans::dynamics)
      .def_property_readonly("dynamic_beams", &PropagatedScans::dynamic_beams)
      .def_property_readonly("angle_min", &PropagatedScans::angle_min)
      .def_property_readonly("angle_increment", &PropagatedScans::angle_increment)
      .def_property_readonly("range_max", &PropagatedScans::range_max)
      .def_property_readonly("full_circle", &PropagatedScans::full_circle)
      .def("bearing", &PropagatedScans::bearing)
      .def("beam_at", &PropagatedScans::beam_at);

  m.def("propagate_scan",
        py::overload_cast<const PolarScan&, const std::vector<GapPoint>&,
                          const ScanPropagationConfig&>(&propagate_scan), py::arg("scan"), py::arg("points"),
        py::arg("config") = ScanPropagationConfig{});
}

}  // namespace dynamic_gap::python
