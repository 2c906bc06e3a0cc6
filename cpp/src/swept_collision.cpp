#include "dynamic_gap/swept_collision.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace dynamic_gap {

namespace {

/// Calls f(beam) for every beam of L_k that holds a moving point
/// (PropagatedScans::moved), in increasing order, skipping eight beams at a time where
/// none does (most beams of a scene are static structure or free).
template <typename F>
void for_each_moved_beam(const PropagatedScans& scans, std::size_t k, F&& f) {
  const std::uint8_t* moved = scans.moved(k);
  const std::size_t n = scans.beams();
  for (std::size_t b = 0; b < n; ++b) {
    if (b % 8 == 0 && b + 8 <= n) {
      std::uint64_t eight;
      std::memcpy(&eight, moved + b, sizeof eight);
      if (eight == 0) {
        b += 7;
        continue;
      }
    }
    if (moved[b]) f(b);
  }
}

}  // namespace

double closest_fraction(const Vec2& a, const Vec2& d) {
  const double dd = d.squaredNorm();
  return dd > 0.0 ? std::clamp(-a.dot(d) / dd, 0.0, 1.0) : 0.0;
}

double closest_approach(const Vec2& a, const Vec2& d) {
  return (a + closest_fraction(a, d) * d).norm();
}

bool enters(const RobotStep& step, const Vec2& q, const Vec2& v, double tq, double reach,
            double radius) {
  // Relative position robot - point: a at t0, a + d at t1.
  const Vec2 a = step.from - (q + v * (step.t0 - tq));
  const Vec2 d = (step.to - step.from) - v * (step.t1 - step.t0);
  if (a.norm() - reach <= radius) return false;
  return closest_approach(a, d) - reach <= radius;
}

void MovingGroups::gather(const PropagatedScans& scans) {
  scans_ = &scans;
  // At most one point per beam and scan: room for that once per scan size. The buffers are
  // written by index, not pushed (this gathering, once per cycle over every moving point of
  // every step, was most of what the check between samples added to a cycle).
  const std::size_t bound = scans.beams() * scans.steps();
  points_.resize(bound);
  velocities_.resize(bound);
  reach_.resize(bound);
  groups_.reserve(bound);
  groups_.clear();
  group_begin_.clear();
  point_begin_.clear();
  const std::vector<BeamDynamics>& dynamics = scans.dynamics();
  std::uint32_t count = 0;
  for (std::size_t k = 0; k < scans.steps(); ++k) {
    group_begin_.push_back(groups_.size());
    point_begin_.push_back(count);
    std::uint32_t begin = count;
    std::size_t last = 0;
    for_each_moved_beam(scans, k, [&](std::size_t b) {
      const long src = scans.source(k, b);
      if (src < 0) return;
      // A new group past a beam without a moving point (another surface) or once full.
      if (count > begin && (b > last + 1 || count - begin == kGroupSize)) {
        close_group(begin, count);
        begin = count;
      }
      points_[count] = scans.point(k, b);
      velocities_[count] = dynamics[static_cast<std::size_t>(src)].velocity;
      reach_[count] = scans.reach(k, b);
      ++count;
      last = b;
    });
    if (count > begin) close_group(begin, count);
  }
  group_begin_.push_back(groups_.size());
  point_begin_.push_back(count);
}

void MovingGroups::close_group(std::uint32_t begin, std::uint32_t end) {
  Vec2 lo = points_[begin], hi = lo, vlo = velocities_[begin], vhi = vlo;
  for (std::uint32_t j = begin + 1; j < end; ++j) {
    lo = lo.cwiseMin(points_[j]);
    hi = hi.cwiseMax(points_[j]);
    vlo = vlo.cwiseMin(velocities_[j]);
    vhi = vhi.cwiseMax(velocities_[j]);
  }
  Group g;
  g.center = 0.5 * (lo + hi);
  g.velocity = 0.5 * (vlo + vhi);
  double radius2 = 0.0, spread2 = 0.0;  // one square root each, not one per point
  for (std::uint32_t j = begin; j < end; ++j) {
    radius2 = std::max(radius2, (points_[j] - g.center).squaredNorm());
    spread2 = std::max(spread2, (velocities_[j] - g.velocity).squaredNorm());
    g.reach = std::max(g.reach, reach_[j]);
  }
  g.radius = std::sqrt(radius2);
  g.spread = std::sqrt(spread2);
  g.begin = begin;
  g.end = end;
  groups_.push_back(g);
}

bool MovingGroups::entered(std::size_t k, const RobotStep& step, double radius) const {
  if (scans_ == nullptr || groups(k) == 0) return false;
  const double tk = scans_->time(k);
  const Vec2 moved = step.to - step.from;
  const double dt = step.t1 - step.t0;
  // Longest time between t_k and an instant of the step: how far a point's velocity spread
  // can carry it from its group's circle.
  const double apart = std::max(std::abs(step.t0 - tk), std::abs(step.t1 - tk));
  for (std::size_t i = group_begin_[k]; i < group_begin_[k + 1]; ++i) {
    const Group& g = groups_[i];
    // Every point of the group is within this of the centre moving at the group's velocity.
    const double slack = radius + g.radius + g.spread * apart + g.reach;
    const Vec2 end = step.to - (g.center + g.velocity * (step.t1 - tk));
    const Vec2 change = moved - g.velocity * dt;
    // The centre's distance over the step is at least |end| - |change|; then exactly.
    if (end.norm() - change.norm() > slack) continue;
    if (closest_approach(end - change, change) > slack) continue;
    for (std::uint32_t j = g.begin; j < g.end; ++j) {
      if (enters(step, points_[j], velocities_[j], tk, reach_[j], radius)) return true;
    }
  }
  return false;
}

}  // namespace dynamic_gap
