#include "afford_segmentation/paced_segmentation.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <unordered_map>

#include "afford_segmentation/person_pace.hpp"

namespace afford::segmentation {

void check_pace_options(const PaceOptions& o) {
  if (!(o.reference > 0) || !std::isfinite(o.reference))
    throw std::invalid_argument("pace-following segmentation needs a reference pace > 0 (got " +
                                std::to_string(o.reference) + ")");
  if (o.person_pace < 0 || !std::isfinite(o.person_pace))
    throw std::invalid_argument("a person's pace must be >= 0 (0: the recording's own pace so far)");
  if (!(o.min_factor > 0 && o.min_factor <= 1 && o.max_factor >= 1 && std::isfinite(o.max_factor)))
    throw std::invalid_argument("pace-following segmentation needs 0 < min factor <= 1 <= max factor");
}

std::vector<double> body_pace_before(const raw::Skeleton& skeleton) {
  std::vector<double> out;
  out.reserve(skeleton.frames.size());
  PersonPace p;
  for (const auto& f : skeleton.frames) {
    out.push_back(p.body_pace());
    p.add(f);
  }
  return out;
}

std::vector<double> window_paces(const raw::Skeleton& skeleton, const PaceOptions& o) {
  if (o.person_pace > 0) return std::vector<double>(skeleton.frames.size(), o.person_pace);
  return body_pace_before(skeleton);
}

int paced_length(int length, double pace, const PaceOptions& o) {
  if (pace <= 0) return length;
  const double factor = std::clamp(o.reference / pace, o.min_factor, o.max_factor);
  return std::max(1, static_cast<int>(std::lround(length * factor)));
}

Segments paced_uniform_segmentation(const raw::Skeleton& skeleton, int size, int offset, const PaceOptions& o) {
  if (size < 1) throw std::invalid_argument("uniform segment size must be >= 1");
  if (offset < 0) throw std::invalid_argument("uniform offset must be >= 0");
  check_pace_options(o);
  const auto pace = window_paces(skeleton, o);
  const std::size_t n = skeleton.frames.size();
  Segments out;
  std::size_t i = 0;
  const auto take = [&](std::size_t len) {
    std::vector<int> s;
    for (std::size_t j = i; j < std::min(n, i + len); ++j) s.push_back(skeleton.frames[j].frame);
    out.push_back(std::move(s));
    i = std::min(n, i + len);
  };
  if (offset > 0 && n > 0) take(static_cast<std::size_t>(offset));
  while (i < n) take(static_cast<std::size_t>(paced_length(size, pace[i], o)));
  return out;
}

Segments paced_cap_segments(const Segments& segments, int cap, const raw::Skeleton& skeleton, const PaceOptions& o) {
  if (cap <= 0) return segments;
  check_pace_options(o);
  const auto pace = window_paces(skeleton, o);
  std::unordered_map<int, double> pace_at;  // frame number -> pace before it
  for (std::size_t i = 0; i < skeleton.frames.size(); ++i) pace_at.emplace(skeleton.frames[i].frame, pace[i]);
  Segments out;
  for (const auto& s : segments)
    for (std::size_t i = 0; i < s.size();) {
      const auto it = pace_at.find(s[i]);
      if (it == pace_at.end())
        throw std::invalid_argument("segment frame " + std::to_string(s[i]) + " is not in the skeleton");
      const std::size_t len = static_cast<std::size_t>(paced_length(cap, it->second, o));
      out.emplace_back(s.begin() + i, s.begin() + std::min(s.size(), i + len));
      i += len;
    }
  return out;
}

}  // namespace afford::segmentation
