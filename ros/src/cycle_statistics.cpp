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

std::size_t CycleStatistics::stored_samples() const {
  std::size_t n = 0;
  for (const Stage& s : stages_) n += s.kept.size();
  return n;
}

std::optional<WindowSummary> CycleStatistics::record(double now, const std::vector<StageSample>& samples,
                                                     const std::string& status) {
  if (start_ && now < *start_) {  // the clock went back: the window's times mean nothing now
    start_.reset();
    cycles_ = 0;
    stages_.clear();
  }
  if (!start_) start_ = now;
  ++cycles_;
  last_status_ = status;
  for (const StageSample& sample : samples) {
    auto it = std::find_if(stages_.begin(), stages_.end(), [&](const Stage& e) { return e.name == sample.first; });
    if (it == stages_.end()) it = stages_.insert(stages_.end(), Stage{sample.first, {}, 0, 0.0});
    Stage& s = *it;
    s.max = s.seen == 0 ? sample.second : std::max(s.max, sample.second);
    ++s.seen;
    if (s.kept.size() < kMaxSamplesPerStage) {
      s.kept.push_back(sample.second);
      continue;
    }
    // Reservoir sampling (Algorithm R): the new sample replaces a kept one with probability
    // kMaxSamplesPerStage / seen, which keeps a uniform sample of the window.
    random_ ^= random_ << 13;
    random_ ^= random_ >> 7;
    random_ ^= random_ << 17;
    const std::size_t j = static_cast<std::size_t>(random_ % s.seen);
    if (j < kMaxSamplesPerStage) s.kept[j] = sample.second;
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
  for (Stage& s : stages_) {
    if (s.seen == 0) continue;  // named in an earlier window, not in this one
    StageSummary summary;
    summary.name = s.name;
    summary.count = s.seen;
    summary.max = s.max;
    summary.median = median(s.kept);
    w.stages.push_back(summary);
    s.kept.clear();  // the names (and their order) stay for the next window
    s.seen = 0;
  }
  start_ = now;
  cycles_ = 0;
  return w;
}

}  // namespace dynamic_gap_ros
