#include "afford_assist/segment_latency.hpp"

#include <algorithm>
#include <cmath>

namespace afford::assist {

Percentiles percentiles(std::vector<double> ms) {
  Percentiles p;
  p.count = ms.size();
  if (ms.empty()) return p;
  std::sort(ms.begin(), ms.end());
  auto rank = [&](double q) {
    const size_t k = static_cast<size_t>(std::ceil(q * static_cast<double>(ms.size())));
    return ms[std::min(ms.size() - 1, k == 0 ? 0 : k - 1)];
  };
  p.p50_ms = rank(0.50);
  p.p99_ms = rank(0.99);
  p.max_ms = ms.back();
  return p;
}

void SegmentLatency::published(const std::string& video, int index, int64_t t) {
  auto& x = times_[{video, index}];
  if (x.published < 0) x.published = t;
}
void SegmentLatency::labeled(const std::string& video, int index, int64_t t) {
  auto& x = times_[{video, index}];
  if (x.labeled < 0) x.labeled = t;
}
void SegmentLatency::planned(const std::string& video, int index, int64_t t) {
  auto& x = times_[{video, index}];
  if (x.planned < 0) x.planned = t;
}

std::vector<double> SegmentLatency::to_labels_ms() const {
  std::vector<double> out;
  for (const auto& [k, x] : times_)
    if (x.published >= 0 && x.labeled >= 0) out.push_back(static_cast<double>(x.labeled - x.published) / 1e6);
  return out;
}
std::vector<double> SegmentLatency::to_plan_ms() const {
  std::vector<double> out;
  for (const auto& [k, x] : times_)
    if (x.published >= 0 && x.planned >= 0) out.push_back(static_cast<double>(x.planned - x.published) / 1e6);
  return out;
}

}  // namespace afford::assist
