#include "dynamic_gap/trajectory.hpp"

#include <algorithm>
#include <cmath>

namespace dynamic_gap {

Trajectory continued_to(const Trajectory& trajectory, double duration, double step) {
  Trajectory out;
  continued_to(trajectory, duration, step, out);
  return out;
}

void continued_to(const Trajectory& trajectory, double duration, double step, Trajectory& out) {
  out = trajectory;  // copy-assigned: out's point storage is reused
  if (out.empty() || !(step > 0.0) || out.duration() >= duration) return;
  const TrajectoryPoint end = out.points.back();
  constexpr double kTimeEps = 1e-9;
  double t = (std::floor(end.time / step + kTimeEps) + 1.0) * step;
  for (;; t += step) {
    const double at = std::min(t, duration);
    TrajectoryPoint p = end;
    p.time = at;
    p.position = end.position + end.velocity * (at - end.time);
    out.points.push_back(p);
    if (at >= duration - kTimeEps) break;
  }
}

}  // namespace dynamic_gap
