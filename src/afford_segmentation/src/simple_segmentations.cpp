#include <stdexcept>

#include "afford_segmentation/segmentation.hpp"

namespace afford::segmentation {

Segments ground_truth_segmentation(const std::vector<raw::LabeledInterval>& intervals) {
  Segments out;
  for (const auto& i : intervals) {
    std::vector<int> f;
    for (int x = i.start_frame; x <= i.end_frame; ++x) f.push_back(x);
    out.push_back(std::move(f));
  }
  return out;
}

Segments uniform_segmentation(const std::vector<int>& frames, int size, int offset) {
  if (size < 1) throw std::invalid_argument("uniform segment size must be >= 1");
  if (offset < 0) throw std::invalid_argument("uniform offset must be >= 0");
  Segments out;
  std::size_t i = 0;
  if (offset > 0) {
    out.emplace_back(frames.begin(), frames.begin() + std::min<std::size_t>(offset, frames.size()));
    i = std::min<std::size_t>(offset, frames.size());
  }
  for (; i < frames.size(); i += size)
    out.emplace_back(frames.begin() + i, frames.begin() + std::min(frames.size(), i + size));
  return out;
}

}  // namespace afford::segmentation
