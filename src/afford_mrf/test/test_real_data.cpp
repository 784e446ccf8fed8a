// Psi on the real CAD-120 features: ones per block for the true labeling of sample videos, counted
// from the videos' sparse features independently of FeatureMap, and .mat vs text format.
#include <gtest/gtest.h>

#include <afford_test_support/cad120.hpp>
#include <filesystem>
#include <random>

#include "afford_dataset/mat_file.hpp"
#include "afford_dataset/text_format.hpp"
#include "afford_mrf/feature_map.hpp"

namespace afford::mrf {
namespace {

const dataset::Dataset& groundtruth(const std::filesystem::path& mat) {
  static const dataset::Dataset ds = dataset::read_mat(mat);
  return ds;
}

struct BlockSums { double object = 0, sub = 0, oo = 0, os = 0, to = 0, ts = 0; };

BlockSums sums_of(const SparseVector& psi, const BlockOffsets& o) {
  BlockSums b;
  for (std::size_t k = 0; k < psi.index.size(); ++k) {
    const int i = psi.index[k];
    const double v = psi.value[k];
    if (i < o.sub_activity_node) b.object += v;
    else if (i < o.object_object) b.sub += v;
    else if (i < o.object_sub_activity) b.oo += v;
    else if (i < o.temporal_object) b.os += v;
    else if (i < o.temporal_sub_activity) b.to += v;
    else b.ts += v;
  }
  return b;
}

TEST(RealData, TrueLabelingHasTheExpectedOnesPerBlock) {
  AFFORD_REQUIRE_CAD120(mat, "features/groundtruth/CAD120.mat");
  const auto& ds = groundtruth(mat);
  ASSERT_EQ(ds.videos.size(), 125u);   // data README
  const FeatureMap fm(ds.layout, ModelOptions::full());
  ASSERT_EQ(fm.dimension(), 107020);
  int checked = 0;
  for (int n = 1; n <= 5; ++n) {   // one sample video per object count
    const dataset::Video* v = nullptr;
    for (const auto& c : ds.videos)
      if (c.num_objects == n && c.segments.size() > 1) {
        v = &c;
        break;
      }
    ASSERT_NE(v, nullptr) << n;
    BlockSums e;
    for (std::size_t s = 0; s < v->segments.size(); ++s) {
      const auto& g = v->segments[s];
      e.sub += static_cast<double>(g.sub_activity_node.size());
      for (int i = 0; i < n; ++i) {
        e.object += static_cast<double>(g.object_node[i].size());
        e.os += static_cast<double>(g.object_sub_activity[i].size());
        for (int j = 0; j < n; ++j)
          if (i != j) e.oo += static_cast<double>(g.object_object[i][j].size());
        if (s > 0) e.to += static_cast<double>(v->temporal[s - 1].object[i].size());
      }
      if (s > 0) e.ts += static_cast<double>(v->temporal[s - 1].sub_activity.size());
    }
    const BlockSums b = sums_of(fm.psi(*v, truth_of(*v)), fm.offsets());
    EXPECT_EQ(b.object, e.object) << v->id;
    EXPECT_EQ(b.sub, e.sub) << v->id;
    EXPECT_EQ(b.oo, e.oo) << v->id;
    EXPECT_EQ(b.os, e.os) << v->id;
    EXPECT_EQ(b.to, e.to) << v->id;
    EXPECT_EQ(b.ts, e.ts) << v->id;
    EXPECT_GT(e.object * e.sub * e.os * e.to * e.ts, 0) << v->id << ": a block is empty";
    if (n > 1) {
      EXPECT_GT(e.oo, 0) << v->id;
    }
    ++checked;
  }
  EXPECT_EQ(checked, 5);
}

TEST(RealData, MatAndTextFormatGiveTheSamePsi) {
  AFFORD_REQUIRE_CAD120(mat, "features/groundtruth/CAD120.mat");
  const auto& ds = groundtruth(mat);
  dataset::Dataset some;
  some.layout = ds.layout;
  for (const auto& v : ds.videos)   // one video per object count
    if (static_cast<int>(some.videos.size()) < v.num_objects) some.videos.push_back(v);
  ASSERT_EQ(some.videos.size(), 5u);
  const auto dir = std::filesystem::temp_directory_path() /
                   ("afford_mrf_text_" + std::to_string(std::random_device{}()));
  dataset::write_text_format(some, dir);
  const dataset::Dataset back = dataset::read_text_format(dir);
  std::filesystem::remove_all(dir);
  const FeatureMap fm(ds.layout, ModelOptions::full());
  std::mt19937 rng(3);
  ASSERT_EQ(back.videos.size(), some.videos.size());
  for (const auto& v : some.videos) {
    const dataset::Video* t = back.find(v.id);
    ASSERT_NE(t, nullptr) << v.id;
    const Labeling y = truth_of(v);
    const auto a = fm.psi(v, y), b = fm.psi(*t, truth_of(*t));
    EXPECT_EQ(a.index, b.index) << v.id;
    EXPECT_EQ(a.value, b.value) << v.id;
    // and for another labeling than the truth
    Labeling r = y;
    std::uniform_int_distribution<int> aff(0, 11), act(0, 9);
    for (auto& x : r.sub_activity) x = act(rng);
    for (auto& seg : r.affordance) for (auto& x : seg) x = aff(rng);
    EXPECT_EQ(fm.psi(v, r).index, fm.psi(*t, r).index) << v.id;
  }
}

}  // namespace
}  // namespace afford::mrf
