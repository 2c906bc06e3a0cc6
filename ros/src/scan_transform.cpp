#include "dynamic_gap_ros/scan_transform.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "dynamic_gap/geometry.hpp"

namespace dynamic_gap_ros {
namespace {

using dynamic_gap::kTwoPi;

/// What an output beam has received so far, in order of precedence.
enum class Bin { Unknown, Free, Hit, TooClose };

bool malformed(const sensor_msgs::LaserScan& msg) {
  return msg.ranges.empty() || !std::isfinite(msg.angle_min) || !std::isfinite(msg.angle_increment) ||
         msg.angle_increment == 0.0 || !std::isfinite(msg.range_min) || !std::isfinite(msg.range_max) ||
         msg.range_min < 0.0 || msg.range_max <= msg.range_min;
}

dynamic_gap::LaserScan copy_geometry(const sensor_msgs::LaserScan& msg) {
  dynamic_gap::LaserScan s;
  s.angle_min = msg.angle_min;
  s.angle_increment = msg.angle_increment;
  s.range_min = msg.range_min;
  s.range_max = msg.range_max;
  s.ranges.assign(msg.ranges.begin(), msg.ranges.end());
  return s;
}

double bearing_of(const Eigen::Vector3d& p) { return std::atan2(p.y(), p.x()); }

}  // namespace

bool is_pure_yaw(const Eigen::Isometry3d& laser_in_base) {
  const Eigen::Vector3d t = laser_in_base.translation();
  return std::hypot(t.x(), t.y()) < kPureYawOffset && laser_in_base.linear()(2, 2) > 1.0 - kPureYawTilt;
}

dynamic_gap::LaserScan scan_in_base_frame(const sensor_msgs::LaserScan& msg,
                                          const Eigen::Isometry3d& laser_in_base) {
  dynamic_gap::LaserScan out = copy_geometry(msg);
  if (malformed(msg)) return out;
  const Eigen::Matrix3d& R = laser_in_base.linear();
  const std::size_t n = msg.ranges.size();
  if (msg.angle_increment > 0.0 && is_pure_yaw(laser_in_base)) {
    out.angle_min = dynamic_gap::wrap_angle(msg.angle_min + std::atan2(R(1, 0), R(0, 0)));
    return out;
  }

  const double inc = std::abs(msg.angle_increment);
  const bool full_circle = static_cast<double>(n) * inc >= kTwoPi - 0.5 * inc;
  const auto direction = [&](std::size_t k) {
    const double a = msg.angle_min + static_cast<double>(k) * msg.angle_increment;
    return Eigen::Vector3d(std::cos(a), std::sin(a), 0.0);
  };
  std::size_t beams = n;
  if (full_circle) {
    beams = static_cast<std::size_t>(std::lround(kTwoPi / inc));
    out.angle_min = -dynamic_gap::kPi;
  } else {
    // The field of view rotated into the base: it starts at whichever end the sweep (as seen
    // looking down the base's z axis) starts from.
    const double first = bearing_of(R * direction(0));
    const double last = bearing_of(R * direction(n - 1));
    const double sweep = (R * Eigen::Vector3d::UnitZ()).z() * msg.angle_increment;
    out.angle_min = sweep > 0.0 ? first : last;
  }
  out.angle_increment = inc;
  const Eigen::Vector3d t = laser_in_base.translation();
  const double offset = std::hypot(t.x(), t.y());
  out.range_max = msg.range_max + offset;
  out.range_min = std::max(0.0, msg.range_min - offset);

  std::vector<Bin> kind(beams, Bin::Unknown);
  std::vector<double> range(beams, std::numeric_limits<double>::quiet_NaN());
  const auto bin_of = [&](const Eigen::Vector3d& p) -> long {
    // Offset from the first beam in [-inc/2, 2 pi - inc/2): a point just before beam 0
    // rounds onto it instead of wrapping to the far end.
    double rel = dynamic_gap::wrap_angle(bearing_of(p) - out.angle_min);
    if (rel < -0.5 * inc) rel += kTwoPi;
    const long j = std::lround(rel / inc);
    if (full_circle) return j % static_cast<long>(beams);
    return (j >= 0 && j < static_cast<long>(beams)) ? j : -1;  // outside the field of view
  };

  for (std::size_t k = 0; k < n; ++k) {
    const double r = msg.ranges[k];
    if (std::isnan(r) || (std::isfinite(r) && r < msg.range_min)) continue;  // invalid: no point
    const bool no_return = r >= msg.range_max;  // includes +inf
    const bool too_close = r == -std::numeric_limits<double>::infinity();
    const double at = no_return ? msg.range_max : (too_close ? msg.range_min : r);
    const Eigen::Vector3d p = R * (at * direction(k)) + t;
    const long j = bin_of(p);
    if (j < 0) continue;
    const std::size_t b = static_cast<std::size_t>(j);
    if (too_close) {
      kind[b] = Bin::TooClose;
    } else if (no_return) {
      if (kind[b] == Bin::Unknown) kind[b] = Bin::Free;
    } else if (kind[b] != Bin::TooClose) {
      const double d = std::hypot(p.x(), p.y());
      range[b] = kind[b] == Bin::Hit ? std::min(range[b], d) : d;
      kind[b] = Bin::Hit;
    }
  }
  out.ranges.resize(beams);
  for (std::size_t b = 0; b < beams; ++b) {
    switch (kind[b]) {
      case Bin::Unknown: out.ranges[b] = std::numeric_limits<double>::quiet_NaN(); break;
      case Bin::Free: out.ranges[b] = std::numeric_limits<double>::infinity(); break;
      case Bin::Hit: out.ranges[b] = std::max(range[b], out.range_min); break;
      case Bin::TooClose: out.ranges[b] = -std::numeric_limits<double>::infinity(); break;
    }
  }
  return out;
}

}  // namespace dynamic_gap_ros
