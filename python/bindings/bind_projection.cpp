#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "dynamic_gap/errors.hpp"
#include "dynamic_gap/projection.hpp"

namespace py = pybind11;

namespace dynamic_gap::python {

namespace {
/// An (N, 2) array of scan points in beam order.
std::vector<Vec2> to_points(const py::array_t<double, py::array::c_style | py::array::forcecast>& a) {
  if (a.size() == 0) return {};
  require_input(a.ndim() == 2 && a.shape(1) == 2, "scan_points", "an (N, 2) array", a.ndim());
  std::vector<Vec2> pts(a.shape(0));
  auto r = a.unchecked<2>();
  for (py::ssize_t i = 0; i < a.shape(0); ++i) pts[i] = Vec2(r(i, 0), r(i, 1));
  return pts;
}
}  // namespace

void bind_projection(py::module_& m) {
  py::class_<ProjectionConfig>(m, "ProjectionConfig")
      .def(py::init<>())
      .def_readwrite("enabled", &ProjectionConfig::enabled)
      .def_readwrite("unsafe_radius", &ProjectionConfig::unsafe_radius)
      .def_readwrite("zero_radius", &ProjectionConfig::zero_radius)
      .def_readwrite("join_distance", &ProjectionConfig::join_distance)
      .def_readwrite("check_time", &ProjectionConfig::check_time)
      .def_readwrite("min_clearance", &ProjectionConfig::min_clearance)
      .def("validate", &ProjectionConfig::validate);

  py::class_<ProjectionResult>(m, "ProjectionResult")
      .def_readonly("command", &ProjectionResult::command)
      .def_readonly("active", &ProjectionResult::active)
      .def_readonly("nearest_distance", &ProjectionResult::nearest_distance)
      .def_readonly("nearest_direction", &ProjectionResult::nearest_direction)
      .def_readonly("psi", &ProjectionResult::psi);

  m.def("projection_potential", &projection_potential, py::arg("distance"),
        py::arg("config") = ProjectionConfig{});
  m.def(
      "scan_distance",
      [](const py::array_t<double, py::array::c_style | py::array::forcecast>& pts,
         const Vec2& position, const ProjectionConfig& config) {
        return scan_distance(to_points(pts), position, config);
      },
      py::arg("scan_points"), py::arg("position"), py::arg("config") = ProjectionConfig{});
  m.def(
      "project_command",
      [](const Command& command, const py::array_t<double, py::array::c_style | py::array::forcecast>& pts,
         RobotModel model, const ProjectionConfig& config) {
        return project_command(command, to_points(pts), model, config);
      },
      py::arg("command"), py::arg("scan_points"), py::arg("model"),
      py::arg("config") = ProjectionConfig{});
}

}  // namespace dynamic_gap::python
