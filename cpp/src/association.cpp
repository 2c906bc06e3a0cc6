#include "dynamic_gap/association.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "dynamic_gap/assignment.hpp"
#include "dynamic_gap/errors.hpp"

namespace dynamic_gap {

void AssociationConfig::validate() const {
  require_config(std::isfinite(max_distance) && max_distance > 0.0, "association.max_distance",
                 "finite and > 0", max_distance);
  require_config(std::isfinite(max_point_speed) && max_point_speed >= 0.0,
                 "association.max_point_speed", "finite and >= 0", max_point_speed);
  require_config(std::isfinite(gate_margin) && gate_margin >= 0.0, "association.gate_margin",
                 "finite and >= 0", gate_margin);
}

double gate_distance(const AssociationConfig& config, double dt) {
  if (config.max_point_speed <= 0.0) return config.max_distance;
  return std::min(config.max_distance, config.gate_margin + config.max_point_speed * dt);
}

PointAssociation associate_points(const std::vector<Vec2>& previous,
                                  const std::vector<Vec2>& current,
                                  const AssociationConfig& config) {
  PointAssociation out;
  AssociationWorkspace workspace;
  associate_points(previous, current, config, workspace, out);
  return out;
}

namespace {
/// Throws InvalidInput naming the first non-finite point as "<name>[i]" (the name is built
/// only then: this check runs on every point of every scan).
void require_finite_points(const std::vector<Vec2>& points, const char* name) {
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!points[i].allFinite()) {
      require_input(false, std::string(name) + "[" + std::to_string(i) + "]", "finite",
                    points[i].transpose());
    }
  }
}
}  // namespace

void associate_points(const std::vector<Vec2>& previous, const std::vector<Vec2>& current,
                      const AssociationConfig& config, AssociationWorkspace& workspace,
                      PointAssociation& out) {
  config.validate();
  const long np = static_cast<long>(previous.size()), nc = static_cast<long>(current.size());
  require_finite_points(previous, "previous");
  require_finite_points(current, "current");
  const double tau = config.max_distance;
  // Gating inside the assignment, not only after it. The paper solves the assignment on raw
  // distances and then discards pairs over tau; but an assignment of min(np, nc) pairs is
  // forced to pair far, unrelated points too, and on raw distances those far pairs can
  // outweigh a valid one: a point staying put (0.5 m) while one point vanishes 50 m to one
  // side and another appears 50 m to the other gives 50 + 50 < 0.5 + 100, so the raw
  // optimum pairs the static point with the far new one and both pairs are then gated away
  // (see the association tests). Every pair over tau therefore costs the same `out_of_gate`,
  // larger than any sum of in-gate distances: the solution keeps the most pairs within tau
  // and, among those, the least total distance. When the raw optimum has every pair within
  // tau it is unchanged.
  const double out_of_gate = tau * static_cast<double>(std::min(np, nc) + 1);
  workspace.distance.resize(static_cast<std::size_t>(np * nc));
  workspace.cost.resize(static_cast<std::size_t>(np * nc));
  Eigen::Map<Eigen::MatrixXd> distance(workspace.distance.data(), np, nc), cost(workspace.cost.data(), np, nc);
  for (long i = 0; i < np; ++i) {
    for (long j = 0; j < nc; ++j) {
      distance(i, j) = (previous[i] - current[j]).norm();
      cost(i, j) = distance(i, j) <= tau ? distance(i, j) : out_of_gate;
    }
  }
  out.previous_of_current.assign(nc, -1);
  out.distance.assign(nc, std::numeric_limits<double>::infinity());
  solve_assignment(cost, workspace.solver, workspace.assignment);
  const Assignment& a = workspace.assignment;
  for (long j = 0; j < nc; ++j) {
    const long i = a.col_to_row[j];
    if (i >= 0 && distance(i, j) <= tau) {
      out.previous_of_current[j] = i;
      out.distance[j] = distance(i, j);
    }
  }
}

std::vector<Vec2> compensate_ego_motion(const std::vector<Vec2>& previous, const Vec2& velocity,
                                        double omega, double dt) {
  std::vector<Vec2> out;
  compensate_ego_motion(previous, velocity, omega, dt, out);
  return out;
}

void compensate_ego_motion(const std::vector<Vec2>& previous, const Vec2& velocity, double omega,
                           double dt, std::vector<Vec2>& out) {
  const Displacement d = integrate_twist(velocity, omega, dt);
  out.clear();
  for (const Vec2& p : previous) out.push_back(to_frame_after(d, p));
}

}  // namespace dynamic_gap
