#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "dynamic_gap/feasibility.hpp"

namespace py = pybind11;

namespace dynamic_gap::python {

void bind_feasibility(py::module_& m) {
  py::class_<FeasibilityConfig>(m, "FeasibilityConfig")
      .def(py::init<>())
      .def_readwrite("lifespan_margin", &FeasibilityConfig::lifespan_margin)
      .def_readwrite("require_passing", &FeasibilityConfig::require_passing)
      .def_readwrite("reject_beyond_horizon", &FeasibilityConfig::reject_beyond_horizon)
      .def_readwrite("static_speed", &FeasibilityConfig::static_speed)
      .def("validate", &FeasibilityConfig::validate);
  py::enum_<Infeasibility>(m, "Infeasibility")
      .value("NONE", Infeasibility::None)
      .value("NO_AVAILABLE_SEGMENT", Infeasibility::NoAvailableSegment)
      .value("NOT_CONVEX", Infeasibility::NotConvex)
      .value("KINEMATIC", Infeasibility::Kinematic)
      .value("CLOSES_FIRST", Infeasibility::ClosesFirst)
      .value("PASSES_OUTSIDE", Infeasibility::PassesOutside)
      .value("UNREACHABLE", Infeasibility::Unreachable);
  py::class_<FeasibilityResult>(m, "FeasibilityResult")
      .def_readonly("feasible", &FeasibilityResult::feasible)
      .def_readonly("failure", &FeasibilityResult::failure)
      .def_readonly("reason", &FeasibilityResult::reason)
      .def_readonly("segment", &FeasibilityResult::segment)
      .def_readonly("start_time", &FeasibilityResult::start_time)
      .def_readonly("start_position", &FeasibilityResult::start_position)
      .def_readonly("goal", &FeasibilityResult::goal)
      .def_readonly("interception", &FeasibilityResult::interception)
      .def_readonly("reach_time", &FeasibilityResult::reach_time)
      .def_property_readonly("arrival_time", &FeasibilityResult::arrival_time)
      .def("__bool__", [](const FeasibilityResult& r) { return r.feasible; })
      .def("__repr__", [](const FeasibilityResult& r) {
        return r.feasible ? "<FeasibilityResult segment=" + std::to_string(r.segment) +
                                " arrival=" + std::to_string(r.arrival_time()) + ">"
                          : std::string("<FeasibilityResult infeasible: ") + r.reason + ">";
      });
  py::class_<FeasibleTube>(m, "FeasibleTube")
      .def_readonly("tube", &FeasibleTube::tube)
      .def_readonly("result", &FeasibleTube::result);
  using PnTube = FeasibilityResult (*)(const GapTube&, double, std::optional<Vec2>,
                                       const FeasibilityConfig&);
  using KinematicTube = FeasibilityResult (*)(const GapTube&, const RolloutConfig&, const StartMotion&,
                                              std::optional<Vec2>, const FeasibilityConfig&);
  using PnTubes = std::vector<FeasibilityResult> (*)(const std::vector<GapTube>&, double,
                                                     std::optional<Vec2>, const FeasibilityConfig&);
  using KinematicTubes = std::vector<FeasibilityResult> (*)(const std::vector<GapTube>&, const RolloutConfig&,
                                                            const StartMotion&, std::optional<Vec2>,
                                                            const FeasibilityConfig&);
  m.def("evaluate_tube", static_cast<PnTube>(&evaluate_tube), py::arg("tube"), py::arg("robot_speed"),
        py::arg("waypoint") = py::none(), py::arg("config") = FeasibilityConfig{});
  m.def("evaluate_tube", static_cast<KinematicTube>(&evaluate_tube), py::arg("tube"), py::arg("robot"),
        py::arg("start"), py::arg("waypoint") = py::none(), py::arg("config") = FeasibilityConfig{});
  m.def("evaluate_tubes", static_cast<PnTubes>(&evaluate_tubes), py::arg("tubes"), py::arg("robot_speed"),
        py::arg("waypoint") = py::none(), py::arg("config") = FeasibilityConfig{});
  m.def("evaluate_tubes", static_cast<KinematicTubes>(&evaluate_tubes), py::arg("tubes"), py::arg("robot"),
        py::arg("start"), py::arg("waypoint") = py::none(), py::arg("config") = FeasibilityConfig{});
  m.def("arrives_by", &arrives_by, py::arg("limited"), py::arg("deadline"));
  m.def("prune_infeasible", &prune_infeasible, py::arg("tubes"), py::arg("results"));
}

}  // namespace dynamic_gap::python
