// The compiled core as the Python module dynamic_gap._core; the package re-exports it.
#include "bindings.hpp"

PYBIND11_MODULE(_core, m) {
  m.doc() = "dynamic_gap C++ core: every stage of the Dynamic Gap pipeline";
  using namespace dynamic_gap::python;
  bind_errors(m);
  bind_scan(m);
  bind_gap(m);
  bind_detection(m);
  bind_ungap(m);
  bind_assignment(m);
  bind_association(m);
  bind_ego_motion(m);
  bind_estimation(m);
  bind_surface_tracking(m);
  bind_perception(m);
  bind_manipulation(m);
  bind_goals(m);
  bind_pursuit_guidance(m);
  bind_gap_tube(m);
  bind_propagation(m);
  bind_feasibility(m);
  bind_trajectory(m);
  bind_scan_propagation(m);
  bind_scoring(m);
  bind_switching(m);
  bind_rollout(m);
  bind_control(m);
  bind_projection(m);
  bind_planner(m);
}
