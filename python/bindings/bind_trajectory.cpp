#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "dynamic_gap/trajectory.hpp"

namespace py = pybind11;

namespace dynamic_gap::python {

void bind_trajectory(py::module_& m) {
  py::class_<TrajectoryPoint>(m, "TrajectoryPoint", "One timed state of a trajectory (robot frame).")
      .def(py::init([](double time, const Vec2& position, double heading, const Vec2& velocity) {
             return TrajectoryPoint{time, position, heading, velocity};
           }),
           py::arg("time") = 0.0, py::arg("position") = Vec2::Zero(), py::arg("heading") = 0.0,
           py::arg("velocity") = Vec2::Zero())
      .def_readwrite("time", &TrajectoryPoint::time)
      .def_readwrite("position", &TrajectoryPoint::position)
      .def_readwrite("heading", &TrajectoryPoint::heading)
      .def_readwrite("velocity", &TrajectoryPoint::velocity)
      .def("__repr__", [](const TrajectoryPoint& p) {
        return "<TrajectoryPoint t=" + std::to_string(p.time) + " p=(" + std::to_string(p.position.x()) +
               ", " + std::to_string(p.position.y()) + ")>";
      });

  py::enum_<TrajectorySource>(m, "TrajectorySource")
      .value("GAP_TUBE", TrajectorySource::GapTube)
      .value("UNGAP", TrajectorySource::Ungap)
      .value("WAYPOINT", TrajectorySource::Waypoint)
      .value("EVASIVE", TrajectorySource::Evasive)
      .value("IDLE", TrajectorySource::Idle);

  py::class_<Trajectory>(m, "Trajectory", "A candidate or chosen trajectory.")
      .def(py::init([](std::vector<TrajectoryPoint> points, TrajectorySource source, long index) {
             return Trajectory{std::move(points), source, index};
           }),
           py::arg("points") = std::vector<TrajectoryPoint>{},
           py::arg("source") = TrajectorySource::GapTube, py::arg("index") = -1)
      .def_readwrite("points", &Trajectory::points)
      .def_readwrite("source", &Trajectory::source)
      .def_readwrite("index", &Trajectory::index)
      .def_readwrite("arrival_time", &Trajectory::arrival_time)
      .def_readwrite("arrival_segment", &Trajectory::arrival_segment)
      .def("empty", &Trajectory::empty)
      .def_property_readonly("duration", &Trajectory::duration)
      .def("__len__", [](const Trajectory& t) { return t.points.size(); });
}

}  // namespace dynamic_gap::python
