#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "dynamic_gap/ego_motion.hpp"

namespace py = pybind11;

namespace dynamic_gap::python {

void bind_ego_motion(py::module_& m) {
  py::class_<EgoMotion>(m, "EgoMotion", "Body-frame odometry twist (and optional acceleration).")
      .def(py::init([](const Vec2& v, double w, std::optional<Vec2> a, std::optional<Pose2> pose) {
             return EgoMotion{v, w, a, pose};
           }),
           py::arg("linear_velocity") = Vec2::Zero(), py::arg("angular_velocity") = 0.0,
           py::arg("linear_acceleration") = py::none(), py::arg("pose") = py::none())
      .def_readwrite("linear_velocity", &EgoMotion::linear_velocity)
      .def_readwrite("angular_velocity", &EgoMotion::angular_velocity)
      .def_readwrite("linear_acceleration", &EgoMotion::linear_acceleration)
      .def_readwrite("pose", &EgoMotion::pose)
      .def("validate", &EgoMotion::validate);
  py::class_<Displacement>(m, "Displacement")
      .def_readonly("translation", &Displacement::translation)
      .def_readonly("rotation", &Displacement::rotation);
  m.def("displacement_between", &displacement_between, py::arg("from_pose"), py::arg("to_pose"));
  m.def("integrate_twist", &integrate_twist, py::arg("velocity"), py::arg("omega"), py::arg("dt"));
  m.def("to_frame_after", &to_frame_after, py::arg("displacement"), py::arg("point"));
  py::class_<EgoAccelerationConfig>(m, "EgoAccelerationConfig")
      .def(py::init<>())
      .def_readwrite("filter_time_constant", &EgoAccelerationConfig::filter_time_constant)
      .def("validate", &EgoAccelerationConfig::validate);
  py::class_<EgoAccelerationEstimator>(m, "EgoAccelerationEstimator")
      .def(py::init<const EgoAccelerationConfig&>(), py::arg("config") = EgoAccelerationConfig{})
      .def("start", &EgoAccelerationEstimator::start, py::arg("velocity"), py::arg("omega"))
      .def("update", &EgoAccelerationEstimator::update, py::arg("dt"), py::arg("velocity"),
           py::arg("omega"))
      .def("reset", &EgoAccelerationEstimator::reset)
      // A copy, not a view into the estimator that the next update would overwrite.
      .def_property_readonly("acceleration", [](const EgoAccelerationEstimator& e) {
        return Vec2(e.acceleration());
      });
}

}  // namespace dynamic_gap::python
