#include "dynamic_gap/moving_clearance.hpp"

#include <algorithm>
#include <cmath>

#include "dynamic_gap/moved_beams.hpp"

namespace dynamic_gap {

void MovingObstacles::gather(const PropagatedScans& scans, double min_speed) {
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
  // Which beams of L_0 move fast enough: every point of every L_k carries the model of the
  // beam it came from, so the steps need only look up their points' sources. Most cycles
  // of a static scene end here.
  const std::vector<BeamDynamics>& dynamics = scans.dynamics();
  const double min2 = min_speed * min_speed;
  // fast_[src + kShift] for every source a beam can hold, free (-1) and background (-2)
  // included: one look-up per beam and a branch that is almost never taken. The test
  // "src < 0 || ..." branched on free against occupied, which alternates along a scan, and
  // was mispredicted enough to be most of this function's time.
  constexpr long kShift = -PropagatedScans::kBackground;
  static_assert(kShift == 2, "sources below -2 would index before fast_");
  fast_.assign(dynamics.size() + kShift, 0);
  bool any = false;
  for (std::size_t b = 0; b < dynamics.size(); ++b) {
    if (dynamics[b].velocity.squaredNorm() > min2) fast_[b + kShift] = 1, any = true;
  }
  for (std::size_t k = 0; k < scans.steps(); ++k) {
    begin_.push_back(points_.size());
    if (!any) continue;
    // Only the beams a moving point landed in (the others hold static points, background or
    // nothing), in increasing order as a sweep of every beam was: the same points in the same
    // order. The sweep of all steps x beams was a third of scoring.
    for_each_moved_beam(scans, k, [&](std::size_t b) {
      const long src = scans.source(k, b);
      if (!fast_[static_cast<std::size_t>(src + kShift)]) return;  // free, background or slow
      points_.push_back(scans.point(k, b));
      reach_.push_back(scans.reach(k, b));
      velocity_.push_back(dynamics[static_cast<std::size_t>(src)].velocity);
    });
  }
  begin_.push_back(points_.size());
}

double MovingObstacles::clearance(const Trajectory& trajectory, double until) const {
  double nearest = std::numeric_limits<double>::infinity();
  if (scans_ == nullptr || points_.empty()) return nearest;
  const auto& pts = trajectory.points;
  for (std::size_t k = 1; k < pts.size() && pts[k].time <= until; ++k) {
    const std::size_t at = scans_->index_at(pts[k].time);
    const Vec2& p = pts[k].position;
    for (std::size_t j = begin_[at]; j < begin_[at + 1]; ++j) {
      const Vec2 to_pose = p - points_[j];
      const double d = to_pose.norm();
      // Walking toward the pose: v . (p - q) / |p - q| > min_speed (a point on the pose counts).
      if (d > 0.0 && velocity_[j].dot(to_pose) <= min_speed_ * d) continue;
      nearest = std::min(nearest, d - reach_[j]);
    }
  }
  return nearest;
}

}  // namespace dynamic_gap
