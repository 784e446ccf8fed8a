#include <stdexcept>

#include "afford_dataset/labels.hpp"
#include "afford_features/online_features.hpp"
#include "afford_features/pipeline.hpp"

namespace afford::features {

std::vector<double> occlusion_chunks(const Recording& rec, int chunks) {
  std::vector<double> out(chunks, 0.0);
  const std::size_t n = rec.skeleton.frames.size();
  if (n == 0 || rec.centroids.empty()) return out;
  std::vector<int> count(chunks, 0);
  for (const auto& track : rec.centroids)
    for (const auto& c : track) {
      const int fi = rec.skeleton.index_of(c.frame);
      if (fi < 0) continue;
      const int k = std::min<int>(chunks - 1, static_cast<int>(static_cast<std::size_t>(fi) * chunks / n));
      out[k] += c.occluded();
      ++count[k];
    }
  for (int k = 0; k < chunks; ++k) out[k] = count[k] ? out[k] / count[k] : 0.0;
  return out;
}

dataset::Video build_video(const raw::RecordingEntry& e, const VideoRaw& raw,
                           const std::vector<raw::SegmentLabel>& labels, const BinStumps& st,
                           const dataset::FeatureLayout& layout, std::vector<std::string>& notes) {
  const std::string& id = e.label.id;
  if (labels.size() != raw.segments.size())
    throw std::invalid_argument("video " + id + ": " + std::to_string(labels.size()) + " segment labels for " +
                                std::to_string(raw.segments.size()) + " segments");
  const int n = static_cast<int>(e.label.object_types.size());
  if (n > layout.max_objects)
    throw std::invalid_argument("video " + id + ": " + std::to_string(n) + " objects, the layout holds " +
                                std::to_string(layout.max_objects));
  dataset::Video v;
  v.id = id;
  v.subject = e.label.subject;
  const auto act = dataset::activity_index(e.label.activity);
  if (!act) throw std::invalid_argument("video " + id + ": unknown activity '" + e.label.activity + "'");
  v.activity = *act;
  v.num_objects = n;
  for (std::size_t s = 0; s < raw.segments.size(); ++s) {
    dataset::Segment seg = encode_segment(raw.segments[s], n, st);
    const auto& l = labels[s];
    const auto sub = dataset::sub_activity_index(l.sub_activity);
    if (!sub) throw std::invalid_argument("video " + id + " segment " + std::to_string(l.segment) +
                                          ": unknown sub-activity '" + l.sub_activity + "'");
    seg.sub_activity = *sub;
    for (int k = 0; k < n && k < static_cast<int>(l.affordances.size()); ++k) {
      const auto a = dataset::affordance_index(l.affordances[k]);
      if (a) {
        seg.affordances[k] = *a;
      } else if (l.affordances[k] == "eatable") {
        notes.push_back("video " + id + " segment " + std::to_string(l.segment) + ": object " + std::to_string(k + 1) +
                        " 'eatable' has no affmap index: left unlabelled");
      } else {
        throw std::invalid_argument("video " + id + " segment " + std::to_string(l.segment) + ": unknown affordance '" +
                                    l.affordances[k] + "'");
      }
    }
    v.segments.push_back(std::move(seg));
  }
  for (const auto& t : raw.temporal) v.temporal.push_back(encode_link(t, n, st));
  return v;
}

}  // namespace afford::features
