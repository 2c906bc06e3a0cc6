#include "dynamic_gap/scoring.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

#include "dynamic_gap/errors.hpp"

namespace dynamic_gap {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

bool finite_nonneg(double x) { return std::isfinite(x) && x >= 0.0; }

/// Calls f(beam) for every beam of the scans that can hold a point within radius of p, in
/// increasing index from the clockwise end of p's bearing window, skipping whole blocks of
/// BlockRanges::kBlock beams for which keep_block(block) is false.
template <typename Keep, typename F>
void for_each_beam_near(const PropagatedScans& scans, const Vec2& p, double radius,
                        Keep&& keep_block, F&& f) {
  const long n = static_cast<long>(scans.beams());
  const long block = static_cast<long>(BlockRanges::kBlock);
  // Beams [lo, hi) of the scan, block by block.
  auto run = [&](long lo, long hi) {
    for (long j = lo / block; j * block < hi; ++j) {
      if (!keep_block(static_cast<std::size_t>(j))) continue;
      const long end = std::min(hi, (j + 1) * block);
      for (long b = std::max(lo, j * block); b < end; ++b) f(static_cast<std::size_t>(b));
    }
  };
  const double rp = p.norm();
  if (rp <= radius) {
    run(0, n);
    return;
  }
  const double inc = scans.angle_increment();
  const double half = std::asin(radius / rp);
  // +1 beam: a propagated point lies up to half a beam off its beam's axis.
  const long m = static_cast<long>(std::ceil(half / inc)) + 1;
  // Beams per turn: the index arithmetic wraps at a full turn even on a partial scan, so a
  // bearing just clockwise of angle_min reaches beam 0 from the top of the turn.
  const long turn = std::max(n, std::lround(kTwoPi / inc));
  if (2 * m + 1 >= turn) {
    run(0, n);
    return;
  }
  const double offset = wrap_angle(bearing_of(p) - scans.angle_min() - kPi) + kPi;
  const long c = std::lround(offset / inc);
  // Window indices c - m .. c + m taken modulo the turn: at most two runs (less than a turn),
  // the part up to the top of the turn first, as a sweep of the window visits them.
  const long first = (((c - m) % turn) + turn) % turn;
  const long count = 2 * m + 1;
  const long top = std::min(first + count, turn);
  run(first, std::min(top, n));
  if (first + count > turn) run(0, std::min(first + count - turn, n));
}

template <typename F>
void for_each_beam_near(const PropagatedScans& scans, const Vec2& p, double radius, F&& f) {
  for_each_beam_near(scans, p, radius, [](std::size_t) { return true; }, f);
}

/// for_each_beam_near with the beams of a pose within radius of the robot taken from `near`
/// (built with 2 radius), the only ones that can be within radius of it.
template <typename F>
void for_each_beam_near(const PropagatedScans& scans, const NearBeams& near, std::size_t k,
                        const Vec2& p, double radius, F&& f) {
  if (p.norm() <= radius) {
    for (std::size_t b : near.beams(k)) f(b);
    return;
  }
  for_each_beam_near(scans, p, radius, f);
}

/// d(p; L_k) below cutoff (+inf if none) over the beams that visit(f) calls f with, and the
/// hidden points of L_k. A point with a reach (an unconverged track) counts as |q - p| less
/// its reach (negative: p is within it); visit must cover cutoff + scans.max_reach(k).
template <typename Visit>
double distance_over(const PropagatedScans& scans, std::size_t k, const Vec2& p, double cutoff,
                     Visit&& visit) {
  double best2 = cutoff * cutoff;
  bool found = false;
  auto take_static = [&](const Vec2& q) {
    const double d2 = (q - p).squaredNorm();
    if (d2 < best2) {
      best2 = d2;
      found = true;
    }
  };
  // Static points a moving point covers at t_k (a few per person): all of them.
  const Vec2* hidden = scans.hidden(k);
  if (!(scans.max_reach(k) > 0.0)) {
    visit([&](std::size_t b) {
      if (scans.occupied(k, b)) take_static(scans.point(k, b));
    });
    for (std::size_t j = 0, m = scans.hidden_count(k); j < m; ++j) take_static(hidden[j]);
    return found ? std::sqrt(best2) : kInf;
  }
  double best = cutoff;  // below 0 once p is within some point's reach
  auto take = [&](const Vec2& q, double reach) {
    const double d2 = (q - p).squaredNorm();
    if (reach == 0.0) {
      if (best > 0.0 && d2 < best * best) best = std::sqrt(d2), found = true;
    } else if (const double d = std::sqrt(d2) - reach; d < best) {
      best = d, found = true;
    }
  };
  visit([&](std::size_t b) {
    if (scans.occupied(k, b)) take(scans.point(k, b), scans.reach(k, b));
  });
  for (std::size_t j = 0, m = scans.hidden_count(k); j < m; ++j) take(hidden[j], 0.0);
  return found ? best : kInf;
}

bool is_moving(const PropagatedScans& scans, std::size_t k, std::size_t beam) {
  const long src = scans.source(k, beam);
  return src >= 0 && scans.dynamics()[static_cast<std::size_t>(src)].dynamic;
}
}  // namespace

void ScoringConfig::validate() const {
  require_config(finite_nonneg(terminal_weight), "scoring.terminal_weight", "finite and >= 0",
                 terminal_weight);
  require_config(finite_nonneg(obstacle_weight), "scoring.obstacle_weight", "finite and >= 0",
                 obstacle_weight);
  require_config(finite_nonneg(obstacle_decay), "scoring.obstacle_decay", "finite and >= 0",
                 obstacle_decay);
  require_config(std::isfinite(inflated_radius) && inflated_radius > 0.0,
                 "scoring.inflated_radius", "finite and > 0", inflated_radius);
  require_config(std::isfinite(max_distance) && max_distance > inflated_radius,
                 "scoring.max_distance", "finite and > scoring.inflated_radius", max_distance);
  require_config(finite_nonneg(social_weight), "scoring.social_weight", "finite and >= 0",
                 social_weight);
  require_config(std::isfinite(social_radius) && social_radius > 0.0, "scoring.social_radius",
                 "finite and > 0", social_radius);
}

double obstacle_cost(double d, const ScoringConfig& config) {
  if (d <= config.inflated_radius) return kInf;
  if (d >= config.max_distance) return 0.0;
  return config.obstacle_weight * std::exp(-config.obstacle_decay * (d - config.inflated_radius));
}

double relative_velocity_cost(const Vec2& robot_position, const Vec2& robot_velocity,
                              const Vec2& human_position, const Vec2& human_velocity) {
  const Vec2 to_human = human_position - robot_position;  // P_r P_h
  const double dist = to_human.norm();
  if (!(dist > 0.0)) return 0.0;
  const Vec2 v_rel = robot_velocity - human_velocity;
  return (std::max(v_rel.dot(to_human), 0.0) + robot_velocity.norm()) / dist;
}

double scan_distance(const PropagatedScans& scans, std::size_t k, const Vec2& p, double cutoff) {
  const double radius = cutoff + scans.max_reach(k);
  return distance_over(scans, k, p, cutoff,
                       [&](auto&& f) { for_each_beam_near(scans, p, radius, f); });
}

void NearBeams::reset(const PropagatedScans& scans, double radius) {
  scans_ = &scans;
  radius_ = radius;
  beams_.resize(scans.steps());  // keeps the lists' capacity from cycle to cycle
  built_.assign(scans.steps(), false);
}

const std::vector<std::size_t>& NearBeams::beams(std::size_t k) const {
  std::vector<std::size_t>& out = beams_[k];
  if (built_[k]) return out;
  // A margin far above rounding: a beam left out must be clearly out of reach.
  const double r2 = (radius_ + 1e-6) * (radius_ + 1e-6);
  // A beam's range is its point's norm (to a few ulp): the ranges, one contiguous block,
  // rule out most beams before their points are read.
  const double* range = scans_->ranges(k);
  const double beyond = radius_ + 1e-5;
  out.reserve(scans_->beams());  // at most every beam: no growth once per scan size
  out.clear();
  for (std::size_t b = 0; b < scans_->beams(); ++b) {
    if (range[b] > beyond) continue;
    if (scans_->occupied(k, b) && scans_->point(k, b).squaredNorm() <= r2) out.push_back(b);
  }
  built_[k] = true;
  return out;
}

void BlockRanges::reset(const PropagatedScans& scans) {
  scans_ = &scans;
  blocks_ = (scans.beams() + kBlock - 1) / kBlock;
  lo_.resize(scans.steps() * blocks_);
  hi_.resize(scans.steps() * blocks_);
  built_.assign(scans.steps(), 0);
}

namespace {

/// Whether any of the `count` bytes from `flags` is non-zero, eight at a time.
bool any_flag(const std::uint8_t* flags, std::size_t count) {
  std::size_t b = 0;
  for (; b + 8 <= count; b += 8) {
    std::uint64_t eight;
    std::memcpy(&eight, flags + b, sizeof eight);
    if (eight != 0) return true;
  }
  for (; b < count; ++b) {
    if (flags[b]) return true;
  }
  return false;
}

}  // namespace

void BlockRanges::build(std::size_t k) const {
  // A margin far above rounding (range and |point| agree to a few ulp).
  constexpr double kMargin = 1e-6;
  const std::size_t n = scans_->beams();
  const double* range = scans_->ranges(k);
  // L_k is L_0 but in the beams a moving point lands in at t_k and in those the moving points
  // of L_0 leave (which hold them in L_0: PropagatedScans::moved(0)): a block with neither
  // has L_0's bounds, copied, not gathered again (each step's gathering over every beam was
  // a fifth of scoring, and most blocks of a scene are static structure).
  if (k > 0 && !built_[0]) build(0);
  for (std::size_t j = 0; j < blocks_; ++j) {
    const std::size_t first = j * kBlock, count = std::min(n, first + kBlock) - first;
    if (k > 0 && !any_flag(scans_->moved(0) + first, count) && !any_flag(scans_->moved(k) + first, count)) {
      lo_[k * blocks_ + j] = lo_[j];
      hi_[k * blocks_ + j] = hi_[j];
      continue;
    }
    double lo = kInf, hi = -kInf;
    // Without a branch per beam (selects instead): this loop was half of scoring.
    for (std::size_t b = j * kBlock, end = std::min(n, b + kBlock); b < end; ++b) {
      const bool occupied = scans_->occupied(k, b);
      lo = std::min(lo, occupied ? range[b] : kInf);
      hi = std::max(hi, occupied ? range[b] : -kInf);
    }
    lo_[k * blocks_ + j] = lo - kMargin;
    hi_[k * blocks_ + j] = hi + kMargin;
  }
  built_[k] = 1;
}

PoseWiseScorer::PoseWiseScorer(const ScoringConfig& config) : config_(config) {
  config_.validate();
}

void PoseWiseScorer::prepare(const ScoringContext& context) {
  Scorer::prepare(context);
  if (context.scans == nullptr) return;
  const PropagatedScans& scans = *context.scans;
  // Every pose's search radius, max_distance + the reach of L_k, is within this one's half.
  const double reach = scans.steps() > 0 ? scans.max_reach(scans.steps() - 1) : 0.0;
  near_.reset(scans, 2.0 * (config_.max_distance + reach));
  blocks_.reset(scans);
  moving_.gather(scans);
}

double PoseWiseScorer::pose_distance(std::size_t k, const Vec2& p) const {
  const PropagatedScans& scans = *context_.scans;
  const double cutoff = config_.max_distance;
  const double radius = cutoff + scans.max_reach(k);
  // scan_distance, with the beams of a pose near the robot from near_ (see NearBeams) and
  // the blocks out of reach skipped (see BlockRanges).
  const double rp = p.norm();
  return distance_over(scans, k, p, cutoff, [&](auto&& f) {
    if (rp <= radius) {
      for (std::size_t b : near_.beams(k)) f(b);
      return;
    }
    for_each_beam_near(
        scans, p, radius, [&](std::size_t block) { return blocks_.may_reach(k, block, rp, radius); },
        f);
  });
}

void PoseWiseScorer::score(const Trajectory& trajectory, TrajectoryCost& cost) const {
  if (trajectory.empty()) return;
  const auto& pts = trajectory.points;
  cost.terminal = config_.terminal_weight * (pts.back().position - context_.waypoint).norm();
  const std::size_t n = pts.size() - 1;
  if (n == 0 || context_.scans == nullptr) return;
  const PropagatedScans& scans = *context_.scans;
  const double r = config_.inflated_radius;
  double sum = 0.0;
  for (std::size_t k = 1; k <= n; ++k) {
    const std::size_t at = scans.index_at(pts[k].time);
    const double d = pose_distance(at, pts[k].position);
    cost.min_distance = std::min(cost.min_distance, d);
    const double c = obstacle_cost(d, config_);
    // Between the samples, against the moving points only: static structure is judged at
    // the samples, as the paper scores it. Checked along the steps too, the 5 cm noise of
    // `bench faults` put some wall return within r_infl of a step in the corridor, and the
    // robot timed out (seeds 0-4, with / without the static check: scan_noise 26 / 29 of 40,
    // scan_outliers 31 / 34); a step of length L past a wall its ends are d from comes no
    // nearer than sqrt(d^2 - L^2 / 4), and the projection operator guards the command.
    const RobotStep step{pts[k - 1].position, pts[k].position, pts[k - 1].time, pts[k].time};
    if (c == kInf || moving_.entered(at, step, r)) {
      cost.first_collision = static_cast<long>(k);
      cost.obstacle = kInf;
      return;
    }
    sum += c;
  }
  cost.obstacle = sum / static_cast<double>(n);
}

SocialScorer::SocialScorer(const ScoringConfig& config) : config_(config) { config_.validate(); }

void SocialScorer::prepare(const ScoringContext& context) {
  Scorer::prepare(context);
  if (context.scans != nullptr && config_.social_weight > 0.0) {
    near_.reset(*context.scans, 2.0 * config_.social_radius);
  }
}

double SocialScorer::pose_cost(const TrajectoryPoint& pose) const {
  if (context_.scans == nullptr) return 0.0;
  const PropagatedScans& scans = *context_.scans;
  const std::size_t k = scans.index_at(pose.time);
  const double r2 = config_.social_radius * config_.social_radius;
  double worst = 0.0;
  // Without near_ (social_weight = 0, pose_cost called directly): every beam, as before.
  auto visit = [&](auto&& f) {
    if (config_.social_weight > 0.0) {
      for_each_beam_near(scans, near_, k, pose.position, config_.social_radius, f);
    } else {
      for_each_beam_near(scans, pose.position, config_.social_radius, f);
    }
  };
  visit([&](std::size_t b) {
    if (!scans.occupied(k, b) || !is_moving(scans, k, b)) return;
    const Vec2& q = scans.point(k, b);
    if ((q - pose.position).squaredNorm() > r2) return;
    worst = std::max(worst, relative_velocity_cost(pose.position, pose.velocity, q,
                                                   scans.velocity(k, b)));
  });
  return worst;
}

void SocialScorer::score(const Trajectory& trajectory, TrajectoryCost& cost) const {
  const auto& pts = trajectory.points;
  if (pts.size() < 2 || config_.social_weight == 0.0) return;
  double sum = 0.0;
  for (std::size_t k = 1; k < pts.size(); ++k) sum += pose_cost(pts[k]);
  cost.social = config_.social_weight * sum / static_cast<double>(pts.size() - 1);
}

TrajectoryScorer::TrajectoryScorer(const ScoringConfig& config)
    : config_(config), pose_wise_(config), social_(config) {}

void TrajectoryScorer::prepare(const PropagatedScans& scans, const Vec2& waypoint) {
  const ScoringContext context{&scans, waypoint};
  pose_wise_.prepare(context);
  social_.prepare(context);
  prepared_ = true;
}

TrajectoryCost TrajectoryScorer::score(const Trajectory& trajectory) const {
  require_input(prepared_, "TrajectoryScorer", "prepared with the propagated scans before score()",
                "not prepared");
  TrajectoryCost cost;
  pose_wise_.score(trajectory, cost);
  if (config_.social_weight > 0.0) social_.score(trajectory, cost);
  cost.total = cost.terminal + cost.obstacle + cost.social;
  return cost;
}

std::vector<TrajectoryCost> TrajectoryScorer::score(
    const std::vector<Trajectory>& trajectories) const {
  std::vector<TrajectoryCost> out;
  score(trajectories, out);
  return out;
}

void TrajectoryScorer::score(const std::vector<Trajectory>& trajectories,
                             std::vector<TrajectoryCost>& costs) const {
  costs.clear();
  costs.reserve(trajectories.size());
  for (const Trajectory& t : trajectories) costs.push_back(score(t));
}

long TrajectoryScorer::best(const std::vector<TrajectoryCost>& costs) {
  long best = -1;
  for (std::size_t i = 0; i < costs.size(); ++i) {
    if (!std::isfinite(costs[i].total)) continue;
    if (best < 0 || costs[i].total < costs[static_cast<std::size_t>(best)].total) {
      best = static_cast<long>(i);
    }
  }
  return best;
}

}  // namespace dynamic_gap
