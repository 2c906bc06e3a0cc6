// Declarations of the per-module binding functions, called from module.cpp.
#pragma once

#include <pybind11/pybind11.h>

namespace dynamic_gap::python {
void bind_errors(pybind11::module_& m);
void bind_scan(pybind11::module_& m);
void bind_gap(pybind11::module_& m);
void bind_detection(pybind11::module_& m);
void bind_ungap(pybind11::module_& m);
void bind_assignment(pybind11::module_& m);
void bind_association(pybind11::module_& m);
void bind_ego_motion(pybind11::module_& m);
void bind_estimation(pybind11::module_& m);
void bind_surface_tracking(pybind11::module_& m);
void bind_perception(pybind11::module_& m);
void bind_manipulation(pybind11::module_& m);
void bind_goals(pybind11::module_& m);
void bind_pursuit_guidance(pybind11::module_& m);
void bind_gap_tube(pybind11::module_& m);
void bind_propagation(pybind11::module_& m);
void bind_feasibility(pybind11::module_& m);
void bind_trajectory(pybind11::module_& m);
void bind_scan_propagation(pybind11::module_& m);
void bind_scoring(pybind11::module_& m);
void bind_switching(pybind11::module_& m);
void bind_rollout(pybind11::module_& m);
void bind_control(pybind11::module_& m);
void bind_projection(pybind11::module_& m);
void bind_planner(pybind11::module_& m);
}  // namespace dynamic_gap::python
