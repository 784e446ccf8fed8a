// The sparse vector (sparse_vector.hpp), Psi layout (feature_map.hpp), dimensions, ablations, loss (loss.hpp).
#include <gtest/gtest.h>

#include <map>
#include <random>

#include "afford_dataset/labels.hpp"
#include "afford_mrf/feature_map.hpp"
#include "afford_mrf/graph.hpp"
#include "afford_mrf/loss.hpp"
#include "afford_mrf/sparse_vector.hpp"
#include "synthetic_video.hpp"

namespace afford::mrf {
namespace {

TEST(SparseVector, CanonicalSortsAndMerges) {
  auto v = canonical({5, 1, 5, 3, 3}, {1.0, 2.0, 0.5, 1.0, -1.0});
  ASSERT_EQ(v.index, (std::vector<int>{1, 5}));
  EXPECT_EQ(v.value, (std::vector<double>{2.0, 1.5}));
  std::vector<double> w(6, 1.0);
  EXPECT_DOUBLE_EQ(dot(w, v), 3.5);
  add_scaled(w, v, 2.0);
  EXPECT_DOUBLE_EQ(w[5], 4.0);
  EXPECT_EQ(sparse_from_dense({0.0, 3.0, 0.0}).index, std::vector<int>{1});
}

TEST(FeatureMap, ReleasedLayoutHasSpecDimension) {
  EXPECT_EQ(FeatureMap(dataset::FeatureLayout{}, ModelOptions::full()).dimension(), 107020);
  dataset::FeatureLayout paper;
  paper.sub_activity_node = 1030;
  EXPECT_EQ(FeatureMap(paper, ModelOptions::full()).dimension(), 111020);
}

TEST(FeatureMap, AblationsDropTheirBlocks) {
  const dataset::FeatureLayout L;
  // feature_map.hpp's block sizes: 2160, 6300, 28800, 48000, 5760, 16000
  EXPECT_EQ(FeatureMap(L, ModelOptions::nodes_only()).dimension(), 2160 + 6300);
  EXPECT_EQ(FeatureMap(L, ModelOptions::object_only()).dimension(), 2160 + 28800 + 5760);
  EXPECT_EQ(FeatureMap(L, ModelOptions::sub_activity_only()).dimension(), 6300 + 16000);
  EXPECT_EQ(FeatureMap(L, ModelOptions::no_temporal()).dimension(), 107020 - 5760 - 16000);
  EXPECT_EQ(FeatureMap(L, ModelOptions::no_object_object()).dimension(), 107020 - 28800);
  EXPECT_EQ(ModelOptions::object_only().name(), "object_only");
  EXPECT_EQ(ModelOptions::from_name("no_temporal"), ModelOptions::no_temporal());
  EXPECT_THROW(ModelOptions::from_name("bogus"), std::invalid_argument);
}

// Each block of Psi(x, truth) must hold exactly the bits of the video's features at the
// position that feature_map.hpp gives for the true labels: recomputed here from the Video directly.
TEST(FeatureMap, TrueLabelingPutsEachBitWhereSpecSays) {
  std::mt19937 rng(7);
  const dataset::Video v = testing::synthetic_video(rng, 3, 4);
  const FeatureMap fm(dataset::FeatureLayout{}, ModelOptions::full());
  const SparseVector psi = fm.psi(v, truth_of(v));
  std::map<int, double> expect;
  const int o_obj = 0, o_sub = 2160, o_oo = o_sub + 6300, o_os = o_oo + 28800,
            o_to = o_os + 48000, o_ts = o_to + 5760;
  for (std::size_t s = 0; s < v.segments.size(); ++s) {
    const auto& g = v.segments[s];
    const int a = g.sub_activity;
    for (auto f : g.sub_activity_node) expect[o_sub + a * 630 + f] += 1;
    for (int i = 0; i < 3; ++i) {
      const int l = g.affordances[i];
      for (auto f : g.object_node[i]) expect[o_obj + l * 180 + f] += 1;
      for (auto f : g.object_sub_activity[i]) expect[o_os + (l * 10 + a) * 400 + f] += 1;
      for (int j = 0; j < 3; ++j)
        if (j != i)
          for (auto f : g.object_object[i][j])
            expect[o_oo + (l * 12 + g.affordances[j]) * 200 + f] += 1;
      if (s > 0)
        for (auto f : v.temporal[s - 1].object[i])
          expect[o_to + (v.segments[s - 1].affordances[i] * 12 + l) * 40 + f] += 1;
    }
    if (s > 0)
      for (auto f : v.temporal[s - 1].sub_activity)
        expect[o_ts + (v.segments[s - 1].sub_activity * 10 + a) * 160 + f] += 1;
  }
  ASSERT_EQ(psi.index.size(), expect.size());
  std::size_t k = 0;
  for (const auto& [i, x] : expect) {
    EXPECT_EQ(psi.index[k], i);
    EXPECT_EQ(psi.value[k], x);
    ++k;
  }
}

TEST(FeatureMap, FractionalOfIntegralEqualsIntegral) {
  std::mt19937 rng(3);
  const dataset::Video v = testing::synthetic_video(rng, 2, 5);
  for (const auto& o : {ModelOptions::full(), ModelOptions::object_only(),
                        ModelOptions::sub_activity_only(), ModelOptions::no_temporal()}) {
    const FeatureMap fm(dataset::FeatureLayout{}, o);
    const Labeling y = truth_of(v);
    const auto a = fm.psi(v, y);
    const auto b = fm.psi(v, to_fractional(build_graph(v, o), y));
    EXPECT_EQ(a.index, b.index) << o.name();
    EXPECT_EQ(a.value, b.value) << o.name();
  }
}

TEST(FeatureMap, BadVideoIsAnErrorNamingIt) {
  std::mt19937 rng(1);
  dataset::Video v = testing::synthetic_video(rng, 2, 3);
  v.id = "0123456789";
  v.segments[1].object_node[0].push_back(180);   // out of the 180-bit block
  const FeatureMap fm(dataset::FeatureLayout{}, ModelOptions::full());
  try {
    fm.psi(v, truth_of(v));
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("0123456789"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("segment 1"), std::string::npos) << e.what();
  }
  v = testing::synthetic_video(rng, 2, 3);
  v.temporal.pop_back();
  EXPECT_THROW(fm.psi(v, truth_of(v)), std::invalid_argument);
}

TEST(Loss, SpecNormalisation) {
  std::mt19937 rng(5);
  const dataset::Video v = testing::synthetic_video(rng, 4, 3);
  const Labeling t = truth_of(v);
  EXPECT_DOUBLE_EQ(loss(v, t, t), 0.0);
  Labeling p = t;
  p.sub_activity[1] = (t.sub_activity[1] + 1) % 10;
  EXPECT_NEAR(loss(v, t, p), 0.2, 1e-12);
  p.affordance[2][3] = (t.affordance[2][3] + 1) % 12;
  EXPECT_NEAR(loss(v, t, p), 0.2 + 2.0 / (12 * 4), 1e-12);
  Labeling skip = t;   // unlabelled truth is skipped
  skip.sub_activity[1] = -1;
  EXPECT_NEAR(loss(v, skip, p), 2.0 / (12 * 4), 1e-12);
  // fractional: the same numbers on the 0/1 relaxation, and a half-half node
  const Graph g = build_graph(v, ModelOptions::full());
  FractionalLabeling f = to_fractional(g, p);
  EXPECT_NEAR(loss(v, t, f), 0.2 + 2.0 / (12 * 4), 1e-12);
  f = to_fractional(g, t);
  const int u = g.sub_activity_node[0];
  f.node[u][t.sub_activity[0]] = 0.5;
  f.node[u][(t.sub_activity[0] + 1) % 10] = 0.5;
  EXPECT_NEAR(loss(v, t, f), 0.1, 1e-12);
  // ablation: truth_of with options hides node kinds the model lacks
  const Labeling so = truth_of(v, ModelOptions::sub_activity_only());
  EXPECT_EQ(so.affordance[0][0], -1);
  EXPECT_EQ(so.sub_activity[0], t.sub_activity[0]);
}

}  // namespace
}  // namespace afford::mrf
