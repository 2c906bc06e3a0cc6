/// @file surface_merges.cpp
/// @brief Surfaces of the previous scan that meet in this one are tracked apart.
///
/// Two people passing shoulder to shoulder, a person stepping beside a wall: for a few scans
/// their returns form one run without a range jump, i.e. one surface of segment(). Tracked as
/// one, the run continued the filter most of its returns matched, and every other return read
/// that filter's velocity; when the run fell apart again, both halves continued the same filter
/// (Hospital, holonomic, issue 12: a person walking at the robot merged so with one walking
/// away, read as walking away for a second, and the robot stopped in their path). So a surface
/// whose returns match different predicted surfaces, each over at least min_beams returns, is
/// cut between them, and each part continues its own filter in measure().
#include <algorithm>
#include <cmath>
#include <cstddef>

#include <Eigen/LU>

#include "dynamic_gap/surface_tracking.hpp"

namespace dynamic_gap {

void SurfaceTracker::join(std::size_t from, std::size_t into) {
  Run& to = runs_[into];
  to.first = std::min(to.first, runs_[from].first);
  to.last = std::max(to.last, runs_[from].last);
  to.count += runs_[from].count;
  runs_.erase(runs_.begin() + static_cast<std::ptrdiff_t>(from));
}

bool SurfaceTracker::move_alike(long a, long b) const {
  if (a == b) return true;
  const TrackedSurface& sa = previous_.surfaces[static_cast<std::size_t>(a)];
  const TrackedSurface& sb = previous_.surfaces[static_cast<std::size_t>(b)];
  const Vec2 d = sa.velocity - sb.velocity;
  // Told apart as a moving surface is told from a still one (SurfaceTrackingConfig).
  return d.norm() < config_.min_speed ||
         d.dot(Mat2(sa.covariance + sb.covariance).inverse() * d) < config_.significance;
}

void SurfaceTracker::join_alike(bool by_motion) {
  for (std::size_t r = 1; r < runs_.size();) {
    const bool alike = by_motion ? move_alike(runs_[r - 1].label, runs_[r].label) : runs_[r - 1].label == runs_[r].label;
    if (!alike) {
      ++r;
      continue;
    }
    if (runs_[r].count > runs_[r - 1].count) runs_[r - 1].label = runs_[r].label;
    join(r, r - 1);
  }
}

void SurfaceTracker::split_merged(const PolarScan& scan) {
  const std::size_t n = scan.size();
  const std::size_t min_beams = static_cast<std::size_t>(config_.min_beams);
  std::vector<TrackedSurface>& parts = split_;
  parts.clear();
  parts.reserve(next_.surfaces.capacity());  // as many surfaces as segment() reserved
  runs_.reserve(n);
  bool any = false;
  for (const TrackedSurface& t : next_.surfaces) {
    // The runs of consecutive matched returns that match one predicted surface (unmatched
    // returns between them do not end a run), as offsets into the surface.
    runs_.clear();
    // Every return of every scan passes here: the beam is stepped, not taken modulo n (an
    // integer division per return was a fifth of measure()); the cutting below is rare.
    for (std::size_t k = 0, b = t.first_beam; k < t.beams; ++k, b = b + 1 == n ? 0 : b + 1) {
      const Predicted& z = predicted_[b];
      if (z.surface < 0 || !(std::abs(scan.range(b) - z.range) < config_.gate)) continue;
      if (!runs_.empty() && runs_.back().label == z.surface) {
        runs_.back().last = k;
        ++runs_.back().count;
      } else {
        runs_.push_back({z.surface, k, k, 1});
      }
    }
    // A run of fewer than min_beams matches (a few returns of the surface behind, a leg
    // predicted a beam off) joins its larger neighbour; neighbours that move alike then join,
    // the larger's label kept: a wall that an occluder had cut in two, both halves static, is
    // one surface again (cut, its halves' velocities were noisier: 0.10 m/s on a still wall).
    while (runs_.size() > 1) {
      std::size_t shortest = 0;
      for (std::size_t r = 1; r < runs_.size(); ++r) {
        if (runs_[r].count < runs_[shortest].count) shortest = r;
      }
      if (runs_[shortest].count >= min_beams) break;
      const bool into_previous =
          shortest + 1 == runs_.size() || (shortest > 0 && runs_[shortest - 1].count >= runs_[shortest + 1].count);
      join(shortest, into_previous ? shortest - 1 : shortest + 1);
      join_alike(false);
    }
    join_alike(true);
    if (runs_.size() <= 1) {
      parts.push_back(t);
      continue;
    }
    any = true;
    // Cut halfway between the last match of one run and the first of the next.
    std::size_t begin = 0;
    for (std::size_t r = 0; r < runs_.size(); ++r) {
      const std::size_t end = r + 1 < runs_.size() ? (runs_[r].last + runs_[r + 1].first + 1) / 2 : t.beams;
      TrackedSurface p;
      p.first_beam = (t.first_beam + begin) % n;
      p.beams = end - begin;
      Vec2 sum = Vec2::Zero();
      for (std::size_t k = begin; k < end; ++k) sum += next_.points[(t.first_beam + k) % n];
      p.centroid = sum / static_cast<double>(p.beams);
      parts.push_back(p);
      begin = end;
    }
  }
  if (!any) return;
  next_.surfaces.swap(parts);
  for (std::size_t s = 0; s < next_.surfaces.size(); ++s) {
    const TrackedSurface& t = next_.surfaces[s];
    for (std::size_t k = 0; k < t.beams; ++k) next_.surface_of[(t.first_beam + k) % n] = static_cast<long>(s);
  }
}

}  // namespace dynamic_gap
