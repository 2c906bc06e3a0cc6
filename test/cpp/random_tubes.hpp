/// @file random_tubes.hpp
/// @brief Test utility: seeded random gap tubes, robots and start motions for the property
///        tests of the rollout and feasibility workspace overloads.
#pragma once

#include <random>

#include "gap_factories.hpp"
#include "dynamic_gap/gap_tube.hpp"
#include "dynamic_gap/rollout.hpp"

namespace dynamic_gap::testing {

/// 1-4 segments over the 5 s horizon, some closed, some truncated; gaps ahead of the robot,
/// mostly convex (a few wider than pi), their points static or moving up to 0.6 m/s.
inline GapTube random_tube(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  GapTube t;
  const int n = 1 + static_cast<int>(4 * u(rng)) % 4;
  double start = 0.0;
  for (int i = 0; i < n; ++i) {
    const double lifespan = i + 1 == n ? 5.0 - start : (5.0 - start) * (0.2 + 0.6 * u(rng));
    const double centre = -1.5 + 3.0 * u(rng);
    const double span = u(rng) < 0.05 ? 3.3 : 0.2 + 1.2 * u(rng);
    auto velocity = [&] {
      return u(rng) < 0.4 ? Vec2::Zero() : Vec2(1.2 * u(rng) - 0.6, 1.2 * u(rng) - 0.6);
    };
    const GapPoint right = polar_gap_point(0.8 + 3.0 * u(rng), centre - 0.5 * span, velocity());
    const GapPoint left = polar_gap_point(0.8 + 3.0 * u(rng), centre + 0.5 * span, velocity());
    t.segments.push_back({make_gap(right, left, GapKind::Swept), start, lifespan, u(rng) > 0.25});
    start += lifespan;
  }
  t.truncated = u(rng) < 0.2;
  return t;
}

/// Either model, speeds 0.3-1 m/s, the default steps and acceleration limits.
inline RolloutConfig random_robot(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  RolloutConfig c;
  c.model = u(rng) < 0.5 ? RobotModel::Holonomic : RobotModel::DifferentialDrive;
  c.max_speed = 0.3 + 0.7 * u(rng);
  return c;
}

/// At rest or moving up to 0.5 m/s, turning up to 0.5 rad/s.
inline StartMotion random_start(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  StartMotion s;
  if (u(rng) > -0.5) s.velocity = Vec2(0.5 * u(rng), 0.5 * u(rng));
  s.angular_velocity = 0.5 * u(rng);
  return s;
}

}  // namespace dynamic_gap::testing
