// The 4-fold protocol on synthetic videos (tell-tale features make the labels learnable) and on
// the real ground-truth features when they are present (the max-class row: numbers of the data
// README).
#include <gtest/gtest.h>

#include <afford_testing/cad120.hpp>

#include "afford_dataset/dataset.hpp"
#include "afford_evaluation/protocol.hpp"
#include "afford_learning/testing/synthetic_videos.hpp"

using namespace afford;
using namespace afford::evaluation;

namespace {

// 4 subjects of 6 videos: 4 "fold" + 2 "cvfold" videos each.
dataset::Folds synthetic_folds(const dataset::Dataset& d) {
  dataset::Folds f;
  for (int k = 0; k < 4; ++k) {
    f.folds[k].subject = k + 1;
    for (int i = 0; i < 6; ++i) {
      const auto& id = d.videos[k * 6 + i].id;
      (i < 4 ? f.folds[k].fold : f.folds[k].cvfold).push_back(id);
    }
  }
  for (int k = 0; k < 4; ++k)
    for (int j = 0; j < 4; ++j)
      if (j != k) {
        auto& dst = f.folds[k];
        dst.train.insert(dst.train.end(), f.folds[j].fold.begin(), f.folds[j].fold.end());
        dst.held_out.insert(dst.held_out.end(), f.folds[j].cvfold.begin(), f.folds[j].cvfold.end());
      }
  return f;
}

}  // namespace

TEST(Protocol, RowsAndSelection) {
  const auto rows = paper_rows();
  ASSERT_EQ(rows.size(), 7u);
  EXPECT_EQ(rows.front().name, "max class");
  EXPECT_EQ(rows.back().name, "full model");
  EXPECT_EQ(select_rows("full,max_class").size(), 2u);
  EXPECT_THROW(select_rows("full,bogus"), std::invalid_argument);
}

TEST(Protocol, FullModelLearnsSyntheticLabels) {
  // Few noise bits: the tell-tale bits decide, so the labels generalise to the test subject.
  auto data = learning::synthetic::make_dataset(24, 17, 0.1);
  const auto folds = synthetic_folds(data);
  ProtocolOptions opt;
  opt.C = 10.0;
  opt.jobs = 2;
  const auto full = evaluate_row(data, folds, select_rows("full")[0], opt);
  ASSERT_EQ(full.folds.size(), 4u);
  for (const auto& f : full.folds) {
    ASSERT_TRUE(f.scores[kAffordance] && f.scores[kSubActivity] && f.scores[kHighLevel]);
    // Chance is 1/12 and 1/10; a few test labels are rare in 16 training videos.
    EXPECT_GE(f.scores[kAffordance]->micro_p, 0.85);
    EXPECT_GE(f.scores[kSubActivity]->micro_p, 0.85);
    EXPECT_GE(f.segmental_f1[2], 0.8);
    EXPECT_TRUE(f.converged);
  }
  const auto object_only = evaluate_row(data, folds, select_rows("object_only")[0], opt);
  EXPECT_TRUE(object_only.has(kAffordance));
  EXPECT_FALSE(object_only.has(kSubActivity));
}

TEST(Protocol, MaxClassOnRealGroundTruthFeatures) {
  AFFORD_REQUIRE_CAD120(mat, "features/groundtruth/CAD120.mat");
  AFFORD_REQUIRE_CAD120(folds_dir, "folds");
  const auto data = dataset::read_features(mat);
  const auto folds = dataset::read_folds(folds_dir, data);
  const auto r = evaluate_row(data, folds, select_rows("max_class")[0], ProtocolOptions{});
  ASSERT_EQ(r.folds.size(), 4u);
  for (const auto& f : r.folds) {
    // Data README: each subject has 4 making-cereal videos of 31, so max class is 4/31 when the
    // training subjects' most frequent activity is making cereal.
    EXPECT_NEAR(f.scores[kHighLevel]->micro_p, 4.0 / 31.0, 1e-12);
    // Every test node gets a prediction: micro P = micro R.
    EXPECT_DOUBLE_EQ(f.scores[kAffordance]->micro_p, f.scores[kAffordance]->micro_r);
    // 31 videos per subject, one label per video.
    EXPECT_EQ(f.confusion[kHighLevel].total(), 31);
  }
}
