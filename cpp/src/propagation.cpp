#include "dynamic_gap/propagation.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <numeric>

#include "dynamic_gap/assignment.hpp"
#include "dynamic_gap/errors.hpp"

namespace dynamic_gap {

void PropagationConfig::validate() const {
  require_config(std::isfinite(horizon) && horizon > 0.0, "propagation.horizon", "finite and > 0",
                 horizon);
  require_config(std::isfinite(step) && step > 0.0 && step <= horizon, "propagation.step",
                 "finite, > 0 and <= propagation.horizon", step);
  require_config(horizon / step <= 1e5, "propagation.step",
                 "at least propagation.horizon / 100000", step);
  require_config(std::isfinite(event_tolerance) && event_tolerance > 0.0,
                 "propagation.event_tolerance", "finite and > 0", event_tolerance);
}

GapPoint propagate_point(const GapPoint& point, double t) {
  GapPoint p = point;
  p.position = point.position + point.velocity * t;
  p.range = p.position.norm();
  p.bearing = bearing_of(p.position);
  return p;
}

namespace {

/// Counter-clockwise angle from a to b, in [0, 2pi).
double ccw(double a, double b) {
  const double d = wrap_angle(b - a);
  return d < 0.0 ? d + kTwoPi : d;
}

Side side_of(std::size_t id) { return id % 2 == 0 ? Side::Right : Side::Left; }

/// The flattened points of the input gaps, id = 2 g + side.
class Points {
 public:
  explicit Points(const std::vector<Gap>& gaps) : gaps_(gaps) {}
  std::size_t size() const { return 2 * gaps_.size(); }
  const GapPoint& initial(std::size_t id) const { return gaps_[id / 2].point(side_of(id)); }
  Vec2 at(std::size_t id, double t) const {
    return initial(id).position + initial(id).velocity * t;
  }
  double bearing(std::size_t id, double t) const { return bearing_of(at(id, t)); }
  /// Bearing of every point at t, by id. Extraction, the arc test and the unwrapping all
  /// read bearings at one t; computing them once per t instead of per use removed most of
  /// the atan2 calls of the stage (the same function of the same input: same values).
  std::vector<double> bearings(double t) const {
    std::vector<double> b(size());
    for (std::size_t id = 0; id < size(); ++id) b[id] = bearing(id, t);
    return b;
  }

  /// Ids sorted counter-clockwise by bearing in [-pi, pi) (b: bearings()); Left first at
  /// equal bearings.
  std::vector<std::size_t> sorted(const std::vector<double>& b) const {
    std::vector<std::size_t> order(size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) {
      if (b[x] != b[y]) return b[x] < b[y];
      if (side_of(x) != side_of(y)) return side_of(x) == Side::Left;
      return x < y;
    });
    return order;
  }

  Gap gap(const PropagatedGap& g, double t) const {
    Gap out;
    out.kind = g.right / 2 == g.left / 2 ? gaps_[g.right / 2].kind : GapKind::Swept;
    out.right() = propagate_point(initial(g.right), t);
    out.left() = propagate_point(initial(g.left), t);
    return out;
  }

 private:
  const std::vector<Gap>& gaps_;
};

bool same_ungap(const GapPoint& a, const GapPoint& b) {
  return a.ungap_id >= 0 && a.ungap_id == b.ungap_id;
}

/// Algorithm 2, read on neighbours. In the counter-clockwise order of the points, a Right
/// point followed by a Left point is an available gap, and a Left point followed by a Right
/// point, neither already in an available gap, is an unavailable one; two points of one
/// ungap bound an obstacle and pair with nothing. Both conditions are about two neighbours,
/// so they read the same in either direction and the mirrored scene (sides swapped, order
/// reversed) gives the mirrored gaps.
///
/// Deviation from Algorithm 2 as written, which starts at the first Right point and lets each
/// unassigned point look past taken points and ungap partners for the next point of the other
/// side: what it pairs then depends on where it starts and on the direction it reads. Read
/// counter-clockwise it paired, in L5 R0 L3 L1 R2 R4 with the ungap L1 R2, R2 with L5 across
/// R4 (a gap with a Right point inside it) and L1 with R4, while the same points read from
/// the mirrored scan gave the two open gaps R0 L3 and R4 L5 only; the closed-loop mirror test
/// caught the difference (see the propagation tests). Where nothing has crossed, and where
/// one gap's ends have crossed, both readings give the same gaps.
std::vector<PropagatedGap> extract(const Points& pts, const std::vector<double>& bearings,
                                   bool full_circle) {
  const std::vector<std::size_t> order = pts.sorted(bearings);
  const std::size_t n = order.size();
  std::vector<PropagatedGap> out;
  if (n < 2) return out;
  const std::size_t pairs = full_circle ? n : n - 1;  // neighbours (k, k + 1), circularly
  auto pairable = [&](std::size_t k, Side first) {
    const std::size_t a = order[k], b = order[(k + 1) % n];
    return side_of(a) == first && side_of(b) != first && !same_ungap(pts.initial(a), pts.initial(b));
  };
  std::vector<bool> in_available(n, false);
  for (std::size_t k = 0; k < pairs; ++k) {
    if (!pairable(k, Side::Right)) continue;
    in_available[k] = in_available[(k + 1) % n] = true;
    out.push_back({order[k], order[(k + 1) % n], true});
  }
  for (std::size_t k = 0; k < pairs; ++k) {
    const std::size_t next = (k + 1) % n;
    if (in_available[k] || in_available[next] || !pairable(k, Side::Left)) continue;
    out.push_back({order[next], order[k], false});
  }
  return out;
}

/// Obstacle arcs of t = 0 (from the Left point of a gap counter-clockwise to the Right point
/// that follows it), followed continuously: the unwrapped bearing of each point is carried
/// from step to step, so an arc's extent can grow past 2 pi (its ends crossed behind it) or
/// drop below 0 (its ends separated), which a bearing read modulo 2 pi cannot tell.
///
/// Deviation from Algorithm 2, for the wrap: on a full circle a Right point and the next
/// Left point are adjacent both ways round when nothing lies between them, and Algorithm 2
/// reads "first Right point, then its next Left point" as an open gap. After the two ends of
/// the only gap of a full scan cross, that is the whole circle behind the robot, inside the
/// obstacle the two points bound. An available pair whose free arc (its middle bearing) lies
/// inside an obstacle arc is therefore reported closed. The test is on bearings only, like
/// Algorithm 2 itself: a gap that moves entirely into the bearing range of an obstacle
/// arc is read closed even when it passes in front of that obstacle (conservative).
class ObstacleArcs {
 public:
  ObstacleArcs(const Points& pts, bool full_circle) : pts_(pts) {
    const std::vector<double> b0 = pts.bearings(0.0);
    const std::vector<std::size_t> order = pts.sorted(b0);
    const std::size_t n = order.size();
    const std::size_t pairs = n < 2 ? 0 : (full_circle ? n : n - 1);
    for (std::size_t k = 0; k < pairs; ++k) {
      const std::size_t l = order[k], r = order[(k + 1) % n];
      if (side_of(l) == Side::Left && side_of(r) == Side::Right) {
        arcs_.push_back({l, r, ccw(b0[l], b0[r])});
      }
    }
    theta_prev_ = b0;
    theta0_ = theta_prev_;
    unwrapped_prev_ = theta_prev_;
  }

  /// Bearing of the point at t, unwrapped from the last committed step (|change| < pi);
  /// b: the bearings at t (Points::bearings).
  double unwrapped(std::size_t id, const std::vector<double>& b) const {
    return unwrapped_prev_[id] + wrap_angle(b[id] - theta_prev_[id]);
  }

  /// Extent of every arc at the time of the bearings b (the argument of covers).
  std::vector<double> extents(const std::vector<double>& b) const {
    std::vector<double> e(arcs_.size());
    for (std::size_t i = 0; i < arcs_.size(); ++i) {
      const Arc& a = arcs_[i];
      e[i] = a.extent0 + (unwrapped(a.right, b) - theta0_[a.right]) -
             (unwrapped(a.left, b) - theta0_[a.left]);
    }
    return e;
  }

  /// True when an arc covers the bearing; b: bearings, e: extents(b), of one time.
  bool covers(double bearing, const std::vector<double>& b, const std::vector<double>& e) const {
    for (std::size_t i = 0; i < arcs_.size(); ++i) {
      if (e[i] >= kTwoPi) return true;
      if (e[i] > 0.0 && ccw(b[arcs_[i].left], bearing) < e[i]) return true;
    }
    return false;
  }

  /// Moves the unwrapping reference to time t (call once per step, in order).
  void commit(double t) {
    const std::vector<double> b = pts_.bearings(t);
    for (std::size_t id = 0; id < pts_.size(); ++id) {
      unwrapped_prev_[id] = unwrapped(id, b);
      theta_prev_[id] = b[id];
    }
  }

 private:
  struct Arc {
    std::size_t left, right;
    double extent0;
  };
  const Points& pts_;
  std::vector<Arc> arcs_;
  std::vector<double> theta0_, theta_prev_, unwrapped_prev_;
};

std::vector<PropagatedGap> extract_checked(const Points& pts, double t, bool full_circle,
                                           const ObstacleArcs& arcs) {
  const std::vector<double> b = pts.bearings(t);
  std::vector<PropagatedGap> gaps = extract(pts, b, full_circle);
  const std::vector<double> e = arcs.extents(b);  // once per time, not per gap
  for (PropagatedGap& g : gaps) {
    if (!g.available) continue;
    const double br = b[g.right], bl = b[g.left];
    if (arcs.covers(br + 0.5 * ccw(br, bl), b, e)) g.available = false;
  }
  return gaps;
}

bool same(const PropagatedGap& a, const PropagatedGap& b) {
  return a.right == b.right && a.left == b.left && a.available == b.available;
}

bool contains(const std::vector<PropagatedGap>& gaps, const PropagatedGap& g) {
  return std::any_of(gaps.begin(), gaps.end(), [&](const PropagatedGap& x) { return same(x, g); });
}

double association_cost(const Points& pts, const PropagatedGap& prev, double t_prev,
                        const PropagatedGap& cur, double t_cur) {
  return (pts.at(prev.left, t_prev) - pts.at(cur.left, t_cur)).squaredNorm() +
         (pts.at(prev.right, t_prev) - pts.at(cur.right, t_cur)).squaredNorm();
}

struct TubeState {
  PropagatedGap gap;
  bool ghost = false;  // its gap was left unassigned: carried as a closed gap of its points
  long row = -1;       // its row in the next association
  bool done = false;   // truncated at its first change
};

}  // namespace

std::vector<PropagatedGap> extract_propagated_gaps(const std::vector<Gap>& gaps, double t,
                                                   bool full_circle) {
  require_input(std::isfinite(t), "t", "finite", t);
  const Points pts(gaps);
  return extract(pts, pts.bearings(t), full_circle);
}

std::vector<GapTube> propagate_gaps(const std::vector<Gap>& gaps, bool full_circle,
                                    const PropagationConfig& config) {
  config.validate();
  for (std::size_t g = 0; g < gaps.size(); ++g) {
    for (Side s : kSides) {
      const GapPoint& p = gaps[g].point(s);
      require_input(p.position.allFinite(), "gap point position", "finite", p.position.transpose());
      require_input(p.velocity.allFinite(), "gap point velocity", "finite", p.velocity.transpose());
    }
  }
  const Points pts(gaps);
  const std::size_t n = gaps.size();
  std::vector<GapTube> tubes(n);
  std::vector<TubeState> state(n);
  std::vector<PropagatedGap> prev(n);  // G_{k-1}; at t = 0 the manipulated gaps themselves
  for (std::size_t g = 0; g < n; ++g) {
    tubes[g].source = g;
    tubes[g].segments.push_back({gaps[g], 0.0, 0.0, true});
    prev[g] = {2 * g, 2 * g + 1, true};
    state[g].gap = prev[g];
    state[g].row = static_cast<long>(g);
  }
  if (n == 0) return tubes;

  ObstacleArcs arcs(pts, full_circle);
  const auto steps = static_cast<std::size_t>(std::ceil(config.horizon / config.step - 1e-9));
  double t_prev = 0.0;
  for (std::size_t k = 1; k <= steps; ++k) {
    const double t = std::min(static_cast<double>(k) * config.step, config.horizon);
    // Extractions of this step by time: the bisections of tubes that change in the same step
    // start from the same interval and share their first midpoints (and all of them end at
    // t), so each time is extracted once. Valid until arcs.commit below.
    std::deque<std::pair<double, std::vector<PropagatedGap>>> extracted;
    auto extracted_at = [&](double tm) -> const std::vector<PropagatedGap>& {
      for (const auto& [time, gaps_at] : extracted) {
        if (time == tm) return gaps_at;
      }
      extracted.emplace_back(tm, extract_checked(pts, tm, full_circle, arcs));
      return extracted.back().second;
    };
    const std::vector<PropagatedGap> cur = extracted_at(t);

    // Rows: every gap of the previous step, plus the closed stand-ins of tubes whose gap
    // was left unassigned.
    std::vector<PropagatedGap> rows = prev;
    for (TubeState& s : state) {
      if (!s.done && s.ghost) {
        s.row = static_cast<long>(rows.size());
        rows.push_back(s.gap);
      }
    }
    std::vector<long> row_to_col(rows.size(), -1);
    if (!cur.empty()) {
      Eigen::MatrixXd cost(rows.size(), cur.size());
      for (std::size_t i = 0; i < rows.size(); ++i) {
        for (std::size_t j = 0; j < cur.size(); ++j) {
          cost(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) =
              association_cost(pts, rows[i], t_prev, cur[j], t);
        }
      }
      row_to_col = solve_assignment(cost).row_to_col;
    }

    for (std::size_t g = 0; g < n; ++g) {
      TubeState& s = state[g];
      if (s.done) continue;
      const long col = row_to_col[static_cast<std::size_t>(s.row)];
      const bool ghost = col < 0;
      const PropagatedGap next =
          ghost ? PropagatedGap{s.gap.right, s.gap.left, false} : cur[static_cast<std::size_t>(col)];
      if (!same(next, s.gap)) {
        // The state changed within (t_prev, t]: bisect for the first time it holds. Before the
        // change the old gap is extracted (or, for a stand-in, the new one is not yet).
        const bool was_ghost = s.ghost;
        const PropagatedGap old = s.gap;
        auto old_holds = [&](double tm) {
          const std::vector<PropagatedGap>& g_tm = extracted_at(tm);
          return was_ghost ? !contains(g_tm, next) : contains(g_tm, old);
        };
        double lo = t_prev, hi = t;
        if (!old_holds(hi)) {
          while (hi - lo > config.event_tolerance) {
            const double mid = 0.5 * (lo + hi);
            (old_holds(mid) ? lo : hi) = mid;
          }
        }
        TubeSegment& last = tubes[g].segments.back();
        last.lifespan = hi - last.start;
        if (config.truncate_at_first_change) {
          tubes[g].truncated = true;
          s.done = true;
          continue;
        }
        tubes[g].segments.push_back({pts.gap(next, hi), hi, 0.0, next.available});
      }
      s.gap = next;
      s.ghost = ghost;
      s.row = col;
    }
    prev = cur;
    arcs.commit(t);
    t_prev = t;
  }
  for (std::size_t g = 0; g < n; ++g) {
    if (state[g].done) continue;
    TubeSegment& last = tubes[g].segments.back();
    last.lifespan = config.horizon - last.start;
  }
  return tubes;
}

}  // namespace dynamic_gap

namespace dynamic_gap {
void propagate_gaps(const std::vector<Gap>& gaps, bool full_circle, const PropagationConfig& config,
                    PropagationWorkspace& workspace, std::vector<GapTube>& tubes) {
  (void)workspace;
  tubes = propagate_gaps(gaps, full_circle, config);
}
}  // namespace dynamic_gap
