// Shared by the streaming tests: a model with random weights (any weights prove that streamed
// and offline labels agree), videos trimmed to video.hpp's sizes, and streaming a whole video.
#pragma once

#include <memory>
#include <random>
#include <vector>

#include "afford_streaming/online_labeler.hpp"
#include "afford_test_support/random_model.hpp"
#include "afford_test_support/synthetic_videos.hpp"

namespace afford::streaming::test {

using test_support::random_model;   // afford_test_support/random_model.hpp

inline dataset::Dataset synthetic_dataset(int videos, unsigned seed) {
  return learning::synthetic::make_trimmed_dataset(videos, seed);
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
