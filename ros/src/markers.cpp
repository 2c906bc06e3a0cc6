#include "dynamic_gap_ros/markers.hpp"

#include <map>
#include <vector>

namespace dynamic_gap_ros {
namespace {

using visualization_msgs::Marker;
using dynamic_gap::Vec2;

geometry_msgs::Point point(const Vec2& p, double z = 0.0) {
  geometry_msgs::Point q;
  q.x = p.x();
  q.y = p.y();
  q.z = z;
  return q;
}

std_msgs::ColorRGBA rgba(float r, float g, float b, float a = 1.0f) {
  std_msgs::ColorRGBA c;
  c.r = r;
  c.g = g;
  c.b = b;
  c.a = a;
  return c;
}

class Builder {
 public:
  Builder(const std::string& frame, const ros::Time& stamp) : frame_(frame), stamp_(stamp) {
    Marker clear;
    clear.header.frame_id = frame_;
    clear.header.stamp = stamp_;
    clear.action = Marker::DELETEALL;
    array.markers.push_back(clear);
  }

  Marker& add(const std::string& ns, int type, double width, const std_msgs::ColorRGBA& color) {
    Marker m;
    m.header.frame_id = frame_;
    m.header.stamp = stamp_;
    m.ns = ns;
    m.id = ids_[ns]++;
    m.type = type;
    m.action = Marker::ADD;
    m.pose.orientation.w = 1.0;
    m.scale.x = width;
    m.scale.y = width;
    m.scale.z = width;
    m.color = color;
    array.markers.push_back(m);
    return array.markers.back();
  }

  /// Gaps as their entrance segment (right -> left), on one LINE_LIST.
  void gaps(const std::string& ns, const std::vector<dynamic_gap::Gap>& gaps, const std_msgs::ColorRGBA& c,
            double z = 0.0) {
    if (gaps.empty()) return;
    Marker& m = add(ns, Marker::LINE_LIST, 0.03, c);
    for (const dynamic_gap::Gap& g : gaps) {
      m.points.push_back(point(g.right().position, z));
      m.points.push_back(point(g.left().position, z));
    }
  }

  visualization_msgs::MarkerArray array;

 private:
  std::string frame_;
  ros::Time stamp_;
  std::map<std::string, int> ids_;
};

}  // namespace

visualization_msgs::MarkerArray build_markers(const dynamic_gap::PlannerOutput& out, const MarkerSwitches& on,
                                              const std::string& frame, const ros::Time& stamp) {
  Builder b(frame, stamp);
  if (!on.enabled) return b.array;
  if (on.raw_gaps) b.gaps("raw_gaps", out.raw_gaps, rgba(0.6f, 0.6f, 0.6f));
  if (on.simplified_gaps) {
    b.gaps("simplified_gaps", out.gaps, rgba(0.1f, 0.3f, 1.0f));
    // Velocity of each tracked gap point: where it will be in one second.
    Marker& v = b.add("gap_velocities", Marker::LINE_LIST, 0.015, rgba(0.1f, 0.3f, 1.0f, 0.7f));
    for (const dynamic_gap::Gap& g : out.gaps) {
      for (const dynamic_gap::GapPoint& p : g.points) {
        v.points.push_back(point(p.position));
        v.points.push_back(point(p.position + p.velocity));
      }
    }
  }
  if (on.manipulated_gaps) {
    std::vector<dynamic_gap::Gap> gaps;
    for (const dynamic_gap::ManipulatedGap& m : out.manipulated) gaps.push_back(m.gap);
    b.gaps("manipulated_gaps", gaps, rgba(0.0f, 0.8f, 0.2f));
  }
  if (on.ungaps && !out.ungaps.empty()) {
    Marker& m = b.add("ungaps", Marker::LINE_LIST, 0.04, rgba(1.0f, 0.5f, 0.0f));
    for (const dynamic_gap::Ungap& u : out.ungaps) {
      const auto& r = u.point(dynamic_gap::Side::Right);
      const auto& l = u.point(dynamic_gap::Side::Left);
      if (r.gap >= out.gaps.size() || l.gap >= out.gaps.size()) continue;
      m.points.push_back(point(out.gaps[r.gap].point(r.side).position));
      m.points.push_back(point(out.gaps[l.gap].point(l.side).position));
      const auto c = u.receding ? rgba(1.0f, 0.0f, 0.0f) : rgba(1.0f, 0.5f, 0.0f);
      m.colors.push_back(c);
      m.colors.push_back(c);
    }
  }
  if (on.tubes) {
    for (std::size_t i = 0; i < out.tubes.size(); ++i) {
      const bool feasible = i < out.feasibility.size() && out.feasibility[i].feasible;
      Marker& m = b.add("tubes", Marker::LINE_LIST, 0.02,
                        feasible ? rgba(0.0f, 0.8f, 0.8f, 0.8f) : rgba(0.5f, 0.5f, 0.5f, 0.5f));
      for (const dynamic_gap::TubeSegment& s : out.tubes[i].segments) {
        if (!s.available) continue;  // a closed gap has no entrance to draw
        m.points.push_back(point(s.gap.right().position, s.start * kTubeTimeScale));
        m.points.push_back(point(s.gap.left().position, s.start * kTubeTimeScale));
      }
      if (m.points.empty()) b.array.markers.pop_back();
    }
  }
  if (on.goals) {
    Marker& m = b.add("goals", Marker::SPHERE_LIST, 0.1, rgba(1.0f, 0.0f, 1.0f));
    for (const dynamic_gap::FeasibilityResult& f : out.feasibility) {
      if (f.feasible) m.points.push_back(point(f.goal.position, f.start_time * kTubeTimeScale));
    }
    Marker& w = b.add("waypoint", Marker::SPHERE, 0.15, rgba(1.0f, 1.0f, 0.0f));
    w.pose.position = point(out.waypoint);
  }
  if (on.candidates) {
    for (std::size_t i = 0; i < out.candidates.size(); ++i) {
      const bool safe = i < out.costs.size() && out.costs[i].safe();
      Marker& m = b.add("candidates", Marker::LINE_STRIP, 0.02,
                        safe ? rgba(0.7f, 0.7f, 0.7f, 0.8f) : rgba(1.0f, 0.0f, 0.0f, 0.6f));
      for (const dynamic_gap::TrajectoryPoint& p : out.candidates[i].points) m.points.push_back(point(p.position));
      if (m.points.size() < 2) b.array.markers.pop_back();
    }
  }
  if (on.chosen && out.chosen.points.size() >= 2) {
    Marker& m = b.add("chosen", Marker::LINE_STRIP, 0.06, rgba(0.0f, 1.0f, 0.0f));
    for (const dynamic_gap::TrajectoryPoint& p : out.chosen.points) m.points.push_back(point(p.position));
  }
  return b.array;
}

}  // namespace dynamic_gap_ros
