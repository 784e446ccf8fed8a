// Shared by the streaming tests: a model with random weights (any weights prove that streamed
// and offline labels agree), videos trimmed to video.hpp's sizes, and streaming a whole video.
#pragma once

#include <memory>
#include <random>
#include <vector>

#include "afford_learning/model_file.hpp"
#include "afford_learning/testing/synthetic_videos.hpp"
#include "afford_mrf/feature_map.hpp"
#include "afford_streaming/online_labeler.hpp"

namespace afford::streaming::test {

inline learning::MrfModel random_model(const dataset::FeatureLayout& layout, unsigned seed,
                                       mrf::ModelOptions options = mrf::ModelOptions::full()) {
  learning::MrfModel m;
  m.layout = layout;
  m.options = options;
  m.segmentation = "synthetic";
  std::mt19937 rng(seed);
  std::normal_distribution<double> g(0.0, 1.0);
  m.w.resize(mrf::FeatureMap(layout, options).dimension());
  for (auto& x : m.w) x = g(rng);
  return m;
}

// The synthetic generator pads every block list to max_objects; a reader gives num_objects.
inline dataset::Video trimmed(dataset::Video v) {
  const auto n = static_cast<std::size_t>(v.num_objects);
  for (auto& s : v.segments) {
    s.object_node.resize(n);
    s.object_sub_activity.resize(n);
    s.affordances.resize(n);
    s.object_object.resize(n);
    for (auto& row : s.object_object) row.resize(n);
  }
  for (auto& t : v.temporal) t.object.resize(n);
  return v;
}

inline dataset::Dataset synthetic_dataset(int videos, unsigned seed) {
  auto d = learning::synthetic::make_dataset(videos, seed);
  for (auto& v : d.videos) v = trimmed(std::move(v));
  return d;
}

inline std::optional<dataset::TemporalLink> link_into(const dataset::Video& v, std::size_t s) {
  if (s == 0) return std::nullopt;
  return v.temporal[s - 1];
}

// Every update of streaming `v` through a fresh VideoLabeler.
inline std::vector<Update> stream_video(const std::shared_ptr<const LabelingModel>& model,
                                        const dataset::Video& v) {
  VideoLabeler labeler(model, v.id, v.num_objects);
  std::vector<Update> updates;
  for (std::size_t s = 0; s < v.segments.size(); ++s)
    updates.push_back(labeler.add(v.segments[s], link_into(v, s), s + 1 == v.segments.size()));
  return updates;
}

// The labels a subscriber holds after applying `updates` in order.
inline mrf::Labeling apply_updates(const std::vector<Update>& updates, int num_objects) {
  mrf::Labeling y;
  for (const auto& u : updates) {
    y.sub_activity.resize(u.segments_observed, -2);
    y.affordance.resize(u.segments_observed, std::vector<int>(num_objects, -2));
    for (const auto& s : u.segments) {
      y.sub_activity[s.segment] = s.sub_activity;
      y.affordance[s.segment] = s.affordances;
    }
  }
  return y;
}

}  // namespace afford::streaming::test
