/// @file geometry.hpp
/// @brief Small planar-geometry helpers shared by every stage (SI units, radians).
#pragma once

#include <Eigen/Core>
#include <cmath>

namespace dynamic_gap {

using Vec2 = Eigen::Vector2d;
using Mat2 = Eigen::Matrix2d;

constexpr double kPi = 3.14159265358979323846;
constexpr double kTwoPi = 2.0 * kPi;

/// @brief Wraps an angle to [-pi, pi).
inline double wrap_angle(double a) {
  a += kPi;
  // fmod(a, 2 pi) without the library call in the two common cases, with the same result
  // bit for bit: a itself on [0, 2 pi), and a - 2 pi on [2 pi, 4 pi), which fmod returns
  // exactly and which the subtraction gives exactly (Sterbenz). fmod was a fifth of the
  // planning cycle with many gaps.
  if (a >= 0.0 && a < kTwoPi) {
  } else if (a >= kTwoPi && a < 2.0 * kTwoPi) {
    a -= kTwoPi;
  } else {
    a = std::fmod(a, kTwoPi);
  }
  if (a < 0.0) a += kTwoPi;
  return a - kPi;
}

/// @brief Bearing of a point in the robot frame (rad, counter-clockwise from +x).
inline double bearing_of(const Vec2& p) { return std::atan2(p.y(), p.x()); }

/// @brief Point at a polar coordinate (range m, bearing rad).
inline Vec2 polar_point(double range, double bearing) {
  return {range * std::cos(bearing), range * std::sin(bearing)};
}

/// @brief Planar rotation matrix R(a).
inline Mat2 rotation(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Mat2 r;
  r << c, -s, s, c;
  return r;
}

/// @brief omega x p for a rotation about +z: (-omega*y, omega*x).
inline Vec2 cross_z(double omega, const Vec2& p) { return {-omega * p.y(), omega * p.x()}; }

/// @brief z component of the cross product a x b.
inline double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

/// @brief A planar pose (m, m, rad).
struct Pose2 {
  Vec2 position = Vec2::Zero();
  double yaw = 0.0;
};

}  // namespace dynamic_gap
