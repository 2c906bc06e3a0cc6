#include "dynamic_gap_ros/snapshot_buffer.hpp"

#include <cmath>
#include <sstream>

#include "dynamic_gap/geometry.hpp"

namespace dynamic_gap_ros {
namespace {

std::string too_old(const char* what, double age, const char* parameter, double timeout) {
  std::ostringstream os;
  os << what << " " << age << " s old (" << parameter << " = " << timeout << " s)";
  return os.str();
}

OdometrySample interpolate(const StampedOdometry& a, const StampedOdometry& b, double stamp) {
  const double s = (stamp - a.stamp) / (b.stamp - a.stamp);
  OdometrySample out = s < 0.5 ? a.odom : b.odom;  // twist: the nearer sample (no blending of accelerations)
  out.pose.position = a.odom.pose.position + s * (b.odom.pose.position - a.odom.pose.position);
  out.pose.yaw = dynamic_gap::wrap_angle(a.odom.pose.yaw + s * dynamic_gap::wrap_angle(b.odom.pose.yaw - a.odom.pose.yaw));
  out.ego.linear_velocity = a.odom.ego.linear_velocity + s * (b.odom.ego.linear_velocity - a.odom.ego.linear_velocity);
  out.ego.angular_velocity = a.odom.ego.angular_velocity + s * (b.odom.ego.angular_velocity - a.odom.ego.angular_velocity);
  return out;
}

}  // namespace

SnapshotBuffer::SnapshotBuffer(double scan_timeout, double odom_timeout)
    : scan_timeout_(scan_timeout), odom_timeout_(odom_timeout) {}

void SnapshotBuffer::set_timeouts(double scan_timeout, double odom_timeout) {
  std::lock_guard<std::mutex> lock(mutex_);
  scan_timeout_ = scan_timeout;
  odom_timeout_ = odom_timeout;
}

bool SnapshotBuffer::offer_scan(StampedScan scan) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!std::isfinite(scan.stamp) || (last_scan_stamp_ && scan.stamp <= *last_scan_stamp_)) {
      ++out_of_order_;
      return false;
    }
    last_scan_stamp_ = scan.stamp;
    dropped_since_accepted_ = 0;
    ++accepted_;
    pending_.push_back(std::move(scan));
    while (pending_.size() > kMaxPendingScans) {
      pending_.pop_front();
      ++overflow_;
    }
  }
  scan_arrived_.notify_all();
  return true;
}

std::size_t SnapshotBuffer::scans_accepted() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return accepted_;
}

bool SnapshotBuffer::wait_for_scan(std::chrono::milliseconds timeout) {
  std::unique_lock<std::mutex> lock(mutex_);
  return scan_arrived_.wait_for(lock, timeout, [this] { return !pending_.empty(); });
}

bool SnapshotBuffer::offer_odometry(StampedOdometry odom) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!std::isfinite(odom.stamp) || (!odometry_.empty() && odom.stamp <= odometry_.back().stamp)) {
    ++out_of_order_;
    return false;
  }
  odometry_.push_back(std::move(odom));
  while (odometry_.size() > 2 && odometry_.back().stamp - odometry_.front().stamp > kOdometryHistory) {
    odometry_.pop_front();
  }
  return true;
}

void SnapshotBuffer::set_path(StampedPath path) {
  std::lock_guard<std::mutex> lock(mutex_);
  path_ = std::move(path);
}

void SnapshotBuffer::clear_path() {
  std::lock_guard<std::mutex> lock(mutex_);
  path_.reset();
}

void SnapshotBuffer::note_dropped_scan(const std::string& why) {
  std::lock_guard<std::mutex> lock(mutex_);
  ++dropped_since_accepted_;
  last_drop_reason_ = why;
}

void SnapshotBuffer::set_pairing_tolerance(double seconds) {
  std::lock_guard<std::mutex> lock(mutex_);
  pairing_tolerance_ = seconds;
}

std::vector<StampedScan> SnapshotBuffer::take_scans() {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<StampedScan> out(std::make_move_iterator(pending_.begin()), std::make_move_iterator(pending_.end()));
  pending_.clear();
  return out;
}

OrRefusal<OdometrySample> SnapshotBuffer::odometry_at(double stamp) const {
  std::lock_guard<std::mutex> lock(mutex_);
  if (odometry_.empty()) return {std::nullopt, "no odometry received yet"};
  // The tighter of the two bounds names itself in the refusal.
  const bool pairing = pairing_tolerance_ && *pairing_tolerance_ < odom_timeout_;
  const double limit = pairing ? *pairing_tolerance_ : odom_timeout_;
  const char* parameter = pairing ? "transform_tolerance" : "odom_timeout";
  const StampedOdometry& newest = odometry_.back();
  if (stamp >= newest.stamp) {
    if (stamp - newest.stamp > limit) {
      return {std::nullopt, too_old("odometry", stamp - newest.stamp, parameter, limit) +
                                " at the scan's stamp (not extrapolated)"};
    }
    return {newest.odom, ""};
  }
  if (stamp <= odometry_.front().stamp) {
    const double gap = odometry_.front().stamp - stamp;
    if (gap > limit) {
      std::ostringstream os;
      os << "no odometry within " << parameter << " = " << limit << " s of the scan's stamp (oldest kept is "
         << gap << " s later)";
      return {std::nullopt, os.str()};
    }
    return {odometry_.front().odom, ""};
  }
  for (std::size_t i = 1; i < odometry_.size(); ++i) {
    if (odometry_[i].stamp >= stamp) return {interpolate(odometry_[i - 1], odometry_[i], stamp), ""};
  }
  return {newest.odom, ""};  // not reached: stamp < newest.stamp
}

OrRefusal<StampedPath> SnapshotBuffer::path() const {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!path_) return {std::nullopt, "no goal or path received yet"};
  return {path_, ""};
}

std::string SnapshotBuffer::staleness(double now) const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::string dropped;
  if (dropped_since_accepted_ > 0) {
    dropped = "; " + std::to_string(dropped_since_accepted_) + " scan(s) dropped since" +
              (last_scan_stamp_ ? " the last accepted one" : "") + ", the last because " + last_drop_reason_;
  }
  if (!last_scan_stamp_) return dropped.empty() ? "no scan received yet" : "no scan accepted yet" + dropped;
  if (odometry_.empty()) return "no odometry received yet";
  if (now - *last_scan_stamp_ > scan_timeout_) {
    return too_old("newest scan", now - *last_scan_stamp_, "scan_timeout", scan_timeout_) + dropped;
  }
  if (now - odometry_.back().stamp > odom_timeout_) {
    return too_old("newest odometry", now - odometry_.back().stamp, "odom_timeout", odom_timeout_);
  }
  return "";
}

std::optional<double> SnapshotBuffer::latest_scan_stamp() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return last_scan_stamp_;
}

std::uint64_t SnapshotBuffer::dropped_out_of_order() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return out_of_order_;
}

std::uint64_t SnapshotBuffer::dropped_overflow() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return overflow_;
}

}  // namespace dynamic_gap_ros
