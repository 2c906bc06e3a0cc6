#include "dynamic_gap/association.hpp"

#include <cmath>
#include <limits>

#include "dynamic_gap/assignment.hpp"
#include "dynamic_gap/errors.hpp"

namespace dynamic_gap {

void AssociationConfig::validate() const {
  require_config(std::isfinite(max_distance) && max_distance > 0.0, "association.max_distance",
                 "finite and > 0", max_distance);
}

PointAssociation associate_points(const std::vector<Vec2>& previous,
                                  const std::vector<Vec2>& current,
                                  const AssociationConfig& config) {
  config.validate();
  const long np = static_cast<long>(previous.size()), nc = static_cast<long>(current.size());
  Eigen::MatrixXd cost(np, nc);
  for (long i = 0; i < np; ++i) {
    for (long j = 0; j < nc; ++j) cost(i, j) = (previous[i] - current[j]).norm();
  }
  PointAssociation out;
  out.previous_of_current.assign(nc, -1);
  out.distance.assign(nc, std::numeric_limits<double>::infinity());
  const Assignment a = solve_assignment(cost);
  for (long j = 0; j < nc; ++j) {
    const long i = a.col_to_row[j];
    if (i >= 0 && cost(i, j) <= config.max_distance) {
      out.previous_of_current[j] = i;
      out.distance[j] = cost(i, j);
    }
  }
  return out;
}

std::vector<Vec2> compensate_ego_motion(const std::vector<Vec2>& previous, const Vec2& velocity,
                                        double omega, double dt) {
  const Displacement d = integrate_twist(velocity, omega, dt);
  std::vector<Vec2> out;
  out.reserve(previous.size());
  for (const Vec2& p : previous) out.push_back(to_frame_after(d, p));
  return out;
}

}  // namespace dynamic_gap
