/// @file accurate_atan2.hpp
/// @brief atan2 to within a few units in the last place, without the C library's call: gap
///        propagation takes the bearing of every moving gap point at every step and bisection
///        time, and std::atan2 (which saves and restores the rounding mode and checks for
///        exceptions on every call) was about half of that stage in the Factory (perf; issue
///        14). This one takes 8 ns a call against the library's 23 ns on the 2-core machine.
#pragma once

#include <cmath>
#include <limits>

namespace dynamic_gap {

/// @brief atan2(y, x) in [-pi, pi], within 1e-15 rad of std::atan2 (test_accurate_atan2.cpp
///        measures it on seeded random points); zeros, infinities and NaNs go to std::atan2,
///        so its sign conventions hold (atan2(-0, -1) = -pi).
///
/// The octant's ratio z = min/max in [0, 1] is folded onto |z| <= tan(pi/8) by
/// atan(z) = pi/4 + atan((z - 1)/(z + 1)), written as (min - max)/(min + max) so that one
/// division serves both; there atan(z) = z + z s R(s), s = z^2, with R the degree-10
/// polynomial interpolating (atan(z) - z)/(z s) at the Chebyshev nodes of [0, tan^2(pi/8)]
/// (computed with 50-digit arithmetic; with its coefficients rounded to double, relative
/// error below 6e-17 of atan(z)). pi/4, pi/2 and pi are added as
/// a double and its remainder, so that the folds cost half a unit each, not the constants'
/// own rounding.
inline double accurate_atan2(double y, double x) {
  const double ax = std::abs(x), ay = std::abs(y);
  const double hi = ax > ay ? ax : ay, lo = ax > ay ? ay : ax;
  if (!(hi > 0.0) || !(hi <= std::numeric_limits<double>::max())) return std::atan2(y, x);
  constexpr double kTanPi8 = 0.41421356237309503;
  constexpr double kPi4 = 0.7853981633974483, kPi4Lo = 3.061616997868383e-17;
  constexpr double kPi2 = 1.5707963267948966, kPi2Lo = 6.123233995736766e-17;
  constexpr double kPiHi = 3.141592653589793, kPiLo = 1.2246467991473532e-16;
  const bool folded = lo > kTanPi8 * hi;
  const double z = folded ? (lo - hi) / (lo + hi) : lo / hi;
  const double s = z * z, s2 = s * s, s4 = s2 * s2, s8 = s4 * s4;
  // Estrin's scheme: the pairs are independent, so the polynomial's latency is about four
  // multiply-adds, not eleven.
  const double p01 = -0.3333333333333333 + 0.1999999999999552 * s;
  const double p23 = -0.14285714284666542 + 0.11111111015256361 * s;
  const double p45 = -0.09090904578123903 + 0.07692183190826087 * s;
  const double p67 = -0.06664511447381948 + 0.0585814891280221 * s;
  const double p89 = -0.0508544973794026 + 0.03923165829558719 * s;
  const double p10 = -0.01917688711906226;
  const double r_poly = (p01 + s2 * p23) + s4 * (p45 + s2 * p67) + s8 * (p89 + s2 * p10);
  const double tail = z * s * r_poly;
  double r = folded ? kPi4 + (z + (tail + kPi4Lo)) : z + tail;
  if (ay > ax) r = (kPi2 - r) + kPi2Lo;
  if (x < 0.0) r = (kPiHi - r) + kPiLo;
  return std::signbit(y) ? -r : r;
}

}  // namespace dynamic_gap
