#include "dynamic_gap/ungap.hpp"

#include <algorithm>
#include <cmath>

#include "dynamic_gap/errors.hpp"
#include "dynamic_gap/small_sort.hpp"

namespace dynamic_gap {

void UngapConfig::validate() const {
  require_config(std::isfinite(min_speed) && min_speed >= 0.0, "ungap.min_speed",
                 "finite and >= 0", min_speed);
}

std::vector<Ungap> detect_ungaps(const std::vector<Gap>& gaps, bool full_circle,
                                 const UngapConfig& config) {
  std::vector<Ungap> ungaps;
  detect_ungaps(gaps, full_circle, config, ungaps);
  return ungaps;
}

void detect_ungaps(const std::vector<Gap>& gaps, bool full_circle, const UngapConfig& config,
                   std::vector<Ungap>& ungaps) {
  config.validate();
  ungaps.clear();
  thread_local std::vector<GapPointRef> order;  // scratch, reused (no allocation once warm)
  order.clear();
  for (std::size_t g = 0; g < gaps.size(); ++g) {
    for (Side s : kSides) order.push_back({g, s});
  }
  auto point = [&](const GapPointRef& r) -> const GapPoint& { return gaps[r.gap].point(r.side); };
  // Two gaps can share a point (a swept gap ends on the return that starts a radial gap).
  // At equal bearings the left point of the earlier gap must come first, whatever the list
  // order (on a full circle the gap at the ordering anchor is listed last): sorting by bearing
  // alone left them in list order and made "ungaps" across the free space of both gaps.
  stable_small_sort(order.begin(), order.end(), [&](const GapPointRef& a, const GapPointRef& b) {
    const double ba = point(a).bearing, bb = point(b).bearing;
    if (ba != bb) return ba < bb;
    return a.side == Side::Left && b.side == Side::Right;
  });

  const std::size_t m = order.size();
  if (m < 2) return;
  const std::size_t pairs = full_circle ? m : m - 1;
  for (std::size_t k = 0; k < pairs; ++k) {
    const GapPointRef& a = order[k];
    const GapPointRef& b = order[(k + 1) % m];
    if (a.gap == b.gap) continue;
    // An ungap is the obstacle space from the left point of one gap to the right point of the
    // next. Any other adjacent pair means the gaps overlap (the input was not simplified):
    // the space between such points is free, not an obstacle.
    if (a.side != Side::Left || b.side != Side::Right) continue;
    const GapPoint& pa = point(a);
    const GapPoint& pb = point(b);
    // Two gaps that share an end (a radial gap whose far point bounds the next free run)
    // have no obstacle space between them: no ungap there.
    if ((pa.position - pb.position).norm() < 1e-9) continue;
    const bool dynamic = pa.velocity.norm() >= config.min_speed &&
                         pb.velocity.norm() >= config.min_speed &&
                         pa.velocity.dot(pb.velocity) > 0.0;
    if (!dynamic) continue;
    Ungap u;
    u.points = {a, b};
    u.receding = pa.position.dot(pa.velocity) > 0.0 && pb.position.dot(pb.velocity) > 0.0;
    ungaps.push_back(u);
  }
}

}  // namespace dynamic_gap
