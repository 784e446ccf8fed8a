// Per-segment latency through the pipeline, for `afford bench pipeline`: when each segment's
// features were published, when its first labels (LabelUpdate with new_segment = it) and its plan
// (AssistiveTask with segments_observed = it) arrived; latencies and their percentiles. Times are
// nanoseconds of one clock (the DDS source timestamp of the features and the receipt time of the
// others, CLOCK_REALTIME on one machine). DDS-free.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace afford::assist {

struct Percentiles {
  size_t count = 0;
  double p50_ms = 0, p99_ms = 0, max_ms = 0;
};
// Nearest-rank percentiles of `ms` (empty: count 0).
Percentiles percentiles(std::vector<double> ms);

class SegmentLatency {
 public:
  void published(const std::string& video, int index, int64_t t_ns);
  void labeled(const std::string& video, int index, int64_t t_ns);   // first labels only
  void planned(const std::string& video, int index, int64_t t_ns);   // first plan only
  // Latencies (ms) of the segments that have both ends.
  std::vector<double> to_labels_ms() const;
  std::vector<double> to_plan_ms() const;
  size_t segments_published() const { return times_.size(); }

 private:
  struct Times {
    int64_t published = -1, labeled = -1, planned = -1;
  };
  std::map<std::pair<std::string, int>, Times> times_;
};

}  // namespace afford::assist
