// afford_test_support::data (README.md): for tests only.
// Small synthetic CAD-120-like videos for the MRF-side tests: a reduced feature layout where each
// node has one "tell-tale" bit equal to its label plus random noise bits, so separating weights
// exist and the learner must reach zero training loss.
#pragma once

#include <random>

#include "afford_dataset/labels.hpp"
#include "afford_dataset/video.hpp"

namespace afford::learning::synthetic {

inline dataset::FeatureLayout small_layout() {
  dataset::FeatureLayout l;
  l.max_objects = 3;
  l.object_node = dataset::kNumAffordances + 4;
  l.sub_activity_node = dataset::kNumSubActivities + 4;
  l.object_object = 4;
  l.object_sub_activity = 4;
  l.temporal_object = 2;
  l.temporal_sub_activity = 2;
  return l;
}

// Bit `tell_tale` (if >= 0) plus each bit of [offset, size) with probability `noise`.
inline dataset::SparseBits bits(std::mt19937& rng, int size, int offset, int tell_tale,
                                double noise) {
  dataset::SparseBits b;
  if (tell_tale >= 0) b.push_back(static_cast<std::uint16_t>(tell_tale));
  std::bernoulli_distribution on(noise);
  for (int i = offset; i < size; ++i)
    if (on(rng)) b.push_back(static_cast<std::uint16_t>(i));
  return b;
}

inline dataset::Dataset make_dataset(int videos, unsigned seed, double noise = 0.5) {
  std::mt19937 rng(seed);
  dataset::Dataset d;
  d.layout = small_layout();
  d.source = "synthetic";
  for (int v = 0; v < videos; ++v) {
    dataset::Video video;
    video.id = std::to_string(1000000000 + v);
    video.subject = 1 + v % 4;
    video.activity = v % dataset::kNumActivities;
    video.num_objects = 1 + static_cast<int>(rng() % 3);
    const int segments = 2 + static_cast<int>(rng() % 3);
    const auto& l = d.layout;
    for (int s = 0; s < segments; ++s) {
      dataset::Segment seg;
      seg.sub_activity = static_cast<int>(rng() % dataset::kNumSubActivities);
      seg.sub_activity_node = bits(rng, l.sub_activity_node, dataset::kNumSubActivities, seg.sub_activity, noise);
      seg.object_object.assign(l.max_objects, std::vector<dataset::SparseBits>(l.max_objects));
      seg.object_node.resize(l.max_objects);
      seg.object_sub_activity.resize(l.max_objects);
      seg.affordances.assign(l.max_objects, dataset::kUnlabeled);
      for (int o = 0; o < video.num_objects; ++o) {
        seg.affordances[o] = static_cast<int>(rng() % dataset::kNumAffordances);
        seg.object_node[o] = bits(rng, l.object_node, dataset::kNumAffordances, seg.affordances[o], noise);
        seg.object_sub_activity[o] = bits(rng, l.object_sub_activity, 0, -1, noise);
        for (int p = 0; p < video.num_objects; ++p)
          if (p != o) seg.object_object[o][p] = bits(rng, l.object_object, 0, -1, noise);
      }
      video.segments.push_back(std::move(seg));
      if (s > 0) {
        dataset::TemporalLink link;
        link.object.resize(l.max_objects);
        for (int o = 0; o < video.num_objects; ++o) link.object[o] = bits(rng, l.temporal_object, 0, -1, noise);
        link.sub_activity = bits(rng, l.temporal_sub_activity, 0, -1, noise);
        video.temporal.push_back(std::move(link));
      }
    }
    video.occlusion.assign(10, 0.0);
    d.videos.push_back(std::move(video));
  }
  return d;
}

// make_dataset pads every block list to max_objects; a reader (and the wire) gives num_objects.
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

// make_dataset with every video trimmed to its objects.
inline dataset::Dataset make_trimmed_dataset(int videos, unsigned seed) {
  auto d = make_dataset(videos, seed);
  for (auto& v : d.videos) v = trimmed(std::move(v));
  return d;
}

}  // namespace afford::learning::synthetic
