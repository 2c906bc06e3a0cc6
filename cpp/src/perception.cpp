#include "dynamic_gap/perception.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "dynamic_gap/errors.hpp"

namespace dynamic_gap {

void PerceptionConfig::validate() const {
  scan.validate();
  detection.validate();
  ungap.validate();
  association.validate();
  estimation.validate();
  ego_acceleration.validate();
  surfaces.validate();
  require_config(std::isfinite(max_scan_interval) && max_scan_interval > 0.0,
                 "perception.max_scan_interval", "finite and > 0", max_scan_interval);
}

GapPerception::GapPerception(const PerceptionConfig& config)
    : config_(config), acceleration_(config.ego_acceleration), surfaces_(config.surfaces),
      range_noise_(config.estimation.range_noise) {
  config_.validate();
}

void GapPerception::reset() {
  tracks_.clear();
  has_previous_ = false;
  acceleration_.reset();
  surfaces_.reset();
  range_noise_ = config_.estimation.range_noise;
}

PerceptionOutput GapPerception::update(const PerceptionInput& in) {
  PerceptionOutput out;
  update(in.scan, in.ego, in.time, out);
  return out;
}

namespace {
/// `out` as a default PerceptionOutput, keeping its buffers' capacity (and its scan's).
void clear_output(PerceptionOutput& out) {
  out.status = Status::Ok;
  out.reason.clear();
  out.raw_gaps.clear();
  out.gaps.clear();
  out.ungaps.clear();
  out.ego_acceleration = Vec2::Zero();
  out.tracks_reset = false;
  out.full_circle = false;
  out.surface_motion.clear();
  out.surfaces.clear();
}
}  // namespace

void GapPerception::update(const LaserScan& scan, const EgoMotion& ego, double time, PerceptionOutput& out) {
  clear_output(out);
  auto fail = [&](Status s, const std::string& why) {
    clear_output(out);
    out.scan.reset();
    out.status = s;
    out.reason = why;
  };
  if (!std::isfinite(time)) return fail(Status::InvalidTime, detail::describe("time", "finite", time));
  const double dt = time - previous_time_;
  if (has_previous_ && !(dt > 0.0)) {
    std::ostringstream os;
    os << "time must increase between scans (got " << time << " after " << previous_time_
       << ", dt = " << dt << " s)";
    return fail(Status::InvalidTime, os.str());
  }
  try {
    ego.validate();
  } catch (const InvalidInput& e) {
    return fail(Status::InvalidEgoMotion, e.what());
  }
  try {
    if (out.scan) {
      out.scan->assign(scan, config_.scan);
    } else {
      out.scan.emplace(scan, config_.scan);
    }
  } catch (const InvalidInput& e) {
    return fail(Status::InvalidScan, e.what());
  }
  // Every derived quantity is computed on copies of the state, committed only at the end:
  // a finite but extreme input (a dt of 1e-300 s, a twist of 1e300 m/s) can still overflow
  // downstream (the fuzz tests found both), and a stage refusing it must leave the tracks
  // and the acceleration estimate as they were, not half-updated or infinite for good.
  try {
    commit(ego, time, dt, out);
  } catch (const InvalidInput& e) {
    std::ostringstream os;
    os << "ego motion over dt = " << dt << " s gives non-finite values: " << e.what();
    return fail(Status::InvalidEgoMotion, os.str());
  }
}

void GapPerception::commit(const EgoMotion& ego, double time, double dt, PerceptionOutput& out) {
  const PolarScan& scan = *out.scan;
  EgoAccelerationEstimator acceleration = acceleration_;
  Scratch& w = scratch_;
  std::vector<Track>& tracks = w.tracks;
  tracks = tracks_;
  long next_id = next_id_;
  out.full_circle = scan.full_circle();
  detect_gaps(scan, config_.detection, out.raw_gaps);
  simplify_gaps(scan, out.raw_gaps, config_.detection, out.gaps);

  // Tracks survive only across a short enough interval.
  const bool carry = has_previous_ && dt <= config_.max_scan_interval;
  if (has_previous_ && !carry) {
    std::ostringstream os;
    os << "tracks reset: " << dt << " s since the previous scan exceeds "
       << "perception.max_scan_interval = " << config_.max_scan_interval << " s";
    out.reason = os.str();
    out.tracks_reset = true;
    acceleration.reset();
  }
  // The estimator is fed every scan, so it is ready if an external source stops.
  const Vec2 derived = carry ? acceleration.update(dt, ego.linear_velocity, ego.angular_velocity)
                             : acceleration.start(ego.linear_velocity, ego.angular_velocity);
  const Vec2 acc = ego.linear_acceleration ? *ego.linear_acceleration : derived;
  require_input(acc.allFinite(), "ego acceleration", "finite", acc.transpose());
  out.ego_acceleration = acc;

  // One measurement per distinct return. Two gaps can end on the same beam (a swept gap
  // ending on the return that starts a radial gap): that is one physical point, so it gets
  // one filter. With one filter per gap point the two identical measurements tied in the
  // assignment, which then gave the point's previous track to whichever came first in the
  // gap list and started the other at rest; the list order is not mirror-symmetric, so a
  // scene and its mirror image tracked the same point as moving in one and static in the
  // other (test_perception_mirror_replay.py).
  std::vector<Vec2>& current = w.current;
  std::vector<std::size_t>& measurement_of = w.measurement_of;  // per gap point, in gap order (right, left)
  current.clear();
  measurement_of.clear();
  w.measurement_at_beam.assign(scan.size(), -1);
  for (const Gap& g : out.gaps) {
    for (Side s : kSides) {
      long& m = w.measurement_at_beam[g.point(s).beam];
      if (m < 0) {
        m = static_cast<long>(current.size());
        current.push_back(g.point(s).position);
      }
      measurement_of.push_back(static_cast<std::size_t>(m));
    }
  }
  PointAssociation& assoc = w.association;
  // Held inputs over the step: midpoint of the previous and current twist.
  const Vec2 v_mid = 0.5 * (previous_ego_.linear_velocity + ego.linear_velocity);
  const double w_mid = 0.5 * (previous_ego_.angular_velocity + ego.angular_velocity);
  const Displacement step = carry ? surface_step(previous_ego_, ego, dt, config_.surfaces) : Displacement{};
  surfaces_.track(scan, step, dt, carry, out.surface_motion);
  // The gap points' range noise: the configured floor, or what the scans show when more (one
  // estimate, the surface tracker's, for both kinds of filter; the larger of the two, not
  // their sum, since both describe the same sensor).
  const double range_noise =
      std::max(config_.estimation.range_noise, surfaces_.measured_range_noise());
  if (carry) {
    w.previous.clear();
    for (const Track& t : tracks) w.previous.push_back(t.filter.position());
    AssociationConfig gated = config_.association;
    gated.max_distance = gate_distance(config_.association, dt);
    compensate_ego_motion(w.previous, v_mid, w_mid, dt, w.compensated);
    associate_points(w.compensated, current, gated, w.association_workspace, assoc);
    for (Track& t : tracks) t.filter.predict(dt, w_mid, acc);
  } else {
    assoc.previous_of_current.assign(current.size(), -1);
  }

  std::vector<Track>& next = w.next;
  next.clear();
  for (std::size_t j = 0; j < current.size(); ++j) {
    const long i = assoc.previous_of_current[j];
    if (i >= 0) {
      Track t = tracks[static_cast<std::size_t>(i)];
      t.filter.update(current[j], range_noise);
      next.push_back(t);
    } else {
      next.push_back({next_id++, GapPointFilter(current[j], ego.linear_velocity, config_.estimation)});
    }
  }

  std::size_t k = 0;
  for (Gap& g : out.gaps) {
    for (Side s : kSides) {
      GapPoint& p = g.point(s);
      const Track& t = next[measurement_of[k++]];
      p.track_id = t.id;
      p.relative_velocity = t.filter.relative_velocity();
      p.velocity = t.filter.world_velocity(ego.linear_velocity);
      const Vec4 sd = t.filter.covariance().diagonal().cwiseSqrt();
      p.position_std = sd.head<2>();
      p.velocity_std = sd.tail<2>();
      const SurfaceMotion& surface = out.surface_motion[p.beam];
      if (surface.moving && surface.velocity_std < p.velocity_std.maxCoeff()) {
        p.velocity = surface.velocity;
        p.relative_velocity = surface.velocity - ego.linear_velocity;
        p.velocity_std = Vec2::Constant(surface.velocity_std);
      }
      require_input(p.velocity.allFinite() && sd.allFinite(), "gap point estimate", "finite",
                    p.velocity.transpose());
    }
  }
  detect_ungaps(out.gaps, out.full_circle, config_.ungap, out.ungaps);
  for (std::size_t u = 0; u < out.ungaps.size(); ++u) {
    for (Side s : kSides) {
      const GapPointRef& ref = out.ungaps[u].point(s);
      out.gaps[ref.gap].point(ref.side).ungap_id = static_cast<long>(u);
    }
  }

  out.surfaces.reserve(scan.size() / static_cast<std::size_t>(config_.surfaces.min_beams) + 1);
  out.surfaces = surfaces_.surfaces();
  acceleration_ = acceleration;
  surfaces_.commit();
  tracks_.swap(next);  // the successors become the tracks; the old buffer is reused next scan
  next_id_ = next_id;
  range_noise_ = range_noise;
  has_previous_ = true;
  previous_time_ = time;
  previous_ego_ = ego;
}

}  // namespace dynamic_gap
