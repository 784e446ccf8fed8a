#include "synthetic_video.hpp"

#include "afford_dataset/labels.hpp"

namespace afford::mrf::testing {

namespace {
dataset::SparseBits random_bits(std::mt19937& rng, int size, double density) {
  std::bernoulli_distribution on(density);
  dataset::SparseBits b;
  for (int f = 0; f < size; ++f)
    if (on(rng)) b.push_back(static_cast<std::uint16_t>(f));
  return b;
}
}  // namespace

dataset::Video synthetic_video(std::mt19937& rng, int n, int S, const dataset::FeatureLayout& L,
                               double density) {
  dataset::Video v;
  v.id = "synthetic";
  v.num_objects = n;
  std::uniform_int_distribution<int> aff(0, dataset::kNumAffordances - 1);
  std::uniform_int_distribution<int> act(0, dataset::kNumSubActivities - 1);
  for (int s = 0; s < S; ++s) {
    dataset::Segment seg;
    seg.object_node.resize(L.max_objects);
    seg.object_sub_activity.resize(L.max_objects);
    seg.object_object.assign(L.max_objects, std::vector<dataset::SparseBits>(L.max_objects));
    seg.affordances.assign(n, 0);
    for (int i = 0; i < n; ++i) {
      seg.object_node[i] = random_bits(rng, L.object_node, density);
      seg.object_sub_activity[i] = random_bits(rng, L.object_sub_activity, density);
      for (int j = 0; j < n; ++j)
        if (i != j) seg.object_object[i][j] = random_bits(rng, L.object_object, density);
      seg.affordances[i] = aff(rng);
    }
    seg.sub_activity_node = random_bits(rng, L.sub_activity_node, density);
    seg.sub_activity = act(rng);
    v.segments.push_back(std::move(seg));
    if (s > 0) {
      dataset::TemporalLink t;
      t.object.resize(L.max_objects);
      for (int i = 0; i < n; ++i) t.object[i] = random_bits(rng, L.temporal_object, density);
      t.sub_activity = random_bits(rng, L.temporal_sub_activity, density);
      v.temporal.push_back(std::move(t));
    }
  }
  return v;
}

}  // namespace afford::mrf::testing
