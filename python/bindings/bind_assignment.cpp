#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "dynamic_gap/assignment.hpp"

namespace py = pybind11;

namespace dynamic_gap::python {

void bind_assignment(py::module_& m) {
  py::class_<Assignment>(m, "Assignment")
      .def_readonly("row_to_col", &Assignment::row_to_col)
      .def_readonly("col_to_row", &Assignment::col_to_row)
      .def_readonly("total_cost", &Assignment::total_cost);
  m.def("solve_assignment", py::overload_cast<const Eigen::MatrixXd&>(&solve_assignment),
        py::arg("cost"),
        "Minimum-cost rectangular assignment of a (rows x cols) cost matrix.");
}

}  // namespace dynamic_gap::python
