#include "dynamic_gap/rollout.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "dynamic_gap/errors.hpp"
#include "dynamic_gap/pursuit_guidance.hpp"

namespace dynamic_gap {

void RolloutConfig::validate() const {
  require_config(std::isfinite(step) && step > 0.0, "rollout.step", "> 0", step);
  require_config(std::isfinite(horizon) && horizon > 0.0, "rollout.horizon", "> 0", horizon);
  require_config(std::isfinite(max_speed) && max_speed > 0.0, "rollout.max_speed", "> 0",
                 max_speed);
  require_config(std::isfinite(max_angular_velocity) && max_angular_velocity > 0.0,
                 "rollout.max_angular_velocity", "> 0", max_angular_velocity);
  require_config(std::isfinite(heading_gain) && heading_gain > 0.0, "rollout.heading_gain", "> 0",
                 heading_gain);
  require_config(std::isfinite(integration_step) && integration_step > 0.0,
                 "rollout.integration_step", "> 0", integration_step);
  require_config(std::isfinite(pass_distance) && pass_distance >= 0.0, "rollout.pass_distance",
                 ">= 0", pass_distance);
  require_config(std::isfinite(trail_gain) && trail_gain >= 0.0, "rollout.trail_gain", ">= 0",
                 trail_gain);
  require_config(std::isfinite(max_linear_acceleration) && max_linear_acceleration > 0.0,
                 "rollout.max_linear_acceleration", "> 0", max_linear_acceleration);
  require_config(std::isfinite(max_angular_acceleration) && max_angular_acceleration > 0.0,
                 "rollout.max_angular_acceleration", "> 0", max_angular_acceleration);
  require_config(std::isfinite(max_reverse_speed) && max_reverse_speed >= 0.0,
                 "rollout.max_reverse_speed", ">= 0", max_reverse_speed);
}

namespace {

constexpr double kTimeEps = 1e-9;
constexpr double kSpeedEps = 1e-9;

Vec2 unit(double a) { return {std::cos(a), std::sin(a)}; }

/// Bitwise equality (== would equate -0 and +0, whose bearings differ).
bool same_bits(const Vec2& a, const Vec2& b) { return std::memcmp(a.data(), b.data(), sizeof(Vec2)) == 0; }
bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof(double)) == 0; }

/// Parallel navigation (pursuit_guidance.hpp) in vector form, for the rollout's inner loop:
/// the same course, with the heading as a unit vector (no atan2, asin or sincos per tick:
/// they were a tenth of the planning cycle once feasibility rolled every tube out as well).
/// theta_e is measured from the line of sight u toward its normal n (u turned +90 deg), so
/// sin(theta_e) = (v_g . n) / v and cos(theta_e) = sqrt(1 - sin^2) >= 0.
struct Course {
  bool feasible = false;
  Vec2 direction = Vec2::Zero();  ///< unit heading of the intercept course
  double time = 0.0;              ///< time to the intercept (s)
};

/// `r` is goal.norm(), which the caller has at hand.
Course pn_course(const Vec2& goal, double r, const Vec2& goal_velocity, double speed) {
  // Checked only when it fails: this runs every tick.
  if (!goal.allFinite()) require_input(false, "goal", "finite", goal.transpose());
  if (!goal_velocity.allFinite())
    require_input(false, "goal_velocity", "finite", goal_velocity.transpose());
  Course out;
  const Vec2 u = goal / r;
  const Vec2 n(-u.y(), u.x());
  // A static goal (every escape, the waypoint) has s = +-0 and c = 1: the same values
  // without the division and the square root.
  const double across = goal_velocity.dot(n);
  const double s = across == 0.0 ? across : across / speed;
  if (std::abs(s) > 1.0) return out;
  const double c = s == 0.0 ? 1.0 : std::sqrt(1.0 - s * s);
  const double closing = speed * c - goal_velocity.dot(u);
  if (!(closing > 0.0)) return out;
  out.feasible = true;
  out.direction = c * u + s * n;
  out.time = r / closing;
  return out;
}

/// The goal's position at time t when it was at `position` at time t0.
Vec2 goal_at(const GapGoal& g, double t0, double t) { return g.position + g.velocity * (t - t0); }

/// One control decision for a tick: the velocity at its start and the yaw rate over it.
struct Tick {
  Vec2 velocity = Vec2::Zero();  ///< world velocity (robot frame at planning time), m/s
  double speed = 0.0;            ///< |velocity|, m/s
  double yaw_rate = 0.0;         ///< unicycle only, rad/s
  double heading_error = 0.0;    ///< unicycle: desired direction minus body yaw, rad
};

/// Integrates the robot through the phases of a rollout (approach, hold, pass, trail) and
/// records trajectory points on the sample grid and at the start of every phase into `out`
/// (cleared first, its capacity kept), or only when and where a goal is met without `out`
/// (a probe: all the kinematic checks need).
class Roller {
 public:
  Roller(const RolloutConfig& c, const std::optional<StartMotion>& start, Trajectory* out,
         Drive drive = Drive::Forward)
      : c_(c), out_(out), reverse_(drive == Drive::Reverse) {
    c_.validate();
    if (reverse_ && c_.model != RobotModel::DifferentialDrive)
      require_input(false, "drive", "Forward for a holonomic robot (it moves in any direction)",
                    "Reverse");
    if (out_) {
      out_->points.clear();
      out_->index = -1;
      out_->arrival_time.reset();
      out_->arrival_segment = -1;
    }
    if (start) {
      require_input(start->velocity.allFinite() && std::isfinite(start->angular_velocity),
                    "start", "finite", start->velocity.transpose());
      limited_ = true;
      velocity_ = start->velocity;  // the body frame at planning time is the planning frame
      speed_ = c_.model == RobotModel::DifferentialDrive ? start->velocity.x() : start->velocity.norm();
      yaw_rate_ = start->angular_velocity;
      if (c_.model == RobotModel::Holonomic && speed_ > kSpeedEps) travel(velocity_);
    }
  }

  double time() const { return t_; }
  bool at_horizon() const { return t_ >= c_.horizon - kTimeEps; }

  /// PN toward `goal` (at goal.position at time t0) until it is met or t_end; with
  /// `stop`, the robot is to stand at the (static) goal: a limited rollout brakes for it.
  /// @return whether the goal was met.
  bool approach(const GapGoal& goal, double t0, double t_end, long segment = 0, bool stop = false) {
    new_phase();
    t_end = std::min(t_end, c_.horizon);
    pass_direction_ = heading_unit();
    while (t_ < t_end - kTimeEps) {
      const Vec2 rel = goal_at(goal, t0, t_) - p_;
      const double distance = rel.norm();
      if (distance < 1e-9) return arrived(segment);
      const Course pn = pn_course(rel, distance, goal.velocity, top_speed());
      if (pn.feasible && first_order_holonomic()) return fly(pn, t_end, segment);
      // Where PN has no solution: re-aim at the goal's current position (pure pursuit).
      const Vec2 aim = pn.feasible ? pn.direction : Vec2(rel / distance);
      pass_direction_ = aim;
      double dt = tick_length(t_end);
      if (limited_) {
        const double speed =
            stop ? std::min(top_speed(), stopping_speed(distance, dt)) : top_speed();
        const Tick cmd = command(speed * aim, std::nullopt, dt);
        // Met where the goal comes closest within this tick, if that is within half a tick's
        // travel at full speed (the relative motion is linear over a tick). A closest approach
        // after the tick is left to the next tick, so the arrival time is that of the closest
        // approach, not of the first tick that ends within the tolerance.
        const Vec2 closing = goal.velocity - mean_velocity(cmd);
        const double cc = closing.squaredNorm();
        const double tau = cc > 0.0 ? std::max(0.0, -rel.dot(closing) / cc) : 0.0;
        const bool met = tau <= dt && (rel + closing * tau).norm() <= 0.5 * c_.max_speed * c_.integration_step;
        if (met) dt = tau;
        if (dt > 0.0) advance(cmd, dt);
        if (met) return arrived(segment);
        continue;
      }
      const Tick cmd = command(top_speed() * aim, std::nullopt, dt);
      bool met = false;
      if (pn.feasible && pn.time <= dt + kTimeEps) {
        // The intercept falls within this tick. Exact for the holonomic model; for the
        // unicycle only once it is (nearly) aligned with the PN heading.
        if (c_.model == RobotModel::Holonomic || std::abs(cmd.heading_error) < kPi / 4) {
          dt = pn.time;
          met = true;
        }
      }
      if (!met && c_.model == RobotModel::DifferentialDrive &&
          distance <= 0.5 * c_.max_speed * c_.integration_step) {
        return arrived(segment);  // within half a tick's travel: met
      }
      advance(cmd, dt);
      if (met) return arrived(segment);
    }
    return false;
  }

  /// The first-order holonomic robot on a feasible PN course to the intercept (or t_end).
  /// PN keeps the line of sight fixed, so the course solved now is the course of every later
  /// tick (exactly so in real arithmetic; re-solved every tick it differed in its last bits
  /// only, at the cost of a third of the planning cycle): the robot flies it at constant
  /// velocity, one tick per sample interval.
  bool fly(const Course& pn, double t_end, long segment) {
    pass_direction_ = pn.direction;
    const double meet = t_ + pn.time;
    const Tick cmd = command(c_.max_speed * pn.direction, std::nullopt, 0.0);
    while (t_ < t_end - kTimeEps) {
      double dt = std::min(next_sample(), t_end) - t_;
      const bool met = meet - t_ <= dt + kTimeEps;
      if (met) dt = meet - t_;
      advance(cmd, dt);
      if (met) return arrived(segment);
    }
    return false;
  }

  /// The speed to end a tick of length dt with so that braking at the limit from then on
  /// stops the robot d metres from here: d - (v_now + v) dt / 2 = v^2 / (2 a) (the mean speed
  /// over a tick is exact for constant acceleration, so the stop lands on the point).
  double stopping_speed(double d, double dt) const {
    const double a = c_.max_linear_acceleration;
    // The speed toward the point: backwards for a reverse drive (speed_ < 0 then).
    const double toward = reverse_ ? -speed_ : speed_;
    const double rest = std::max(0.0, d - 0.5 * std::max(0.0, toward) * dt);
    return a * (std::sqrt(0.25 * dt * dt + 2.0 * rest / a) - 0.5 * dt);
  }

  /// Stands still until t_end; the unicycle turns in place toward `face` meanwhile.
  void hold(double t_end, std::optional<Vec2> face) {
    new_phase();
    t_end = std::min(t_end, c_.horizon);
    while (t_ < t_end - kTimeEps) {
      std::optional<double> face_bearing;
      if (face && (*face - p_).norm() > 1e-9) face_bearing = bearing_of(*face - p_);
      double dt = tick_length(t_end);
      // A holonomic robot at rest stays so: its ticks up to the next sample change only the
      // time, so they are taken as one, to the same (snapped) sample time. Up to t_end itself
      // the ticks are kept: t_end is off the grid, and the sum of the ticks is its time.
      if (standing()) {
        const double next = next_sample();
        if (next < t_end) dt = next - t_;
      }
      advance(command(Vec2::Zero(), face_bearing, dt), dt);
    }
  }

  /// Continues along the last approach heading for pass_distance (or until the horizon).
  void pass() {
    new_phase();
    double travelled = 0.0;
    while (!at_horizon() && travelled < c_.pass_distance - 1e-12) {
      // A first-order holonomic robot keeps one velocity: one tick per sample interval.
      double dt = first_order_holonomic() ? std::min(next_sample(), c_.horizon) - t_
                                          : tick_length(c_.horizon);
      Tick cmd = command(c_.max_speed * pass_direction_, std::nullopt, dt);
      if (cmd.speed > kSpeedEps && cmd.speed * dt > c_.pass_distance - travelled) {
        dt = (c_.pass_distance - travelled) / cmd.speed;
        // A limited robot changes its speed by a * dt: recomputed for the shorter tick (it
        // can only be slower, so the remaining distance is not overshot).
        if (limited_) cmd = command(c_.max_speed * pass_direction_, std::nullopt, dt);
      }
      if (cmd.speed > kSpeedEps && cmd.speed * dt < 1e-9) break;  // less than a nanometre left
      advance(cmd, dt);
      travelled += cmd.speed * dt;
    }
  }

  /// Shadows the goal: velocity v_g + trail_gain (goal - robot), at most max_speed.
  void trail(const GapGoal& goal, double t0) {
    new_phase();
    const auto desired = [&] {
      return Vec2(goal.velocity + c_.trail_gain * (goal_at(goal, t0, t_) - p_));
    };
    // The first-order holonomic robot has just met the goal (trailing follows an arrival):
    // standing on it, it is commanded the goal's velocity, clipped to max_speed, so it stays
    // on the goal or falls behind it along that velocity, and the command never changes
    // (exactly so in real arithmetic; per tick it changed in its last bits only): one tick
    // per sample interval.
    if (first_order_holonomic()) {
      const Tick held = command(desired(), std::nullopt, 0.0);
      while (!at_horizon()) advance(held, std::min(next_sample(), c_.horizon) - t_);
      return;
    }
    while (!at_horizon()) {
      const double dt = tick_length(c_.horizon);
      advance(command(desired(), std::nullopt, dt), dt);
    }
  }

  /// Records that the goal of `segment` is met now.
  bool arrived(long segment) {
    arrival_time_ = t_;
    arrival_segment_ = segment;
    if (out_) {
      out_->arrival_time = t_;
      out_->arrival_segment = segment;
    }
    return true;
  }

  /// When and where a goal was met (a probe's result).
  RolloutArrival arrival() const { return {arrival_time_, arrival_segment_}; }

  void finish(TrajectorySource source) {
    if (!out_) return;
    // The unicycle's velocity is along its (new) yaw.
    if (c_.model == RobotModel::DifferentialDrive)
      last_velocity_ = (reverse_ ? -last_velocity_.norm() : last_velocity_.norm()) * unit(yaw_);
    record(last_velocity_, true);
    out_->source = source;
  }

 private:
  void new_phase() { phase_start_ = true; }

  /// A holonomic point heads where it travels: its yaw is the bearing of its last velocity,
  /// taken (atan2) only when read, and again only when that velocity changed (bitwise).
  void travel(const Vec2& velocity) {
    if (!yaw_stale_ && same_bits(velocity, travel_)) return;
    travel_ = velocity;
    yaw_stale_ = true;
  }
  double yaw() {
    if (yaw_stale_) {
      yaw_ = bearing_of(travel_);
      yaw_stale_ = false;
    }
    return yaw_;
  }
  /// unit(yaw()), the sine and cosine taken again only when the yaw changed.
  Vec2 heading_unit() {
    const double y = yaw();
    if (!unit_valid_ || !same_bits(y, unit_yaw_)) {
      unit_ = unit(y);
      unit_yaw_ = y;
      unit_valid_ = true;
    }
    return unit_;
  }

  /// round(t / step) where t is within kTimeEps of a sample time, which is all the callers
  /// use it for (they compare t with k step); t >= 0, so the truncation of t / step + 1/2 is
  /// that, without a call into libm (std::round is one on x86-64 before SSE4.1).
  double nearest_sample_index(double t) const {
    return static_cast<double>(static_cast<long long>(t / c_.step + 0.5));
  }

  /// The first sample time after now (at least kTimeEps later).
  double next_sample() const {
    double next = (std::floor(t_ / c_.step + kTimeEps) + 1.0) * c_.step;
    if (next - t_ < kTimeEps) next += c_.step;
    return next;
  }

  /// The next tick ends at the next sample time, t_end, or one integration step.
  double tick_length(double t_end) const {
    return std::min({c_.integration_step, next_sample() - t_, t_end - t_});
  }

  /// Its command is its velocity at once, in any direction: the paper's robot (Theorem 1).
  bool first_order_holonomic() const { return c_.model == RobotModel::Holonomic && !limited_; }

  /// Holonomic and at rest (a first-order robot always is between commands): commanded to
  /// stand, it does not move within a tick of any length (an addition of +-0 leaves a
  /// position that is never -0 unchanged).
  bool standing() const {
    return c_.model == RobotModel::Holonomic &&
           (!limited_ || (velocity_.x() == 0.0 && velocity_.y() == 0.0));
  }

  /// The speed limit of this rollout's direction of travel: max_reverse_speed when driving
  /// tail-first, else max_speed.
  double top_speed() const { return reverse_ ? c_.max_reverse_speed : c_.max_speed; }

  /// The control for one tick of length dt toward the desired world velocity.
  Tick command(const Vec2& desired, std::optional<double> face_bearing, double dt) const {
    Tick cmd;
    const double norm = desired.norm();
    const double want = std::min(norm, top_speed());
    if (c_.model == RobotModel::Holonomic) {
      // desired / norm is desired.normalized(), bit for bit (Eigen divides by the same root).
      if (want > kSpeedEps) cmd.velocity = (desired / norm) * want;
      if (limited_) {  // the velocity vector changes by at most a dt
        const Vec2 change = cmd.velocity - velocity_;
        const double most = c_.max_linear_acceleration * dt;
        const double change_norm = change.norm();
        if (change_norm > most) cmd.velocity = velocity_ + change * (most / change_norm);
      }
      cmd.speed = cmd.velocity.norm();
      return cmd;
    }
    // Unicycle: turn toward the desired direction at a rate-limited yaw rate, and slow down
    // while turning, v = v_want max(0, cos(error)): no forward motion beyond 90 degrees of
    // error (turn in place), full speed once aligned. The yaw rate never overshoots the
    // error within one tick. Reversing, the tail is turned toward the desired direction
    // (the error is measured from the heading plus pi, so the turn is the smaller one) and
    // the forward speed is negative.
    double error = 0.0;
    if (want > kSpeedEps) {
      error = wrap_angle(bearing_of(desired) - yaw_ + (reverse_ ? kPi : 0.0));
    } else if (face_bearing) {
      error = wrap_angle(*face_bearing - yaw_);
    }
    double limit = std::min(c_.max_angular_velocity, std::abs(error) / c_.integration_step);
    // Limited: no faster than a yaw rate that can still be braked to zero at the heading,
    // omega^2 = 2 alpha |error|.
    if (limited_) limit = std::min(limit, std::sqrt(2.0 * c_.max_angular_acceleration * std::abs(error)));
    cmd.yaw_rate = std::clamp(c_.heading_gain * error, -limit, limit);
    cmd.heading_error = error;
    cmd.speed = want > kSpeedEps ? want * std::max(0.0, std::cos(error)) : 0.0;
    if (reverse_ && cmd.speed > 0.0) cmd.speed = -cmd.speed;
    if (limited_) {
      const double dw = c_.max_angular_acceleration * dt, dv = c_.max_linear_acceleration * dt;
      cmd.yaw_rate = std::clamp(cmd.yaw_rate, yaw_rate_ - dw, yaw_rate_ + dw);
      cmd.speed = std::clamp(cmd.speed, speed_ - dv, speed_ + dv);
    }
    cmd.velocity = cmd.speed * unit(yaw_);
    return cmd;
  }

  /// The mean velocity over a tick: a limited robot changes its velocity at a constant rate
  /// within the tick (exact for constant acceleration), the first-order one jumps to it.
  Vec2 mean_velocity(const Tick& cmd) const {
    if (!limited_) return cmd.velocity;
    if (c_.model == RobotModel::Holonomic) return 0.5 * (velocity_ + cmd.velocity);
    return 0.5 * (speed_ + cmd.speed) * unit(yaw_);
  }

  void advance(const Tick& cmd, double dt) {
    // The heading of a holonomic point is its direction of travel (kept while standing).
    if (c_.model == RobotModel::Holonomic && cmd.speed > kSpeedEps) travel(cmd.velocity);
    record(cmd.velocity, phase_start_);
    phase_start_ = false;
    if (limited_ && c_.model == RobotModel::Holonomic) {
      p_ += mean_velocity(cmd) * dt;
    } else {
      const double v = limited_ ? 0.5 * (speed_ + cmd.speed) : cmd.speed;
      const double w = limited_ ? 0.5 * (yaw_rate_ + cmd.yaw_rate) : cmd.yaw_rate;
      if (c_.model == RobotModel::Holonomic) {
        p_ += v * dt * heading_unit();
      } else if (std::abs(w) < 1e-12) {
        p_ += v * dt * unit(yaw_);
      } else {  // exact arc of a constant (v, omega)
        const double y1 = yaw_ + w * dt;
        p_ += (v / w) * Vec2(std::sin(y1) - std::sin(yaw_), std::cos(yaw_) - std::cos(y1));
        yaw_ = wrap_angle(y1);
      }
    }
    t_ += dt;
    velocity_ = cmd.velocity;
    speed_ = cmd.speed;
    yaw_rate_ = cmd.yaw_rate;
    const double k = nearest_sample_index(t_);
    if (std::abs(t_ - k * c_.step) < kTimeEps) t_ = k * c_.step;  // land exactly on samples
    if (std::abs(t_ - c_.horizon) < kTimeEps) t_ = c_.horizon;
    last_velocity_ = cmd.velocity;
  }

  /// Appends the current state with the velocity from now on, on the sample grid or when
  /// forced; a second record at the same time replaces the first (right-continuous).
  void record(const Vec2& velocity, bool force) {
    if (!out_) return;
    const double k = nearest_sample_index(t_);
    const bool on_grid = std::abs(t_ - k * c_.step) < kTimeEps;
    if (!on_grid && !force) return;
    const double heading = c_.model == RobotModel::Holonomic ? yaw() : yaw_;
    TrajectoryPoint pt{t_, p_, heading, velocity};
    std::vector<TrajectoryPoint>& points = out_->points;
    if (!points.empty() && std::abs(points.back().time - t_) < kTimeEps) {
      points.back() = pt;
    } else {
      points.push_back(pt);
    }
  }

  RolloutConfig c_;
  Trajectory* out_;  ///< null for a probe
  double t_ = 0.0;
  Vec2 p_ = Vec2::Zero();
  double yaw_ = 0.0;  ///< body yaw (unicycle) or last direction of travel (holonomic, see yaw())
  Vec2 travel_ = Vec2::Zero();  ///< holonomic: the velocity whose bearing is the yaw
  bool yaw_stale_ = false;      ///< holonomic: yaw_ is not yet the bearing of travel_
  Vec2 unit_ = Vec2(1.0, 0.0);  ///< unit(unit_yaw_)
  double unit_yaw_ = 0.0;
  bool unit_valid_ = false;
  Vec2 pass_direction_ = Vec2(1.0, 0.0);  ///< unit heading of the last approach
  Vec2 last_velocity_ = Vec2::Zero();
  bool phase_start_ = true;
  /// Started from a StartMotion: velocities change within the acceleration limits.
  bool limited_ = false;
  /// Differential drive driven tail-first (Drive::Reverse): negative forward speed.
  bool reverse_ = false;
  Vec2 velocity_ = Vec2::Zero();  ///< limited: the world velocity now (m/s)
  double speed_ = 0.0;            ///< limited: the speed (unicycle: signed forward speed), m/s
  double yaw_rate_ = 0.0;         ///< limited unicycle: the yaw rate now (rad/s)
  std::optional<double> arrival_time_;
  long arrival_segment_ = -1;
};

}  // namespace

void rollout_goal_into(const GapGoal& goal, const RolloutConfig& config, Trajectory& out,
                       const std::optional<StartMotion>& start) {
  Roller r(config, start, &out);
  if (r.approach(goal, 0.0, config.horizon)) r.pass();
  r.finish(TrajectorySource::GapTube);
}

Trajectory rollout_goal(const GapGoal& goal, const RolloutConfig& config,
                        const std::optional<StartMotion>& start) {
  Trajectory out;
  rollout_goal_into(goal, config, out, start);
  return out;
}

namespace {

/// rollout_tube into `out` (a probe without it); without `pass_through` it ends where a goal
/// is met.
RolloutArrival roll_tube(const GapTube& tube, const std::vector<GapGoal>& goals,
                         const RolloutConfig& config, const std::optional<StartMotion>& start,
                         bool pass_through, Trajectory* out) {
  if (goals.size() != tube.segments.size()) {
    require_input(false, "goals.size()",
                  "the number of tube segments (" + std::to_string(tube.segments.size()) + ")",
                  goals.size());
  }
  Roller r(config, start, out);
  const std::size_t n = tube.segments.size();
  for (std::size_t i = 0; i < n && !r.at_horizon(); ++i) {
    const TubeSegment& seg = tube.segments[i];
    const double end = seg.start + seg.lifespan;
    if (end <= r.time() + kTimeEps) continue;
    // The goal the robot turns toward while waiting: the next available segment's.
    std::optional<Vec2> next_goal;
    for (std::size_t j = i; j < n && !next_goal; ++j)
      if (tube.segments[j].available) next_goal = goals[j].position;
    if (r.time() < seg.start - kTimeEps) r.hold(seg.start, next_goal);  // a hole in the tube
    if (!seg.available) {
      r.hold(end, next_goal);
      continue;
    }
    if (r.approach(goals[i], seg.start, end, static_cast<long>(i))) {
      if (pass_through) r.pass();
      break;
    }
  }
  r.finish(TrajectorySource::GapTube);
  return r.arrival();
}

}  // namespace

bool place_tube_goals(const GapTube& tube, std::optional<Vec2> waypoint,
                      std::vector<GapGoal>& goals) {
  goals.reserve(tube.segments.capacity());  // propagation reserves a tube's most segments
  goals.assign(tube.segments.size(), GapGoal{});
  for (std::size_t i = 0; i < goals.size(); ++i) {
    if (!tube.segments[i].available) continue;
    const std::optional<GapGoal> g = try_place_gap_goal(tube.segments[i].gap, waypoint);
    if (!g) return false;
    goals[i] = *g;
  }
  return true;
}

namespace {

std::vector<GapGoal> tube_goals(const GapTube& tube, std::optional<Vec2> waypoint) {
  std::vector<GapGoal> goals(tube.segments.size());
  for (std::size_t i = 0; i < goals.size(); ++i)
    if (tube.segments[i].available) goals[i] = place_gap_goal(tube.segments[i].gap, waypoint);
  return goals;
}

}  // namespace

void rollout_tube_into(const GapTube& tube, const std::vector<GapGoal>& goals,
                       const RolloutConfig& config, Trajectory& out,
                       const std::optional<StartMotion>& start) {
  roll_tube(tube, goals, config, start, true, &out);
}

Trajectory rollout_tube(const GapTube& tube, const std::vector<GapGoal>& goals,
                        const RolloutConfig& config, const std::optional<StartMotion>& start) {
  Trajectory out;
  roll_tube(tube, goals, config, start, true, &out);
  return out;
}

Trajectory rollout_tube(const GapTube& tube, const RolloutConfig& config,
                        std::optional<Vec2> waypoint, const std::optional<StartMotion>& start) {
  Trajectory out;
  roll_tube(tube, tube_goals(tube, waypoint), config, start, true, &out);
  return out;
}

Trajectory rollout_tube_to_goal(const GapTube& tube, const RolloutConfig& config,
                                std::optional<Vec2> waypoint, const StartMotion& start) {
  Trajectory out;
  roll_tube(tube, tube_goals(tube, waypoint), config, start, false, &out);
  return out;
}

RolloutArrival tube_arrival(const GapTube& tube, const std::vector<GapGoal>& goals,
                            const RolloutConfig& config, const StartMotion& start) {
  return roll_tube(tube, goals, config, start, false, nullptr);
}

void rollout_ungap_into(const GapGoal& ungap_goal, const RolloutConfig& config, Trajectory& out,
                        const std::optional<StartMotion>& start) {
  Roller r(config, start, &out);
  if (r.approach(ungap_goal, 0.0, config.horizon)) r.trail(ungap_goal, 0.0);
  r.finish(TrajectorySource::Ungap);
}

Trajectory rollout_ungap(const GapGoal& ungap_goal, const RolloutConfig& config,
                         const std::optional<StartMotion>& start) {
  Trajectory out;
  rollout_ungap_into(ungap_goal, config, out, start);
  return out;
}

RolloutArrival ungap_arrival(const GapGoal& ungap_goal, const RolloutConfig& config,
                             const StartMotion& start) {
  Roller r(config, start, nullptr);
  r.approach(ungap_goal, 0.0, config.horizon);  // trailing after the arrival changes nothing
  return r.arrival();
}

namespace {

RolloutArrival roll_to_rest(const Vec2& point, const RolloutConfig& config,
                            const std::optional<StartMotion>& start, Drive drive, Trajectory* out) {
  require_input(point.allFinite(), "point", "finite", point.transpose());
  Roller r(config, start, out, drive);
  r.approach(GapGoal{point, Vec2::Zero(), 0.5}, 0.0, config.horizon, 0, true);
  if (out) r.hold(config.horizon, std::nullopt);  // standing there changes no arrival
  r.finish(TrajectorySource::Evasive);
  return r.arrival();
}

}  // namespace

void rollout_to_rest_into(const Vec2& point, const RolloutConfig& config, Trajectory& out,
                          const std::optional<StartMotion>& start, Drive drive) {
  roll_to_rest(point, config, start, drive, &out);
}

Trajectory rollout_to_rest(const Vec2& point, const RolloutConfig& config,
                           const std::optional<StartMotion>& start, Drive drive) {
  Trajectory out;
  roll_to_rest(point, config, start, drive, &out);
  return out;
}

RolloutArrival rest_arrival(const Vec2& point, const RolloutConfig& config,
                            const StartMotion& start, Drive drive) {
  return roll_to_rest(point, config, start, drive, nullptr);
}

void idle_trajectory_into(const RolloutConfig& config, Trajectory& out) {
  Roller r(config, std::nullopt, &out);
  r.hold(config.horizon, std::nullopt);
  r.finish(TrajectorySource::Idle);
}

Trajectory idle_trajectory(const RolloutConfig& config) {
  Trajectory out;
  idle_trajectory_into(config, out);
  return out;
}

}  // namespace dynamic_gap
