#include "dynamic_gap/moving_clearance.hpp"

#include <algorithm>
#include <cmath>


namespace dynamic_gap {

void MovingObstacles::gather(const PropagatedScans& scans, double min_speed) {
  own_.gather(scans);
  gather(own_, scans, min_speed);
}

void MovingObstacles::gather(const MovingGroups& groups, const PropagatedScans& scans,
                             double min_speed) {
  scans_ = &scans;
  min_speed_ = min_speed;
  // Every beam of every L_k holds at most one point: room for that bound once per scan size,
  // so that a cycle with more people in view than any before allocates nothing.
  const std::size_t bound = scans.beams() * scans.steps();
  points_.reserve(bound);
  reach_.reserve(bound);
  velocity_.reserve(bound);
  points_.clear();
  reach_.clear();
  velocity_.clear();
  begin_.clear();
  // The moving points of each L_k, in beam order, that move faster than min_speed (each
  // carries the model of the beam of L_0 it came from).
  const double min2 = min_speed * min_speed;
  const std::vector<Vec2>& velocity = groups.velocities();
  for (std::size_t k = 0; k < scans.steps(); ++k) {
    begin_.push_back(points_.size());
    for (std::size_t j = groups.point_begin(k), end = groups.point_begin(k + 1); j < end; ++j) {
      if (!(velocity[j].squaredNorm() > min2)) continue;
      points_.push_back(groups.points()[j]);
      reach_.push_back(groups.reach()[j]);
      velocity_.push_back(velocity[j]);
    }
  }
  begin_.push_back(points_.size());
}

double MovingObstacles::clearance(const Trajectory& trajectory, double until) const {
  double nearest = std::numeric_limits<double>::infinity();
  if (scans_ == nullptr || points_.empty()) return nearest;
  const auto& pts = trajectory.points;
  for (std::size_t k = 1; k < pts.size() && pts[k].time <= until; ++k) {
    const std::size_t at = scans_->index_at(pts[k].time);
    const double tk = scans_->time(at);
    const Vec2& p0 = pts[k - 1].position;
    const Vec2 moved = pts[k].position - p0;
    const double t0 = pts[k - 1].time, dt = pts[k].time - t0;
    for (std::size_t j = begin_[at]; j < begin_[at + 1]; ++j) {
      // Robot minus point over the step, both moving uniformly: a at its start, a + d at its
      // end (swept_collision.hpp). Nearest within the step where the two close at its start
      // (a person passing through the robot between two samples), else at its end, the pose:
      // never its start, which is the previous pose, or the robot now (it would cap every
      // candidate's clearance at the distance of a person near now).
      const Vec2& v = velocity_[j];
      const Vec2 a = p0 - (points_[j] + v * (t0 - tk));
      const Vec2 d = moved - v * dt;
      const double s = closest_fraction(a, d);
      const bool within = s > 0.0 && s < 1.0;
      const Vec2 nearest_at = within ? Vec2(a + s * d) : Vec2(a + d);
      // Walking toward the robot, v . (p - q) / |p - q| > min_speed (a point on it counts):
      // at the step's start when the nearest is within it (at the nearest instant itself
      // the point walks across the line between them), else at the pose.
      const Vec2& toward = within ? a : nearest_at;
      const double apart = toward.norm();
      if (apart > 0.0 && v.dot(toward) <= min_speed_ * apart) continue;
      nearest = std::min(nearest, nearest_at.norm() - reach_[j]);
    }
  }
  return nearest;
}

double MovingObstacles::clearance_at_rest(const Trajectory& trajectory, double wait) const {
  // Slower than this (m/s) a pose is at rest (escapes end at exactly zero).
  constexpr double kAtRest = 1e-3;
  double nearest = std::numeric_limits<double>::infinity();
  if (scans_ == nullptr || points_.empty() || trajectory.points.empty() || !(wait >= 0.0)) return nearest;
  const auto& pts = trajectory.points;
  // From where it comes to rest: an escape stops, then stands until the horizon, and a person
  // walking through where it stands before then has walked on, away from it, by its end. A
  // trajectory still moving at its end is left there at its end.
  std::size_t stop = pts.size() - 1;
  const auto at_rest = [&](std::size_t k) { return pts[k].velocity.norm() < kAtRest; };
  while (at_rest(stop) && stop > 0 && at_rest(stop - 1)) --stop;
  const TrajectoryPoint& rest = pts[stop];
  const double standing = pts.back().time - rest.time + wait;
  const std::size_t at = scans_->index_at(rest.time);
  const double tk = scans_->time(at);
  for (std::size_t j = begin_[at]; j < begin_[at + 1]; ++j) {
    // Robot minus point when it stops, and while it stands: a - v s for s in [0, standing].
    const Vec2& v = velocity_[j];
    const Vec2 a = rest.position - (points_[j] + v * (rest.time - tk));
    // Walking toward where the robot stops, as clearance() counts.
    const double apart = a.norm();
    if (apart > 0.0 && v.dot(a) <= min_speed_ * apart) continue;
    nearest = std::min(nearest, closest_approach(a, -standing * v) - reach_[j]);
  }
  return nearest;
}

}  // namespace dynamic_gap
