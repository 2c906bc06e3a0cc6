#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "dynamic_gap/surface_tracking.hpp"

namespace py = pybind11;

namespace dynamic_gap::python {

void bind_surface_tracking(py::module_& m) {
  py::class_<SurfaceTrackingConfig>(m, "SurfaceTrackingConfig",
                                    "Per-surface motion estimation (beyond the paper's gap points).")
      .def(py::init<>())
      .def_readwrite("enabled", &SurfaceTrackingConfig::enabled)
      .def_readwrite("surface_jump", &SurfaceTrackingConfig::surface_jump)
      .def_readwrite("min_beams", &SurfaceTrackingConfig::min_beams)
      .def_readwrite("gate", &SurfaceTrackingConfig::gate)
      .def_readwrite("process_noise", &SurfaceTrackingConfig::process_noise)
      .def_readwrite("range_noise", &SurfaceTrackingConfig::range_noise)
      .def_readwrite("max_independent_beams", &SurfaceTrackingConfig::max_independent_beams)
      .def_readwrite("initial_velocity_std", &SurfaceTrackingConfig::initial_velocity_std)
      .def_readwrite("min_speed", &SurfaceTrackingConfig::min_speed)
      .def_readwrite("significance", &SurfaceTrackingConfig::significance)
      .def_readwrite("pose_jump_distance", &SurfaceTrackingConfig::pose_jump_distance)
      .def_readwrite("pose_jump_angle", &SurfaceTrackingConfig::pose_jump_angle)
      .def("validate", &SurfaceTrackingConfig::validate);
  py::class_<SurfaceMotion>(m, "SurfaceMotion", "The motion of one beam's return, from its surface.")
      .def(py::init<>())
      .def_readonly("surface", &SurfaceMotion::surface)
      .def_readonly("moving", &SurfaceMotion::moving)
      .def_readonly("velocity", &SurfaceMotion::velocity)
      .def_readonly("velocity_std", &SurfaceMotion::velocity_std);
  py::class_<TrackedSurface>(m, "TrackedSurface", "One tracked surface of a scan.")
      .def_readonly("id", &TrackedSurface::id)
      .def_readonly("first_beam", &TrackedSurface::first_beam)
      .def_readonly("beams", &TrackedSurface::beams)
      .def_readonly("centroid", &TrackedSurface::centroid)
      .def_readonly("velocity", &TrackedSurface::velocity)
      .def_readonly("covariance", &TrackedSurface::covariance)
      .def_readonly("moving", &TrackedSurface::moving)
      .def_readonly("matched", &TrackedSurface::matched)
      .def_readonly("age", &TrackedSurface::age)
      .def("__repr__", [](const TrackedSurface& s) {
        return "TrackedSurface(id=" + std::to_string(s.id) + ", beams=" + std::to_string(s.beams) +
               ", velocity=(" + std::to_string(s.velocity.x()) + ", " + std::to_string(s.velocity.y()) +
               "), moving=" + (s.moving ? "True" : "False") + ")";
      });
  py::class_<SurfaceTracker>(m, "SurfaceTracker")
      .def(py::init<const SurfaceTrackingConfig&>(), py::arg("config") = SurfaceTrackingConfig{})
      .def(
          "track",
          [](SurfaceTracker& t, const PolarScan& scan, const Displacement& step, double dt, bool carry) {
            std::vector<SurfaceMotion> motion;
            t.track(scan, step, dt, carry, motion);
            t.commit();
            return motion;
          },
          py::arg("scan"), py::arg("step") = Displacement{}, py::arg("dt") = 0.04, py::arg("carry") = true,
          "Tracks one scan and commits it; returns one SurfaceMotion per beam.")
      .def("reset", &SurfaceTracker::reset)
      .def_property_readonly("surfaces", &SurfaceTracker::surfaces)
      .def_property_readonly("config", &SurfaceTracker::config)
      .def_property_readonly("range_noise", &SurfaceTracker::range_noise,
                             "the range noise the last track() assumed (m): config.range_noise, or the "
                             "scans' measured noise when larger")
      .def_property_readonly("measured_range_noise", &SurfaceTracker::measured_range_noise,
                             "the scans' measured range noise with the last track()'s scan (m), "
                             "no floor; 0 before any scan could be measured");
}

}  // namespace dynamic_gap::python
