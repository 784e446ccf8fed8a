#include "afford_segmentation/merge_and_sample.hpp"

namespace afford::segmentation {

Segments merge_short_segments(const Segments& in, int min_length) {
  Segments out;
  for (std::size_t k = 0; k < in.size(); ++k) {
    const auto& s = in[k];
    const bool short_seg = static_cast<int>(s.size()) < min_length;
    if (k == 0 && short_seg && in.size() > 1) {
      // Prepended to the next segment.
      std::vector<int> merged = s;
      merged.insert(merged.end(), in[1].begin(), in[1].end());
      out.push_back(std::move(merged));
      ++k;
      continue;
    }
    if (short_seg && !out.empty()) {
      out.back().insert(out.back().end(), s.begin(), s.end());
      continue;
    }
    out.push_back(s);
  }
  return out;
}

std::vector<int> sample_frames(const std::vector<int>& frames, bool shipped) {
  const std::size_t n = frames.size();
  const std::size_t step = n <= 5 ? 1 : n <= 10 ? 2 : n <= 15 ? 3 : 5;
  std::vector<int> out;
  if (shipped && n > 1 && step > 1) {
    out.push_back(frames[0]);
    for (std::size_t i = 1; i < n; i += step) out.push_back(frames[i]);
    return out;
  }
  for (std::size_t i = 0; i < n; i += step) out.push_back(frames[i]);
  return out;
}

std::vector<SampledSegment> merge_and_sample(const Segments& segments,
                                             const std::vector<raw::LabeledInterval>& gt,
                                             const MergeOptions& o) {
  std::vector<SampledSegment> out;
  for (const auto& s : merge_short_segments(segments, o.min_length)) {
    int best = -1, best_count = 0;
    for (std::size_t g = 0; g < gt.size(); ++g) {
      int c = 0;
      for (int f : s) c += f >= gt[g].start_frame && f <= gt[g].end_frame;
      if (c > best_count) { best = static_cast<int>(g); best_count = c; }
    }
    if (best < 0) continue;  // no labelled frame: dropped
    out.push_back({s, sample_frames(s, o.shipped_sampling), gt[best].sub_activity, gt[best].affordances});
  }
  return out;
}

raw::VideoSegmentation to_segmentation_record(const std::string& id, const Segments& segments) {
  return {id, segments};
}

raw::VideoSegmentation to_sampled_record(const std::string& id, const std::vector<SampledSegment>& s) {
  raw::VideoSegmentation v{id, {}};
  for (const auto& x : s) v.segments.push_back(x.sampled);
  return v;
}

std::vector<raw::SegmentLabel> to_label_records(const std::string& id, const std::vector<SampledSegment>& s) {
  std::vector<raw::SegmentLabel> out;
  for (std::size_t i = 0; i < s.size(); ++i)
    out.push_back({id, static_cast<int>(i) + 1, s[i].sub_activity, s[i].affordances});
  return out;
}

}  // namespace afford::segmentation
