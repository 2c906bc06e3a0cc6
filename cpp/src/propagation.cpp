#include "dynamic_gap/propagation.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <numeric>

#include "dynamic_gap/accurate_atan2.hpp"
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

using propagation_detail::Extraction;
using propagation_detail::ObstacleArc;
using propagation_detail::StaticCover;
using propagation_detail::TubeState;

/// Counter-clockwise angle from a to b, in [0, 2pi).
double ccw(double a, double b) {
  const double d = wrap_angle(b - a);
  return d < 0.0 ? d + kTwoPi : d;
}

Side side_of(std::size_t id) { return id % 2 == 0 ? Side::Right : Side::Left; }

bool same_bits(const Vec2& a, const Vec2& b) {
  return std::memcmp(a.data(), b.data(), sizeof(double) * 2) == 0;
}

/// The flattened points of the input gaps, id = 2 g + side.
class Points {
 public:
  explicit Points(const std::vector<Gap>& gaps) : gaps_(gaps) {}
  std::size_t size() const { return 2 * gaps_.size(); }
  const GapPoint& initial(std::size_t id) const { return gaps_[id / 2].point(side_of(id)); }
  Vec2 at(std::size_t id, double t) const {
    return initial(id).position + initial(id).velocity * t;
  }

  /// Position and bearing of every point at t, by id. Extraction, the arc test and the
  /// unwrapping all read bearings at one t, so they are computed once per t; and atan2, most
  /// of the stage's time, runs only for a point whose position differs bit for bit from
  /// that of its last call (w.atan2_input, kept across calls). The same function of the same
  /// input: the same values as before.
  void evaluate(double t, PropagationWorkspace& w, std::vector<Vec2>& position,
                std::vector<double>& bearing) const {
    position.resize(size());
    bearing.resize(size());
    for (std::size_t id = 0; id < size(); ++id) evaluate(id, t, w, position, bearing);
  }
  /// The same for the moving points only: a point without velocity is at p + 0 t, one
  /// position bit for bit at every t >= 0, so the buffers keep its entries of t = 0.
  void evaluate_moving(double t, PropagationWorkspace& w, std::vector<Vec2>& position,
                       std::vector<double>& bearing) const {
    for (std::size_t id : w.moving) evaluate(id, t, w, position, bearing);
  }

  void evaluate(std::size_t id, double t, PropagationWorkspace& w, std::vector<Vec2>& position,
                std::vector<double>& bearing) const {
    position[id] = at(id, t);
    if (!same_bits(position[id], w.atan2_input[id])) {
      w.atan2_input[id] = position[id];
      // Within 1e-15 rad of std::atan2 at a third of its cost; every bearing this stage
      // compares (t = 0 included) comes from it.
      w.atan2_output[id] = accurate_atan2(position[id].y(), position[id].x());
    }
    bearing[id] = w.atan2_output[id];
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

/// Sorts `order` (a permutation of the ids) counter-clockwise by bearing in [-pi, pi)
/// (b: by id), Left first at equal bearings, then by id. That is a total order, so every
/// sort gives the same permutation; insertion sort from the order of the previous time, from
/// which it differs by a few neighbour swaps when at all, takes one comparison per point.
/// Returns whether the order changed.
bool sort_by_bearing(const std::vector<double>& b, std::vector<std::size_t>& order) {
  auto before = [&](std::size_t x, std::size_t y) {
    if (b[x] != b[y]) return b[x] < b[y];
    if (side_of(x) != side_of(y)) return side_of(x) == Side::Left;
    return x < y;
  };
  bool changed = false;
  for (std::size_t i = 1; i < order.size(); ++i) {
    const std::size_t id = order[i];
    std::size_t k = i;
    for (; k > 0 && before(id, order[k - 1]); --k) order[k] = order[k - 1];
    order[k] = id;
    changed = changed || k != i;
  }
  return changed;
}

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
void extract(const Points& pts, const std::vector<std::size_t>& order, bool full_circle,
             std::vector<char>& in_available, std::vector<PropagatedGap>& out) {
  const std::size_t n = order.size();
  out.clear();
  if (n < 2) return;
  const std::size_t pairs = full_circle ? n : n - 1;  // neighbours (k, k + 1), circularly
  auto pairable = [&](std::size_t k, Side first) {
    const std::size_t a = order[k], b = order[(k + 1) % n];
    return side_of(a) == first && side_of(b) != first &&
           !same_ungap(pts.initial(a), pts.initial(b));
  };
  in_available.assign(n, 0);
  for (std::size_t k = 0; k < pairs; ++k) {
    if (!pairable(k, Side::Right)) continue;
    in_available[k] = in_available[(k + 1) % n] = 1;
    out.push_back({order[k], order[(k + 1) % n], true});
  }
  for (std::size_t k = 0; k < pairs; ++k) {
    const std::size_t next = (k + 1) % n;
    if (in_available[k] || in_available[next] || !pairable(k, Side::Left)) continue;
    out.push_back({order[next], order[k], false});
  }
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
///
/// Its state lives in the workspace (arcs, theta0, theta_prev, unwrapped_prev, extents).
class ObstacleArcs {
 public:
  /// w.bearing and w.order: the bearings at t = 0 and their sorted order.
  ObstacleArcs(PropagationWorkspace& w, bool full_circle) : w_(w) {
    const std::vector<double>& b0 = w.bearing;
    const std::vector<std::size_t>& order = w.order;
    const std::size_t n = order.size();
    const std::size_t pairs = n < 2 ? 0 : (full_circle ? n : n - 1);
    w.arcs.clear();
    for (std::size_t k = 0; k < pairs; ++k) {
      const std::size_t l = order[k], r = order[(k + 1) % n];
      if (side_of(l) == Side::Left && side_of(r) == Side::Right) {
        w.arcs.push_back({l, r, ccw(b0[l], b0[r])});
      }
    }
    w.theta_prev.assign(b0.begin(), b0.end());
    w.theta0.assign(b0.begin(), b0.end());
    w.unwrapped_prev.assign(b0.begin(), b0.end());
    // A static point's bearing never changes, so its unwrapped bearing stays its bearing of
    // t = 0 (+ wrap_angle(0) = +0 each step) and a static arc keeps extent0: only the moving
    // arcs are updated, and a static gap's test against the static arcs is made once.
    w.moving_arcs.clear();
    w.static_arcs.clear();
    for (std::size_t i = 0; i < w.arcs.size(); ++i) {
      const bool moves = w.moves[w.arcs[i].left] || w.moves[w.arcs[i].right];
      (moves ? w.moving_arcs : w.static_arcs).push_back(i);
    }
    w.extents.resize(w.arcs.size());
    for (std::size_t i = 0; i < w.arcs.size(); ++i) update_extent(i, b0);
    w.static_cover.assign(w.theta0.size(), StaticCover{});
  }

  void update_extent(std::size_t i, const std::vector<double>& b) {
    const ObstacleArc& a = w_.arcs[i];
    w_.extents[i] = a.extent0 + (unwrapped(a.right, b) - w_.theta0[a.right]) -
                    (unwrapped(a.left, b) - w_.theta0[a.left]);
  }

  /// True when one of the arcs `which` covers the bearing.
  bool covers(double bearing, const std::vector<double>& b,
              const std::vector<std::size_t>& which) const {
    const std::vector<double>& e = w_.extents;
    for (std::size_t i : which) {
      if (e[i] >= kTwoPi) return true;
      if (e[i] > 0.0 && ccw(b[w_.arcs[i].left], bearing) < e[i]) return true;
    }
    return false;
  }

  /// Bearing of the point at t, unwrapped from the last committed step (|change| < pi);
  /// b: the bearings at t (Points::evaluate).
  double unwrapped(std::size_t id, const std::vector<double>& b) const {
    return w_.unwrapped_prev[id] + wrap_angle(b[id] - w_.theta_prev[id]);
  }

  /// Extent of every arc at the time of the bearings b, for covers.
  void update_extents(const std::vector<double>& b) {
    for (std::size_t i : w_.moving_arcs) update_extent(i, b);
  }

  /// True when the middle bearing of the available gap g lies inside an arc; b: the
  /// bearings of update_extents' time.
  bool covers(const PropagatedGap& g, const std::vector<double>& b) const {
    const double br = b[g.right], bl = b[g.left];
    const double middle = br + 0.5 * ccw(br, bl);
    if (w_.moves[g.right] || w_.moves[g.left]) {
      return covers(middle, b, w_.static_arcs) || covers(middle, b, w_.moving_arcs);
    }
    StaticCover& c = w_.static_cover[g.right];
    if (!c.known || c.left != g.left) c = {g.left, true, covers(middle, b, w_.static_arcs)};
    return c.covered || covers(middle, b, w_.moving_arcs);
  }

  /// Moves the unwrapping reference to the time of the bearings b (call once per step, in
  /// order); a static point's would stay as it is.
  void commit(const std::vector<double>& b) {
    for (std::size_t id : w_.moving) {
      w_.unwrapped_prev[id] = unwrapped(id, b);
      w_.theta_prev[id] = b[id];
    }
  }

 private:
  PropagationWorkspace& w_;
};

/// The gaps at t (Algorithm 2 with the arc test) into `out`; the positions and bearings at
/// t are left in `position` and `bearing`.
void extract_checked(const Points& pts, double t, bool full_circle, ObstacleArcs& arcs,
                     PropagationWorkspace& w, std::vector<Vec2>& position,
                     std::vector<double>& bearing, std::vector<PropagatedGap>& out) {
  pts.evaluate_moving(t, w, position, bearing);
  if (sort_by_bearing(bearing, w.order)) w.order_changed = true;
  if (w.order_changed) {  // Algorithm 2 reads the order only
    extract(pts, w.order, full_circle, w.in_available, w.raw);
    w.order_changed = false;
  }
  out.assign(w.raw.begin(), w.raw.end());
  arcs.update_extents(bearing);  // once per time, not per gap
  for (PropagatedGap& g : out) {
    if (g.available && arcs.covers(g, bearing)) g.available = false;
  }
}

bool same(const PropagatedGap& a, const PropagatedGap& b) {
  return a.right == b.right && a.left == b.left && a.available == b.available;
}

bool contains(const std::vector<PropagatedGap>& gaps, const PropagatedGap& g) {
  return std::any_of(gaps.begin(), gaps.end(), [&](const PropagatedGap& x) { return same(x, g); });
}

bool same(const std::vector<PropagatedGap>& a, const std::vector<PropagatedGap>& b) {
  auto same_gap = [](const PropagatedGap& x, const PropagatedGap& y) { return same(x, y); };
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), same_gap);
}

/// d_ij = ||p_l,i - p_l,j||^2 + ||p_r,i - p_r,j||^2 of a row (positions at t_prev) and a
/// column (positions at t).
double association_cost(const PropagationWorkspace& w, const PropagatedGap& row,
                        const PropagatedGap& col) {
  return (w.position_prev[row.left] - w.position_step[col.left]).squaredNorm() +
         (w.position_prev[row.right] - w.position_step[col.right]).squaredNorm();
}

/// True when the assignment of the step certainly matches every gap to itself, without
/// solving it: the gaps are those of the previous step, in the same order (rows w.rows =
/// those gaps, then any stand-ins; columns w.cur), and every gap's own cost d_jj is below
/// the cost of each earlier other gap and not above that of any later one, in its row when
/// the matrix is square, in its column when stand-ins make it tall. solve_assignment adds
/// the rows (of the transpose when tall) in order, and with all potentials still 0 gives
/// each the first column of least cost in its first scan: gap j to gap j, stand-ins
/// unmatched, as it would return. A static gap (both points without velocity) has d_jj = 0
/// and costs to the other static gaps that do not change within a call (static_pairs_
/// distinct, checked once per list), so a step of a mostly static scene costs O(gaps x
/// moving gaps), not a matrix and a solve.
bool identity_assignment(PropagationWorkspace& w) {
  const std::vector<PropagatedGap>& gaps = w.cur;
  const std::size_t n = gaps.size(), rows = w.rows.size();
  auto is_static = [&](const PropagatedGap& g) { return !w.moves[g.left] && !w.moves[g.right]; };
  if (!w.costs_finite) return false;  // the solver names a non-finite cost: let it
  if (!w.static_pairs_known) {
    w.moving_gaps.clear();
    for (std::size_t i = 0; i < n; ++i) {
      if (!is_static(gaps[i])) w.moving_gaps.push_back(i);
    }
    w.static_pairs_distinct = true;
    for (std::size_t i = 0; i < n && w.static_pairs_distinct; ++i) {
      if (!is_static(gaps[i])) continue;
      for (std::size_t j = 0; j < i; ++j) {
        // d_ij = d_ji bit for bit (the same squares, summed in the same order)
        if (is_static(gaps[j]) && !(association_cost(w, gaps[i], gaps[j]) > 0.0)) {
          w.static_pairs_distinct = false;
          break;
        }
      }
    }
    w.static_pairs_known = true;
  }
  if (!w.static_pairs_distinct) return false;
  const bool tall = rows > n;
  // The others of gap j: the other columns of its row (square), or the other rows of its
  // column (tall), stand-ins included.
  auto cost_to = [&](std::size_t j, std::size_t k) {
    return tall ? association_cost(w, w.rows[k], gaps[j]) : association_cost(w, gaps[j], gaps[k]);
  };
  for (std::size_t j = 0; j < n; ++j) {
    const double own = association_cost(w, gaps[j], gaps[j]);  // 0 when static
    if (is_static(gaps[j])) {  // only the earlier moving gaps: later costs are >= 0
      for (std::size_t k : w.moving_gaps) {
        if (k >= j) break;
        if (!(own < cost_to(j, k))) return false;
      }
      continue;
    }
    for (std::size_t k = 0; k < (tall ? rows : n); ++k) {
      if (k == j) continue;
      const double d = cost_to(j, k);
      if (k < j ? !(own < d) : !(own <= d)) return false;
    }
  }
  return true;
}

/// n tubes, each with no segment, buffers kept: tubes beyond n are parked in `spare`, and
/// new ones taken from it, so that a call with fewer gaps does not cost the next one its
/// segment buffers.
void reset_tubes(std::size_t n, std::size_t most_segments, std::vector<GapTube>& tubes,
                 std::vector<GapTube>& spare) {
  while (tubes.size() > n) {
    spare.push_back(std::move(tubes.back()));
    tubes.pop_back();
  }
  while (tubes.size() < n) {
    if (spare.empty()) {
      tubes.emplace_back();
    } else {
      tubes.push_back(std::move(spare.back()));
      spare.pop_back();
    }
  }
  // A tube changes at most once per step: room for that once, so that a gap that changes
  // more often than any before allocates nothing.
  for (std::size_t g = 0; g < n; ++g) {
    tubes[g].segments.reserve(most_segments);
    tubes[g].segments.clear();
    tubes[g].source = g;
    tubes[g].truncated = false;
  }
}

}  // namespace

std::vector<PropagatedGap> extract_propagated_gaps(const std::vector<Gap>& gaps, double t,
                                                   bool full_circle) {
  require_input(std::isfinite(t), "t", "finite", t);
  const Points pts(gaps);
  PropagationWorkspace w;
  w.atan2_input.assign(pts.size(), Vec2::Constant(std::numeric_limits<double>::quiet_NaN()));
  w.atan2_output.assign(pts.size(), 0.0);
  pts.evaluate(t, w, w.position, w.bearing);
  w.order.resize(pts.size());
  std::iota(w.order.begin(), w.order.end(), std::size_t{0});
  sort_by_bearing(w.bearing, w.order);
  std::vector<PropagatedGap> out;
  extract(pts, w.order, full_circle, w.in_available, out);
  return out;
}

std::vector<GapTube> propagate_gaps(const std::vector<Gap>& gaps, bool full_circle,
                                    const PropagationConfig& config) {
  PropagationWorkspace workspace;
  std::vector<GapTube> tubes;
  propagate_gaps(gaps, full_circle, config, workspace, tubes);
  return tubes;
}

void propagate_gaps(const std::vector<Gap>& gaps, bool full_circle, const PropagationConfig& config,
                    PropagationWorkspace& w, std::vector<GapTube>& tubes) {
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
  // A tube changes at most once per step.
  reset_tubes(n, static_cast<std::size_t>(std::ceil(config.horizon / config.step)) + 2, tubes, w.spare_tubes);
  w.state.assign(n, TubeState{});
  w.prev.resize(n);  // G_{k-1}; at t = 0 the manipulated gaps themselves
  for (std::size_t g = 0; g < n; ++g) {
    tubes[g].segments.push_back({gaps[g], 0.0, 0.0, true});
    w.prev[g] = {2 * g, 2 * g + 1, true};
    w.state[g].gap = w.prev[g];
    w.state[g].row = static_cast<long>(g);
  }
  if (n == 0) return;

  // Entries of earlier calls stay valid: atan2 of the same position is the same bearing.
  w.atan2_input.resize(pts.size(), Vec2::Constant(std::numeric_limits<double>::quiet_NaN()));
  w.atan2_output.resize(pts.size(), 0.0);
  w.moving.clear();
  w.moves.assign(pts.size(), 0);
  double reach = 0.0;  // bound on every coordinate over the horizon
  for (std::size_t id = 0; id < pts.size(); ++id) {
    const GapPoint& p = pts.initial(id);
    if (p.velocity.x() != 0.0 || p.velocity.y() != 0.0) {
      w.moving.push_back(id);
      w.moves[id] = 1;
    }
    reach = std::max(reach, p.position.cwiseAbs().maxCoeff() +
                                p.velocity.cwiseAbs().maxCoeff() * config.horizon);
  }
  w.costs_finite = reach < 1e150;  // a cost is 4 squares of differences of coordinates
  w.static_pairs_known = false;
  pts.evaluate(0.0, w, w.position_prev, w.bearing);
  w.position.assign(w.position_prev.begin(), w.position_prev.end());
  w.position_step.assign(w.position_prev.begin(), w.position_prev.end());
  w.bearing_step.assign(w.bearing.begin(), w.bearing.end());
  w.order.resize(pts.size());
  std::iota(w.order.begin(), w.order.end(), std::size_t{0});
  sort_by_bearing(w.bearing, w.order);
  w.order_changed = true;
  ObstacleArcs arcs(w, full_circle);
  // Room for the most gaps a time can hold (one between each two bearing-adjacent points, and
  // the closed stand-ins of as many tubes), so that a cycle whose gaps split and close more
  // often than any before allocates nothing.
  const std::size_t most_gaps = pts.size() + 1;
  w.raw.reserve(most_gaps);
  w.cur.reserve(most_gaps);
  w.prev.reserve(most_gaps);
  w.rows.reserve(most_gaps + n);
  // Extractions a step can need: its time, and every midpoint of every tube's bisection.
  const auto halvings = static_cast<std::size_t>(
      std::ceil(std::log2(std::max(2.0, config.step / config.event_tolerance)))) + 1;
  const std::size_t most_extractions = 1 + n * halvings;
  if (w.extractions.size() < most_extractions) w.extractions.resize(most_extractions);
  for (Extraction& e : w.extractions) e.gaps.reserve(most_gaps);

  const auto steps = static_cast<std::size_t>(std::ceil(config.horizon / config.step - 1e-9));
  double t_prev = 0.0;
  for (std::size_t k = 1; k <= steps; ++k) {
    const double t = std::min(static_cast<double>(k) * config.step, config.horizon);
    // Extractions of this step by time: the bisections of tubes that change in the same step
    // start from the same interval and share their first midpoints (and all of them end at
    // t), so each time is extracted once. The first is at t, whose positions and bearings
    // are kept (position_step, bearing_step) for the association and the commit. Valid
    // until arcs.commit below.
    w.extracted = 0;
    auto extracted_at = [&](double tm) -> const std::vector<PropagatedGap>& {
      for (std::size_t i = 0; i < w.extracted; ++i) {
        if (w.extractions[i].time == tm) return w.extractions[i].gaps;
      }
      if (w.extracted == w.extractions.size()) w.extractions.emplace_back();
      Extraction& e = w.extractions[w.extracted];
      e.gaps.reserve(most_gaps);  // a no-op unless beyond the bound above
      e.time = tm;
      const bool at_step = w.extracted == 0;
      extract_checked(pts, tm, full_circle, arcs, w, at_step ? w.position_step : w.position,
                      at_step ? w.bearing_step : w.bearing, e.gaps);
      ++w.extracted;
      return e.gaps;
    };
    w.cur = extracted_at(t);

    // Rows: every gap of the previous step, plus the closed stand-ins of tubes whose gap
    // was left unassigned.
    w.rows.assign(w.prev.begin(), w.prev.end());
    for (TubeState& s : w.state) {
      if (!s.done && s.ghost) {
        s.row = static_cast<long>(w.rows.size());
        w.rows.push_back(s.gap);
      }
    }
    const bool same_gaps = same(w.cur, w.prev);
    if (same_gaps && identity_assignment(w)) {
      // Every gap is assigned to itself and every stand-in stays one: no tube changes (the
      // stand-ins' rows are numbered again in the next step).
      std::swap(w.position_prev, w.position_step);
      arcs.commit(w.bearing_step);
      t_prev = t;
      continue;
    }
    if (!same_gaps) w.static_pairs_known = false;  // for the list that `prev` becomes
    const std::size_t rows = w.rows.size(), cols = w.cur.size();
    std::vector<long>& row_to_col = w.assignment.row_to_col;
    if (cols == 0) {
      row_to_col.assign(rows, -1);
    } else {
      w.cost.resize(rows * cols);
      for (std::size_t j = 0; j < cols; ++j) {
        for (std::size_t i = 0; i < rows; ++i) {
          w.cost[i + j * rows] = association_cost(w, w.rows[i], w.cur[j]);
        }
      }
      const Eigen::Map<const Eigen::MatrixXd> cost(w.cost.data(), static_cast<Eigen::Index>(rows),
                                                   static_cast<Eigen::Index>(cols));
      solve_assignment(cost, w.assignment_workspace, w.assignment);
    }

    for (std::size_t g = 0; g < n; ++g) {
      TubeState& s = w.state[g];
      if (s.done) continue;
      const long col = row_to_col[static_cast<std::size_t>(s.row)];
      const bool ghost = col < 0;
      const PropagatedGap next = ghost ? PropagatedGap{s.gap.right, s.gap.left, false}
                                       : w.cur[static_cast<std::size_t>(col)];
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
    std::swap(w.prev, w.cur);
    std::swap(w.position_prev, w.position_step);
    arcs.commit(w.bearing_step);
    t_prev = t;
  }
  for (std::size_t g = 0; g < n; ++g) {
    if (w.state[g].done) continue;
    TubeSegment& last = tubes[g].segments.back();
    last.lifespan = config.horizon - last.start;
  }
}

}  // namespace dynamic_gap
