#include "afford_features/online_features.hpp"

#include <algorithm>
#include <stdexcept>

#include "afford_features/pipeline.hpp"

namespace afford::features {

dataset::Segment encode_segment(const SegmentRaw& r, int n, const BinStumps& st) {
  dataset::Segment seg;
  seg.object_node.resize(n);
  seg.object_sub_activity.resize(n);
  seg.object_object.assign(n, std::vector<dataset::SparseBits>(n));
  for (int k = 0; k < n; ++k) {
    encode(r.object[k], st.object, seg.object_node[k]);
    encode(r.object_skeleton[k], st.object_skeleton, seg.object_sub_activity[k]);
    for (int j = 0; j < n; ++j)
      if (j != k) encode(r.object_object[k][j], st.object_object, seg.object_object[k][j]);
  }
  encode(r.skeleton, st.skeleton, seg.sub_activity_node);
  seg.affordances.assign(n, dataset::kUnlabeled);
  return seg;
}

dataset::TemporalLink encode_link(const TemporalRaw& t, int n, const BinStumps& st) {
  dataset::TemporalLink link;
  link.object.resize(n);
  for (int k = 0; k < n; ++k) encode(t.object[k], st.temporal_object, link.object[k]);
  encode(t.skeleton, st.temporal_skeleton, link.sub_activity);
  return link;
}

OnlineVideoFeatures::OnlineVideoFeatures(std::string id, int num_objects, const Eigen::Matrix4d& transform,
                                         const BinStumps& stumps, const FeatureOptions& options)
    : stumps_(&stumps), options_(options) {
  if (num_objects < 0) throw std::invalid_argument("video " + id + ": negative object count");
  rec_.id = std::move(id);
  rec_.transform = transform;
  rec_.objects.resize(num_objects);
  rec_.centroids.resize(num_objects);
  mirror_rec_.id = rec_.id;
  mirror_rec_.transform = transform;
  mirror_rec_.objects.resize(num_objects);
  mirror_rec_.centroids.resize(num_objects);
}

void OnlineVideoFeatures::add_frame(const raw::SkeletonFrame& s, const std::vector<raw::ObjectFrame>& boxes,
                                    const std::vector<raw::ObjectCentroid>& centroids) {
  const std::string where = "video " + rec_.id + " frame " + std::to_string(s.frame);
  if (!rec_.skeleton.frames.empty() && s.frame <= rec_.skeleton.frames.back().frame)
    throw std::invalid_argument(where + ": not after frame " + std::to_string(rec_.skeleton.frames.back().frame));
  if (boxes.size() != rec_.objects.size() || centroids.size() != rec_.objects.size())
    throw std::invalid_argument(where + ": " + std::to_string(boxes.size()) + " object boxes and " +
                                std::to_string(centroids.size()) + " centroids for " +
                                std::to_string(rec_.objects.size()) + " objects");
  rec_.skeleton.frames.push_back(s);
  for (std::size_t k = 0; k < boxes.size(); ++k) {
    rec_.objects[k].frames.push_back(boxes[k]);
    rec_.objects[k].frames.back().frame = s.frame;
    rec_.centroids[k].push_back(centroids[k]);
    rec_.centroids[k].back().frame = s.frame;
  }
  if (options_.canonical_body) {
    units_.add(s);
    scales_.push_back(units_.scale());
  }
  if (!options_.canonical_hand) return;
  if (!mirror_) mirror_.emplace(s, rec_.transform);
  mirror_rec_.skeleton.frames.push_back(mirror_->skeleton(s));
  for (std::size_t k = 0; k < boxes.size(); ++k) {
    mirror_rec_.objects[k].frames.push_back(mirror_->box(rec_.objects[k].frames.back()));
    mirror_rec_.centroids[k].push_back(mirror_->centroid(rec_.centroids[k].back()));
  }
  lead_.add(s);
  left_leads_.push_back(lead_.left());
}

bool OnlineVideoFeatures::has_frames(const std::vector<int>& sampled) const {
  return std::all_of(sampled.begin(), sampled.end(), [&](int f) { return rec_.skeleton.index_of(f) >= 0; });
}

OnlineVideoFeatures::Output OnlineVideoFeatures::next_segment(const std::vector<int>& sampled) {
  const std::string where = "video " + rec_.id + " segment " + std::to_string(segments_ + 1);
  if (sampled.empty()) throw std::invalid_argument(where + ": no sampled frame");
  if (!std::is_sorted(sampled.begin(), sampled.end()) ||
      std::adjacent_find(sampled.begin(), sampled.end()) != sampled.end())
    throw std::invalid_argument(where + ": sampled frames not ascending");
  if (!previous_.empty() && sampled.front() <= previous_.back())
    throw std::invalid_argument(where + ": starts at frame " + std::to_string(sampled.front()) +
                                ", not after the previous segment's frame " + std::to_string(previous_.back()));
  for (int f : sampled)
    if (rec_.skeleton.index_of(f) < 0) throw std::invalid_argument(where + ": frame " + std::to_string(f) + " has not arrived");
  // video_features, one segment at a time.
  const Recording& r =
      options_.canonical_hand && left_hand_leads_at(rec_, left_leads_, sampled) ? mirror_rec_ : rec_;
  auto data = [&](const std::vector<int>& frames) {
    std::vector<FrameData> d;
    d.reserve(frames.size());
    for (int f : frames) d.push_back(frame_data(r, f));
    return d;
  };
  const BodyScale body = body_scale_at(rec_, scales_, sampled);
  const auto cur = data(sampled);
  Output out;
  const int n = num_objects();
  out.segment = encode_segment(segment_features(cur, options_, body), n, *stumps_);
  if (!previous_.empty()) out.link = encode_link(temporal_features(data(previous_), cur, options_, body), n, *stumps_);
  previous_ = sampled;
  ++segments_;
  return out;
}

std::vector<double> OnlineVideoFeatures::occlusion() const { return occlusion_chunks(rec_); }

}  // namespace afford::features
