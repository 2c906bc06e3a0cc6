/// @file estimation.hpp
/// @brief Gap-point estimation [paper: Gap Estimation]: one extended Kalman filter per
///        tracked gap point, state X = [p_{s/e}, v_{s/e}] in the rotating robot frame.
///
/// Dynamics (paper, rotating-frame model with constant-velocity points):
///   p' = v - omega x p,   v' = -a_e - omega x v.
/// With omega and a_e held over a step (they are measured inputs) the model is linear in
/// the state, so the EKF Jacobian is exact; the step is integrated in closed form rather
/// than by an Euler step, which matters at high turn rates (see the estimation tests).
#pragma once

#include <Eigen/Core>

#include "dynamic_gap/ego_motion.hpp"
#include "dynamic_gap/geometry.hpp"

namespace dynamic_gap {

using Vec4 = Eigen::Matrix<double, 4, 1>;
using Mat4 = Eigen::Matrix<double, 4, 4>;

struct EstimationConfig {
  /// Power spectral density of the white acceleration driving each point (m^2/s^3):
  /// how quickly a point may change velocity. 0.1 gives a velocity time constant of about
  /// 0.4 s at 25 Hz, enough for walking people, while keeping static corners still:
  /// benchmarks/estimation_tuning.py measured, on the demo scene, false receding ungaps per
  /// frame 0.009 (0.1) vs 0.079 (0.5) and moving-edge velocity error 0.073 vs 0.115 m/s.
  double process_noise = 0.1;
  /// Standard deviation of a range reading (m): a floor. GapPerception gives the filters the
  /// range noise the scans show when that is larger (SurfaceTracker's RangeNoiseEstimate, the
  /// same figure the surface filters assume): told 3 cm by a 5 cm sensor, the filters read the
  /// extra noise as velocity (static corners above v_min, false ungaps).
  double range_noise = 0.03;
  /// Standard deviation of a bearing (rad): about one beam of a 512-beam scan, since a
  /// gap edge is only known to the beam.
  double bearing_noise = 0.012;
  /// Standard deviation of the first position estimate (m).
  double initial_position_std = 0.1;
  /// Standard deviation of the first velocity estimate about the static-world prior (m/s).
  double initial_velocity_std = 1.0;
  /// @brief Throws InvalidConfig naming the field and value.
  void validate() const;
};

/// @brief Measurement covariance of a point measured at (range, bearing) with the polar
///        noise of the config, mapped to x, y by the polar-to-Cartesian Jacobian.
Mat2 measurement_covariance(const Vec2& measured, const EstimationConfig& config);
/// @brief The same with a range noise of `range_noise` (m) instead of the config's.
Mat2 measurement_covariance(const Vec2& measured, double range_noise,
                            const EstimationConfig& config);

/// @brief Closed-form transition of the rotating-frame model over dt with inputs held.
///        Returns F (the exact Jacobian); `input_effect` receives the term due to a_e.
Mat4 transition(double dt, double omega, const Vec2& ego_acceleration, Vec4* input_effect);

/// @brief The EKF of one gap point.
class GapPointFilter {
 public:
  /// @brief Starts at the measured point with the static-world prior v_{s/e} = -v_e.
  GapPointFilter(const Vec2& measured, const Vec2& ego_velocity, const EstimationConfig& config);

  /// @brief Propagates the state dt seconds with ego inputs omega (rad/s), a_e (m/s^2).
  void predict(double dt, double omega, const Vec2& ego_acceleration);
  /// @brief Corrects with a measured position (Joseph form, keeps P symmetric PD).
  void update(const Vec2& measured);
  /// @brief update() for a scan whose ranges have a standard deviation of `range_noise` (m,
  ///        finite and > 0) rather than the config's.
  void update(const Vec2& measured, double range_noise);

  const Vec4& state() const { return x_; }
  const Mat4& covariance() const { return p_; }
  Vec2 position() const { return x_.head<2>(); }
  Vec2 relative_velocity() const { return x_.tail<2>(); }
  /// @brief Gap-only velocity: what the point does in the world, v_{s/e} + v_e (m/s).
  Vec2 world_velocity(const Vec2& ego_velocity) const { return relative_velocity() + ego_velocity; }

 private:
  EstimationConfig config_;
  Vec4 x_;
  Mat4 p_;
};

}  // namespace dynamic_gap
