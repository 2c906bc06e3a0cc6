#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "dynamic_gap/estimation.hpp"

namespace py = pybind11;

namespace dynamic_gap::python {

void bind_estimation(py::module_& m) {
  py::class_<EstimationConfig>(m, "EstimationConfig")
      .def(py::init<>())
      .def_readwrite("process_noise", &EstimationConfig::process_noise)
      .def_readwrite("range_noise", &EstimationConfig::range_noise)
      .def_readwrite("bearing_noise", &EstimationConfig::bearing_noise)
      .def_readwrite("initial_position_std", &EstimationConfig::initial_position_std)
      .def_readwrite("initial_velocity_std", &EstimationConfig::initial_velocity_std)
      .def("validate", &EstimationConfig::validate);
  m.def("measurement_covariance",
        py::overload_cast<const Vec2&, const EstimationConfig&>(&measurement_covariance),
        py::arg("measured"), py::arg("config"));
  m.def("measurement_covariance",
        py::overload_cast<const Vec2&, double, const EstimationConfig&>(&measurement_covariance),
        py::arg("measured"), py::arg("range_noise"), py::arg("config"),
        "with a range noise (m) instead of config.range_noise");
  m.def("transition", [](double dt, double omega, const Vec2& a) {
          Vec4 u;
          const Mat4 f = transition(dt, omega, a, &u);
          return py::make_tuple(f, u);
        },
        py::arg("dt"), py::arg("omega"), py::arg("ego_acceleration"),
        "(F, input_effect) of the closed-form rotating-frame step.");
  py::class_<GapPointFilter>(m, "GapPointFilter", "EKF of one gap point, state [p, v] relative to the robot.")
      .def(py::init<const Vec2&, const Vec2&, const EstimationConfig&>(), py::arg("measured"),
           py::arg("ego_velocity"), py::arg("config") = EstimationConfig{})
      .def("predict", &GapPointFilter::predict, py::arg("dt"), py::arg("omega"),
           py::arg("ego_acceleration"))
      .def("update", py::overload_cast<const Vec2&>(&GapPointFilter::update), py::arg("measured"))
      .def("update", py::overload_cast<const Vec2&, double>(&GapPointFilter::update),
           py::arg("measured"), py::arg("range_noise"),
           "corrects with a measurement whose range noise is range_noise (m)")
      // Copies, not views: state() and covariance() return references into the filter, and
      // a numpy view of them would change under the caller's feet at the next predict/update.
      .def_property_readonly("state", [](const GapPointFilter& f) { return Vec4(f.state()); })
      .def_property_readonly("covariance",
                             [](const GapPointFilter& f) { return Mat4(f.covariance()); })
      .def_property_readonly("position", &GapPointFilter::position)
      .def_property_readonly("relative_velocity", &GapPointFilter::relative_velocity)
      .def("world_velocity", &GapPointFilter::world_velocity, py::arg("ego_velocity"));
}

}  // namespace dynamic_gap::python
