// Per-surface motion estimation (see surface_tracking.hpp).
#include "dynamic_gap/surface_tracking.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include <Eigen/Cholesky>
#include <Eigen/LU>  // Matrix2d::inverse

#include "dynamic_gap/errors.hpp"
#include "dynamic_gap/scan_surfaces.hpp"

namespace dynamic_gap {

void SurfaceTrackingConfig::validate() const {
  const auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  require_config(std::isfinite(surface_jump) && surface_jump >= 0.0, "perception.surfaces.surface_jump",
                 "finite and >= 0", surface_jump);
  require_config(min_beams >= 2, "perception.surfaces.min_beams", ">= 2", min_beams);
  require_config(positive(gate), "perception.surfaces.gate", "finite and > 0", gate);
  require_config(std::isfinite(process_noise) && process_noise >= 0.0,
                 "perception.surfaces.process_noise", "finite and >= 0", process_noise);
  require_config(positive(range_noise), "perception.surfaces.range_noise", "finite and > 0", range_noise);
  require_config(max_independent_beams >= 1, "perception.surfaces.max_independent_beams", ">= 1",
                 max_independent_beams);
  require_config(positive(initial_velocity_std), "perception.surfaces.initial_velocity_std",
                 "finite and > 0", initial_velocity_std);
  require_config(std::isfinite(min_speed) && min_speed >= 0.0, "perception.surfaces.min_speed",
                 "finite and >= 0", min_speed);
  require_config(std::isfinite(significance) && significance >= 0.0, "perception.surfaces.significance",
                 "finite and >= 0", significance);
  require_config(pose_jump_distance > 0.0, "perception.surfaces.pose_jump_distance", "> 0",
                 pose_jump_distance);
  require_config(pose_jump_angle > 0.0, "perception.surfaces.pose_jump_angle", "> 0", pose_jump_angle);
}

Displacement surface_step(const EgoMotion& before, const EgoMotion& after, double dt,
                          const SurfaceTrackingConfig& config) {
  const Displacement twist = integrate_twist(0.5 * (before.linear_velocity + after.linear_velocity),
                                             0.5 * (before.angular_velocity + after.angular_velocity), dt);
  if (!before.pose || !after.pose) return twist;
  const Displacement pose = displacement_between(*before.pose, *after.pose);
  const bool jumped = !((pose.translation - twist.translation).norm() <= config.pose_jump_distance &&
                        std::abs(wrap_angle(pose.rotation - twist.rotation)) <= config.pose_jump_angle);
  return jumped ? twist : pose;
}

namespace {

/// Scans a surface is tracked before it is taken as static reference for the odometry
/// correction (0.2 s at 25 Hz, 0.5 s at 10 Hz): a person who just stepped into view has a
/// filter still at its static prior.
constexpr int kSettled = 5;
/// Surfaces at least this long end to end (m) can be static reference: a wall or a shelf, not a
/// person (0.6 m at most) walking near the robot.
constexpr double kReferenceExtent = 1.0;
/// A direction carries motion information only with at least this share of a surface's
/// largest (see observed_only): a person seen over +-60 degrees has 0.4, a flat wall with 1 cm
/// noise on returns 2.5 cm apart about 0.003, normals spread over +-8 degrees 0.02.
constexpr double kObserved = 0.02;
/// sigma of the odometry's error over one step between scans (m, rad): wheel odometry drifts
/// by about 1 % of the distance (a cm at 1 m/s over 0.1 s... less at 25 Hz), its yaw by less
/// than 0.3 degrees a step with a gyro.
constexpr double kOdometryStd = 0.01;
constexpr double kOdometryYawStd = 0.005;

/// atan2 to about 1e-5 rad (Abramowitz & Stegun 4.4.49 on [0, 1], folded into the four
/// quadrants): it only picks the beams a predicted segment may cross, which are then tested
/// exactly, and std::atan2 for every return of the previous scan was most of this stage's time.
double fast_atan2(double y, double x) {
  const double ax = std::abs(x), ay = std::abs(y);
  const double hi = std::max(ax, ay);
  if (hi == 0.0) return 0.0;
  const double a = std::min(ax, ay) / hi;
  const double s = a * a;
  double r = a * (0.9998660 + s * (-0.3302995 + s * (0.1801410 + s * (-0.0851330 + s * 0.0208351))));
  if (ay > ax) r = 0.5 * kPi - r;
  if (x < 0.0) r = kPi - r;
  return y < 0.0 ? -r : r;
}

/// The beam after b on a scan of n beams, wrapping (a run of a full circle crosses its end):
/// the runs are walked so, not as (first + k) % n, whose integer division per return was a
/// fifth of measure().
std::size_t after(std::size_t b, std::size_t n) { return b + 1 == n ? 0 : b + 1; }

/// Eigenvalues of a symmetric 2x2 matrix in closed form, ascending, and the projector onto the
/// eigenvector of the larger (P = v v'), for capped and observed_only: Eigen's iterative
/// SelfAdjointEigenSolver, run for every matched surface every scan, was a sixth of measure().
struct Eigen2 {
  double small = 0.0, large = 0.0;
  Mat2 onto_large = Mat2::Zero();  ///< P = (m - small I) / (large - small); zero if equal
};

Eigen2 eigen2(const Mat2& m) {
  Eigen2 e;
  const double mean = 0.5 * (m(0, 0) + m(1, 1));
  const double half = 0.5 * (m(0, 0) - m(1, 1));
  const double root = std::sqrt(half * half + m(0, 1) * m(0, 1));
  e.small = mean - root;
  e.large = mean + root;
  if (root > 0.0) e.onto_large = (m - e.small * Mat2::Identity()) / (2.0 * root);
  return e;
}

/// Largest eigenvalue of a symmetric 2x2 matrix.
double largest_eigenvalue(const Mat2& m) {
  const double mean = 0.5 * (m(0, 0) + m(1, 1));
  const double half = 0.5 * (m(0, 0) - m(1, 1));
  return mean + std::sqrt(half * half + m(0, 1) * m(0, 1));
}

/// m with its eigenvalues capped at `cap` (symmetric 2x2): an unobservable direction (a wall
/// along itself) grows with the process noise every scan, and is never known worse than a new
/// surface's prior.
Mat2 capped(const Mat2& m, double cap) {
  if (largest_eigenvalue(m) <= cap) return m;
  const Eigen2 e = eigen2(m);
  if (e.small >= cap) return cap * Mat2::Identity();
  // small (I - P) + cap P: only the larger eigenvalue is above the cap.
  return e.small * Mat2::Identity() + (cap - e.small) * e.onto_large;
}

/// The measurements h (sum of n n'), g (sum of e n) of one surface restricted to the directions
/// its normals span: a direction with less than kObserved of the largest information is one
/// the surface does not show (a wall along itself), where the normals' noise alone made
/// information, and the estimate followed that noise (a still corridor wall at 0.2-0.4 m/s
/// along itself, sigma 0.3 m/s, in the Hospital).
void observed_only(Mat2& h, Vec2& g) {
  const Eigen2 e = eigen2(h);
  if (!(e.small < kObserved * e.large)) return;
  h = e.large * e.onto_large;
  g = e.onto_large * g;
}

}  // namespace

SurfaceTracker::SurfaceTracker(const SurfaceTrackingConfig& config)
    : config_(config), range_noise_(config.range_noise) {
  config_.validate();
}

void SurfaceTracker::reset() {
  previous_.valid = false;
  next_.valid = false;
  committed_ = false;
  next_.surfaces.clear();
  noise_.reset();
  pending_noise_ = RangeNoiseEstimate::kNone;
  measured_noise_ = 0.0;
  range_noise_ = config_.range_noise;
}

void SurfaceTracker::commit() {
  if (committed_) return;
  std::swap(previous_, next_);
  next_id_ = pending_next_id_;
  noise_.include(pending_noise_);
  committed_ = true;
}

void SurfaceTracker::segment(const PolarScan& scan) {
  const std::size_t n = scan.size();
  State& s = next_;
  s.surfaces.clear();
  // At most one surface per min_beams returns: reserved once per scan size, so that the two
  // alternating states never grow in steady state.
  s.surfaces.reserve(n / static_cast<std::size_t>(config_.min_beams) + 1);
  s.points.resize(n);
  s.surface_of.assign(n, -1);
  s.full_circle = scan.full_circle();
  for (std::size_t i = 0; i < n; ++i) s.points[i] = scan.point(i);
  if (!config_.enabled || n == 0) return;
  const ScanSurfaces surfaces(scan, config_.surface_jump, joined_);
  // Start where a surface starts, so that one crossing the scan's start stays whole.
  std::size_t start = 0;
  if (scan.full_circle()) {
    std::size_t j = 0;
    while (j < n && surfaces.joined_next(j)) ++j;
    if (j < n) start = static_cast<std::size_t>(surfaces.next(j));
  }
  // Returns within a gate of range_max are not tracked: a surface there leaves and enters the
  // sensor's range from one scan to the next (measured: walls 4.9 m behind a robot driving away
  // at 1 m/s read as 0.3 m/s toward it, with a 5 m range_max).
  const double far = scan.range_max() - config_.gate;
  std::size_t run_first = 0, run_beams = 0;
  auto close_run = [&]() {
    if (run_beams >= static_cast<std::size_t>(config_.min_beams)) {
      TrackedSurface t;
      t.first_beam = run_first;
      t.beams = run_beams;
      Vec2 sum = Vec2::Zero();
      for (std::size_t k = 0, b = run_first; k < run_beams; ++k, b = after(b, n)) {
        s.surface_of[b] = static_cast<long>(s.surfaces.size());
        sum += s.points[b];
      }
      t.centroid = sum / static_cast<double>(run_beams);
      s.surfaces.push_back(t);
    }
    run_beams = 0;
  };
  for (std::size_t k = 0, i = start; k < n; ++k, i = after(i, n)) {
    if (!returns_point(scan.kind(i)) || scan.range(i) > far) {
      close_run();
      continue;
    }
    if (run_beams > 0 && !surfaces.joined_prev(i)) close_run();
    if (run_beams == 0) run_first = i;
    ++run_beams;
  }
  close_run();
}

std::size_t SurfaceTracker::along_surface(std::size_t j, int steps) const {
  // A surface is one run of consecutive beams (segment()), so the beam `steps` along it is
  // found from j's place in the run, clamped to its ends, in O(1) (the walk beam by beam, six
  // steps per predicted segment, was a tenth of draw_prediction). Only a surface all round a
  // full circle has no ends: there the walk goes on round it.
  const State& p = previous_;
  const std::size_t m = p.points.size();
  const TrackedSurface& t = p.surfaces[static_cast<std::size_t>(p.surface_of[j])];
  const std::size_t place = j >= t.first_beam ? j - t.first_beam : j + m - t.first_beam;
  const std::size_t reach = static_cast<std::size_t>(std::abs(steps));
  std::size_t to = 0;
  if (p.full_circle && t.beams == m) {
    to = steps > 0 ? place + reach % m : place + m - reach % m;
  } else if (steps > 0) {
    to = std::min(place + reach, t.beams - 1);
  } else {
    to = place > reach ? place - reach : 0;
  }
  std::size_t at = t.first_beam + to;
  while (at >= m) at -= m;
  return at;
}

void SurfaceTracker::draw_prediction(const PolarScan& scan, const Displacement& step, double dt) {
  const std::size_t n = scan.size();
  predicted_.assign(n, Predicted{std::numeric_limits<double>::infinity(), Vec2::Zero(), -1});
  const State& p = previous_;
  const std::size_t m = p.points.size();
  moved_.resize(m);
  position_.resize(m);
  const double middle = 0.5 * static_cast<double>(n > 0 ? n - 1 : 0) * scan.angle_increment();
  const Mat2 turn = rotation(-step.rotation);
  for (std::size_t j = 0; j < m; ++j) {
    const long s = p.surface_of[j];
    if (s < 0) continue;
    // to_frame_after(step, .), with its rotation made once
    moved_[j] = turn * (p.points[j] + p.surfaces[static_cast<std::size_t>(s)].velocity * dt - step.translation);
    // Continuous beam position of the moved return in the current scan, within half a turn
    // of the scan's middle beam: just outside either edge of a partial field of view is just
    // below 0 or above n - 1 alike (a mirrored scene gives the mirrored prediction).
    const double offset =
        wrap_angle(fast_atan2(moved_[j].y(), moved_[j].x()) - scan.angle_min() - middle) + middle;
    position_[j] = offset / scan.angle_increment();
  }
  const double span = 2.0 * kPi / scan.angle_increment();  // beams all round
  const long count = static_cast<long>(n);
  for (std::size_t j = 0; j < m; ++j) {
    const long s = p.surface_of[j];
    if (s < 0) continue;
    std::size_t k = j + 1;
    if (k == m) {
      if (!p.full_circle) continue;
      k = 0;
    }
    if (p.surface_of[k] != s) continue;
    const Vec2& a = moved_[j];
    const Vec2& b = moved_[k];
    const Vec2 ab = b - a;
    if (!(ab.squaredNorm() > 0.0)) continue;
    // The normal from the returns two beyond each end (nearer ones at the surface's ends),
    // not from the segment itself: with 1 cm range noise on returns 2.5 cm apart the
    // segment's own direction is mostly noise, and it is correlated with the noise of the
    // returns the prediction is drawn from, which biased a still wall to 0.15 m/s along itself.
    const Vec2 chord = moved_[along_surface(k, 3)] - moved_[along_surface(j, -3)];
    const double length = chord.norm();
    if (!(length > 0.0)) continue;
    const Vec2 normal(-chord.y() / length, chord.x() / length);
    double lo = std::min(position_[j], position_[k]);
    double hi = std::max(position_[j], position_[k]);
    if (scan.full_circle() && hi - lo > 0.5 * span) {  // the short way round crosses the origin
      const double t = hi;
      hi = lo + span;
      lo = t;
    }
    // A ray crosses the segment only if its bearing lies between the ends': the beams from
    // lo to hi, widened by a hundredth of a beam for the approximate bearings (1e-5 rad
    // against 0.012 rad a beam at 512 beams); each is then tested exactly.
    const long first = static_cast<long>(std::ceil(lo - 0.01));
    const long last = static_cast<long>(std::floor(hi + 0.01));
    for (long q = first; q <= last; ++q) {
      long beam = q;
      if (scan.full_circle()) {
        // ((q % count) + count) % count without its two divisions per crossed beam: q lies
        // within a turn or two of [0, count).
        while (beam < 0) beam += count;
        while (beam >= count) beam -= count;
      } else if (q < 0 || q >= count) {
        continue;
      }
      const Vec2& u = scan.axis(static_cast<std::size_t>(beam));
      const double denominator = cross(u, ab);
      if (std::abs(denominator) < 1e-12) continue;
      const double along = -cross(u, a) / denominator;  // where on the segment, [0, 1]
      const double range = cross(a, ab) / denominator;
      if (along < -1e-9 || along > 1.0 + 1e-9 || !(range > 0.0)) continue;
      Predicted& z = predicted_[static_cast<std::size_t>(beam)];
      if (range < z.range) z = Predicted{range, normal, s};
    }
  }
}

void SurfaceTracker::correct_odometry(const PolarScan& scan) {
  // The rigid motion that best explains the matched returns of static surfaces (translation,
  // and rotation about the robot), robustly (least squares, then Cauchy weights): wheel slip
  // or an odometry error moves the whole predicted scan at once, and without this every wall
  // took that step as its own velocity (a 2 cm slip in a 10 Hz loop read as walls walking at
  // 0.2 m/s).
  const std::size_t n = scan.size();
  const double spread = 3.0 * std::sqrt(2.0) * range_noise_;
  correction_ = Eigen::Vector3d::Zero();
  // Only surfaces known to be static say where the world is: tracked for kSettled scans, not
  // moving, and longer than a person (kReferenceExtent); with none (an open room with one
  // person in it) the odometry stands: the person's motion would otherwise be read as the
  // robot's. A person walking near the robot is many returns; weighted down but kept, it
  // pulled the correction by a centimetre a scan, and every wall took the opposite as its
  // velocity (measured in the Hospital: most moving surfaces were walls).
  std::vector<char>& reference = reference_;
  reference.reserve(previous_.surfaces.capacity());  // as the states: no growth in steady state
  reference.assign(previous_.surfaces.size(), 0);
  // Right after start-up (or a reset) nothing is settled yet: then every surface not moving.
  int oldest = 0;
  for (const TrackedSurface& t : previous_.surfaces) oldest = std::max(oldest, t.age);
  const int settled = std::min(kSettled, oldest);
  const std::size_t m = previous_.points.size();
  for (std::size_t s = 0; s < previous_.surfaces.size(); ++s) {
    const TrackedSurface& t = previous_.surfaces[s];
    if (t.moving || t.age < settled) continue;
    // Its extent: the farthest of its returns from its first (a room seen all round ends
    // where it starts).
    const Vec2& first = previous_.points[t.first_beam];
    double extent = 0.0;
    for (std::size_t k = 1, b = after(t.first_beam, m); k < t.beams && extent < kReferenceExtent;
         ++k, b = after(b, m)) {
      extent = std::max(extent, (previous_.points[b] - first).norm());
    }
    reference[s] = extent >= kReferenceExtent;
  }
  // The odometry's own uncertainty over one step is the prior: a direction the static returns
  // do not see (along a corridor, with one long wall in view) keeps the odometry. With a
  // negligible prior the noise of the wall's normals along it made a 6 cm "correction"
  // (Factory, one 151-beam wall parallel to the motion), and the box ahead took it as 0.3 m/s.
  const double variance = 2.0 * range_noise_ * range_noise_;
  const Eigen::Vector3d prior(1.0 / (kOdometryStd * kOdometryStd), 1.0 / (kOdometryStd * kOdometryStd),
                              1.0 / (kOdometryYawStd * kOdometryYawStd));
  // The six entries of the symmetric normal matrix and the gradient, summed by hand (Eigen's
  // rank update of a 3 x 3 was a quarter of this stage's time).
  struct Sums {
    double xx = 0.0, xy = 0.0, xt = 0.0, yy = 0.0, yt = 0.0, tt = 0.0;
    Eigen::Vector3d g = Eigen::Vector3d::Zero();
    void add(const Row& row, double w) {
      const double jx = w * row.j.x(), jy = w * row.j.y(), jt = w * row.j.z();
      xx += jx * row.j.x();
      xy += jx * row.j.y();
      xt += jx * row.j.z();
      yy += jy * row.j.y();
      yt += jy * row.j.z();
      tt += jt * row.j.z();
      g += row.e * Eigen::Vector3d(jx, jy, jt);
    }
  };
  const auto solve = [&](const Sums& sums) {
    Eigen::Matrix3d h;
    h << sums.xx, sums.xy, sums.xt, sums.xy, sums.yy, sums.yt, sums.xt, sums.yt, sums.tt;
    h += variance * Eigen::Matrix3d(prior.asDiagonal());
    correction_ = h.ldlt().solve(sums.g);
  };
  // The matched reference returns once: their Jacobian row and residual, summed for the least
  // squares as they are found (a pass of its own over the rows was a fifth of this function).
  std::vector<Row>& rows = rows_;
  rows.reserve(n);
  rows.clear();
  Sums least_squares;
  for (std::size_t b = 0; b < n; ++b) {
    const Predicted& z = predicted_[b];
    if (z.surface < 0 || !(std::abs(scan.range(b) - z.range) < config_.gate)) continue;
    if (!reference[static_cast<std::size_t>(z.surface)]) continue;
    const Vec2 q = z.range * scan.axis(b);
    rows.push_back({Eigen::Vector3d(z.normal.x(), z.normal.y(), cross(q, z.normal)),
                    z.normal.dot(scan.point(b) - q)});
    least_squares.add(rows.back(), 1.0);
  }
  solve(least_squares);
  // Then Cauchy weights about that solution.
  const double inverse_spread = 1.0 / spread;
  Sums weighted;
  for (const Row& row : rows) {
    const double r = (row.e - row.j.dot(correction_)) * inverse_spread;
    weighted.add(row, 1.0 / (1.0 + r * r));
  }
  solve(weighted);
}

double SurfaceTracker::residual(const PolarScan& scan, std::size_t b) const {
  const Predicted& z = predicted_[b];
  const Vec2 q = z.range * scan.axis(b);
  const double e = z.normal.dot(scan.point(b) - q);
  return e - (z.normal.x() * correction_.x() + z.normal.y() * correction_.y() +
              cross(q, z.normal) * correction_.z());
}

void SurfaceTracker::measure(const PolarScan& scan, const Displacement& step, double dt, bool carry) {
  const std::size_t n = scan.size();
  correction_ = Eigen::Vector3d::Zero();
  if (carry) correct_odometry(scan);
  const double q = config_.process_noise * dt;
  const double prior = config_.initial_velocity_std * config_.initial_velocity_std;
  const double residual_variance = 2.0 * range_noise_ * range_noise_;  // both scans
  const Mat2 turn = rotation(-step.rotation);
  for (TrackedSurface& t : next_.surfaces) {
    // The previous surface most of this one's returns match.
    std::array<std::pair<long, std::size_t>, 8> votes{};
    std::size_t distinct = 0;
    if (carry) {
      for (std::size_t k = 0, b = t.first_beam; k < t.beams; ++k, b = after(b, n)) {
        const Predicted& z = predicted_[b];
        if (z.surface < 0 || !(std::abs(scan.range(b) - z.range) < config_.gate)) continue;
        std::size_t v = 0;
        while (v < distinct && votes[v].first != z.surface) ++v;
        if (v == distinct) {
          if (distinct == votes.size()) continue;
          votes[distinct++] = {z.surface, 0};
        }
        ++votes[v].second;
      }
    }
    std::size_t best = votes.size();
    // Most matched returns; a tie goes to the slower previous surface, then the longer (not
    // to the first in beam order, which a mirrored scene reverses).
    const auto better = [&](std::size_t a, std::size_t b) {
      if (votes[a].second != votes[b].second) return votes[a].second > votes[b].second;
      const TrackedSurface& sa = previous_.surfaces[static_cast<std::size_t>(votes[a].first)];
      const TrackedSurface& sb = previous_.surfaces[static_cast<std::size_t>(votes[b].first)];
      const double va = sa.velocity.squaredNorm(), vb = sb.velocity.squaredNorm();
      if (va != vb) return va < vb;
      return sa.beams > sb.beams;
    };
    for (std::size_t v = 0; v < distinct; ++v) {
      if (best == votes.size() || better(v, best)) best = v;
    }
    if (best == votes.size() || votes[best].second < static_cast<std::size_t>(config_.min_beams)) {
      t.id = pending_next_id_++;
      t.velocity = Vec2::Zero();
      t.covariance = prior * Mat2::Identity();
      t.age = 0;
      t.matched = 0;
    } else {
      const TrackedSurface& before = previous_.surfaces[static_cast<std::size_t>(votes[best].first)];
      const long source = votes[best].first;
      const Vec2 predicted_velocity = turn * before.velocity;
      const Mat2 predicted_covariance =
          capped(turn * before.covariance * turn.transpose() + q * Mat2::Identity(), prior);
      const Mat2 predicted_information = predicted_covariance.inverse();
      // Two passes: least squares, then the same with the returns that disagree with it
      // (a leg, a return of the wall behind within the gate) weighted down (Cauchy).
      Vec2 correction = Vec2::Zero();  // velocity beyond the prediction (m/s)
      Mat2 covariance = predicted_covariance;
      const double spread = 3.0 * std::sqrt(residual_variance);
      // The matched returns' residuals are computed once, in the first pass, and the second
      // reads them back (computing them again for the reweighting was a fifth of measure()).
      std::vector<Match>& matches = matches_;
      matches.reserve(n);  // as the states: no growth in steady state
      matches.clear();
      for (int pass = 0; pass < 2; ++pass) {
        Mat2 h = Mat2::Zero();
        Vec2 g = Vec2::Zero();
        auto add = [&](const Vec2& normal, double e, double w) {
          h += w * normal * normal.transpose();
          g += w * e * normal;
        };
        if (pass == 0) {  // least squares
          for (std::size_t k = 0, b = t.first_beam; k < t.beams; ++k, b = after(b, n)) {
            const Predicted& z = predicted_[b];
            if (z.surface != source || !(std::abs(scan.range(b) - z.range) < config_.gate)) {
              continue;
            }
            matches.push_back({z.normal, residual(scan, b)});
            add(z.normal, matches.back().e, 1.0);
          }
        } else {
          for (const Match& match : matches) {
            const double r = (match.e - match.normal.dot(correction) * dt) / spread;
            add(match.normal, match.e, 1.0 / (1.0 + r * r));
          }
        }
        const std::size_t used = matches.size();
        observed_only(h, g);
        const double independent =
            std::min(1.0, static_cast<double>(config_.max_independent_beams) / static_cast<double>(used));
        const double scale = independent / residual_variance;
        const Mat2 information = predicted_information + scale * dt * dt * h;
        covariance = information.inverse();
        correction = covariance * (scale * dt * g);
        t.matched = used;
      }
      t.id = before.id;
      t.age = before.age + 1;
      t.velocity = predicted_velocity + correction;
      t.covariance = 0.5 * (covariance + covariance.transpose());
    }
    const double speed = t.velocity.norm();
    t.moving = speed > 0.0 && speed >= config_.min_speed &&
               t.velocity.dot(t.covariance.inverse() * t.velocity) >= config_.significance;
  }
}

void SurfaceTracker::track(const PolarScan& scan, const Displacement& step, double dt, bool carry,
                           std::vector<SurfaceMotion>& motion) {
  committed_ = false;
  pending_next_id_ = next_id_;
  segment(scan);
  // The noise the filters assume: the configured floor, or what the scans show when more.
  pending_noise_ = noise_.scan_variance(scan, next_.surface_of, config_.surface_jump);
  measured_noise_ = noise_.std_with(pending_noise_);
  range_noise_ = std::max(config_.range_noise, measured_noise_);
  const bool associate = carry && previous_.valid && dt > 0.0;
  if (associate) {
    draw_prediction(scan, step, dt);
    split_merged(scan);
  }
  measure(scan, step, dt, associate);
  next_.valid = true;
  const std::size_t n = scan.size();
  motion.assign(n, SurfaceMotion{});
  for (std::size_t s = 0; s < next_.surfaces.size(); ++s) {
    const TrackedSurface& t = next_.surfaces[s];
    SurfaceMotion m;
    m.surface = static_cast<long>(s);
    m.moving = t.moving;
    m.velocity = t.velocity;
    m.velocity_std = std::sqrt(std::max(0.0, largest_eigenvalue(t.covariance)));
    for (std::size_t k = 0, b = t.first_beam; k < t.beams; ++k, b = after(b, n)) motion[b] = m;
  }
}

}  // namespace dynamic_gap
