#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "dynamic_gap/scoring.hpp"

namespace py = pybind11;

namespace dynamic_gap::python {

namespace {
/// prepare()/score() for one scorer class; the scans are kept alive by the scorer.
template <typename S, typename C>
void scorer_methods(C& cls) {
  cls.def(py::init<const ScoringConfig&>(), py::arg("config") = ScoringConfig{})
      .def_property_readonly("name", &S::name)
      .def("prepare", [](S& s, const PropagatedScans& scans, const Vec2& waypoint) {
             s.prepare(ScoringContext{&scans, waypoint});
           },
           py::arg("scans"), py::arg("waypoint"), py::keep_alive<1, 2>())
      .def("score", [](const S& s, const Trajectory& t) {
        TrajectoryCost c;
        s.score(t, c);
        return c;
      }, "Only this scorer's terms (total is left 0).");
}
}  // namespace

void bind_scoring(py::module_& m) {
  py::class_<ScoringConfig>(m, "ScoringConfig")
      .def(py::init<>())
      .def_readwrite("terminal_weight", &ScoringConfig::terminal_weight)
      .def_readwrite("obstacle_weight", &ScoringConfig::obstacle_weight)
      .def_readwrite("obstacle_decay", &ScoringConfig::obstacle_decay)
      .def_readwrite("inflated_radius", &ScoringConfig::inflated_radius)
      .def_readwrite("max_distance", &ScoringConfig::max_distance)
      .def_readwrite("social_weight", &ScoringConfig::social_weight)
      .def_readwrite("social_radius", &ScoringConfig::social_radius)
      .def("validate", &ScoringConfig::validate);

  m.def("obstacle_cost", &obstacle_cost, py::arg("distance"), py::arg("config") = ScoringConfig{});
  m.def("relative_velocity_cost", &relative_velocity_cost, py::arg("robot_position"),
        py::arg("robot_velocity"), py::arg("human_position"), py::arg("human_velocity"));
  m.def("scan_distance", &scan_distance, py::arg("scans"), py::arg("k"), py::arg("position"),
        py::arg("cutoff"));

  py::class_<TrajectoryCost>(m, "TrajectoryCost")
      .def(py::init<>())
      .def_readonly("terminal", &TrajectoryCost::terminal)
      .def_readonly("obstacle", &TrajectoryCost::obstacle)
      .def_readonly("social", &TrajectoryCost::social)
      .def_readwrite("total", &TrajectoryCost::total)
      .def_readonly("first_collision", &TrajectoryCost::first_collision)
      .def_readonly("min_distance", &TrajectoryCost::min_distance)
      .def_property_readonly("safe", &TrajectoryCost::safe)
      .def("__repr__", [](const TrajectoryCost& c) {
        return "<TrajectoryCost total=" + std::to_string(c.total) + " terminal=" +
               std::to_string(c.terminal) + " obstacle=" + std::to_string(c.obstacle) +
               " social=" + std::to_string(c.social) +
               " first_collision=" + std::to_string(c.first_collision) + ">";
      });

  py::class_<PoseWiseScorer> pose(m, "PoseWiseScorer", "eq. traj_cost: terminal + pose-wise obstacle terms.");
  scorer_methods<PoseWiseScorer>(pose);
  py::class_<SocialScorer> social(m, "SocialScorer", "DGap+Social: eq. rel_vel_cost over the poses.");
  scorer_methods<SocialScorer>(social);
  social.def("pose_cost", &SocialScorer::pose_cost, py::arg("pose"));

  py::class_<TrajectoryScorer>(m, "TrajectoryScorer", "Pose-wise and (when weighted) social scorers.")
      .def(py::init<const ScoringConfig&>(), py::arg("config") = ScoringConfig{})
      .def("prepare", &TrajectoryScorer::prepare, py::arg("scans"), py::arg("waypoint"),
           py::keep_alive<1, 2>())
      .def("score", py::overload_cast<const Trajectory&>(&TrajectoryScorer::score, py::const_),
           py::arg("trajectory"))
      .def("score_all",
           py::overload_cast<const std::vector<Trajectory>&>(&TrajectoryScorer::score, py::const_),
           py::arg("trajectories"))
      .def_static("best", &TrajectoryScorer::best, py::arg("costs"))
      .def_property_readonly("config", &TrajectoryScorer::config);
}

}  // namespace dynamic_gap::python
