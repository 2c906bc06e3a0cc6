#include "dynamic_gap_ros/cycle_statistics.hpp"

#include <algorithm>
#include <stdexcept>

namespace dynamic_gap_ros {

double median(std::vector<double>& values) {
  if (values.empty()) throw std::invalid_argument("median of no values");
  const std::size_t mid = values.size() / 2;
  std::nth_element(values.begin(), values.begin() + mid, values.end());
  const double upper = values[mid];
  if (values.size() % 2 == 1) return upper;
  // The lower middle value is the largest of the half below `mid`.
  const double lower = *std::max_element(values.begin(), values.begin() + mid);
  return 0.5 * (lower + upper);
}

CycleStatistics::CycleStatistics(double period) : period_(period) {
  if (!(period > 0.0)) throw std::invalid_argument("CycleStatistics period must be > 0");
}

std::optional<WindowSummary> CycleStatistics::record(double now, const std::vector<StageSample>& samples,
                                                     const std::string& status) {
  if (start_ && now < *start_) {  // the clock went back: the window's times mean nothing now
    start_.reset();
    cycles_ = 0;
    samples_.clear();
  }
  if (!start_) start_ = now;
  ++cycles_;
  last_status_ = status;
  for (const StageSample& s : samples) {
    auto it = std::find_if(samples_.begin(), samples_.end(), [&](const auto& e) { return e.first == s.first; });
    if (it == samples_.end()) it = samples_.insert(samples_.end(), {s.first, {}});
    it->second.push_back(s.second);
  }
  if (now - *start_ < period_) return std::nullopt;
  return summarise(now);
}

WindowSummary CycleStatistics::summarise(double now) {
  WindowSummary w;
  w.start = *start_;
  w.end = now;
  w.cycles = cycles_;
  w.last_status = last_status_;
  for (auto& [name, values] : samples_) {
    if (values.empty()) continue;  // named in an earlier window, not in this one
    StageSummary s;
    s.name = name;
    s.count = values.size();
    s.max = *std::max_element(values.begin(), values.end());
    s.median = median(values);
    w.stages.push_back(s);
    values.clear();  // the names (and their order) stay for the next window
  }
  start_ = now;
  cycles_ = 0;
  return w;
}

}  // namespace dynamic_gap_ros
