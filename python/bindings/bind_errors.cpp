#include <pybind11/pybind11.h>

#include "bindings.hpp"
#include "dynamic_gap/errors.hpp"
#include "dynamic_gap/status.hpp"

namespace py = pybind11;

namespace dynamic_gap::python {

void bind_errors(py::module_& m) {
  // Both are ValueErrors in Python: a bad value was passed in.
  py::register_exception<InvalidConfig>(m, "InvalidConfig", PyExc_ValueError);
  py::register_exception<InvalidInput>(m, "InvalidInput", PyExc_ValueError);
  py::enum_<Status>(m, "Status")
      .value("OK", Status::Ok)
      .value("INVALID_SCAN", Status::InvalidScan)
      .value("INVALID_EGO_MOTION", Status::InvalidEgoMotion)
      .value("INVALID_TIME", Status::InvalidTime)
      .value("NO_PATH", Status::NoPath)
      .value("GOAL_REACHED", Status::GoalReached)
      .value("NO_SAFE_TRAJECTORY", Status::NoSafeTrajectory);
  m.def("status_name", &to_string, py::arg("status"), "Lower-case name used in logs.");
}

}  // namespace dynamic_gap::python
