// The 4-fold protocol on synthetic videos (tell-tale features make the labels learnable) and on
// the real ground-truth features when they are present (the max-class row: numbers of the data
// README).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <set>

#include <afford_test_support/cad120.hpp>
#include <afford_test_support/temp_dir.hpp>

#include "afford_dataset/dataset.hpp"
#include "afford_evaluation/protocol.hpp"
#include "afford_learning/model/cross_subject.hpp"
#include "afford_learning/model/model_file.hpp"
#include "afford_learning/model/model_training.hpp"
#include "afford_learning/model/node_classifier.hpp"
#include "afford_test_support/synthetic_videos.hpp"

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

// Fold 1 alone of the synthetic protocol, its models kept in `models`.
ProtocolOptions fold1_options(const std::filesystem::path& models) {
  ProtocolOptions opt;
  opt.train.ssvm.C = 10.0;
  opt.train.jobs = 2;
  opt.only_fold = 0;
  opt.models_dir = models;
  return opt;
}

}  // namespace

TEST(Protocol, RowsAndSelection) {
  const auto rows = paper_rows();
  ASSERT_EQ(rows.size(), 8u);
  EXPECT_EQ(rows.front().name, "max class");
  EXPECT_EQ(rows.back().name, "full model");
  EXPECT_EQ(select_rows("full,max_class").size(), 2u);
  EXPECT_THROW(select_rows("full,bogus"), std::invalid_argument);
  // The rows beyond the paper are chosen by name; "all" stays the paper's table.
  EXPECT_EQ(select_rows("all").size(), 8u);
  const auto beyond = select_rows("full,full_exact,full_exact_all");
  ASSERT_EQ(beyond.size(), 3u);
  EXPECT_EQ(beyond[0].oracle, "");
  EXPECT_EQ(beyond[1].oracle, "exact");
  EXPECT_EQ(beyond[1].name, "full model, exact oracle");
  EXPECT_FALSE(beyond[1].all_training_videos);
  EXPECT_EQ(beyond[2].oracle, "exact");
  EXPECT_TRUE(beyond[2].all_training_videos);
}

TEST(Protocol, AllVideosRowTrainsItsSsvmsOnTheCvfoldFilesToo) {
  auto data = learning::synthetic::make_dataset(24, 17, 0.1);
  const auto folds = synthetic_folds(data);
  afford::testing::TempDir dir;
  ProtocolOptions opt = fold1_options(dir.path);  // the default activity training: cross-subject
  const auto r = evaluate_row(data, folds, select_rows("full_exact_all")[0], opt);
  ASSERT_EQ(r.folds.size(), 1u);
  EXPECT_GE(r.folds[0].scores[kSubActivity]->micro_p, 0.85);
  const auto all = learning::load_model(dir.path / "full_exact_all_fold1.model");
  EXPECT_EQ(all.oracle, "exact");
  // Subjects 2-4: 4 fold + 2 cvfold videos each.
  EXPECT_EQ(all.training_videos.size(), 18u);
  EXPECT_FALSE(opt.train.include_cvfold);  // the caller's options are left as they were
  opt.train.activity = learning::ActivityTraining::CvFold;
  evaluate_row(data, folds, select_rows("full_exact")[0], opt);
  EXPECT_EQ(learning::load_model(dir.path / "full_exact_fold1.model").training_videos.size(), 12u);
}

TEST(Protocol, ExactOracleRowTrainsItsSsvmsWithTheExactEngine) {
  auto data = learning::synthetic::make_dataset(24, 17, 0.1);
  const auto folds = synthetic_folds(data);
  afford::testing::TempDir dir;
  ProtocolOptions opt = fold1_options(dir.path);
  opt.train.activity = learning::ActivityTraining::CvFold;
  const auto row = select_rows("full_exact")[0];
  const auto r = evaluate_row(data, folds, row, opt);
  ASSERT_EQ(r.folds.size(), 1u);
  EXPECT_EQ(r.key, "full_exact");
  EXPECT_GE(r.folds[0].scores[kSubActivity]->micro_p, 0.85);
  EXPECT_EQ(learning::load_model(dir.path / "full_exact_fold1.model").oracle, "exact");
  // The options' oracle is the caller's: the row overrides it for itself only.
  EXPECT_EQ(opt.train.ssvm.oracle, "qpbo");
  evaluate_row(data, folds, select_rows("full")[0], opt);
  EXPECT_EQ(learning::load_model(dir.path / "full_fold1.model").oracle, "qpbo");
}

TEST(Protocol, FullModelLearnsSyntheticLabels) {
  // Few noise bits: the tell-tale bits decide, so the labels generalise to the test subject.
  auto data = learning::synthetic::make_dataset(24, 17, 0.1);
  const auto folds = synthetic_folds(data);
  ProtocolOptions opt;
  opt.train.ssvm.C = 10.0;
  opt.train.jobs = 2;
  opt.train.activity = learning::ActivityTraining::CvFold;
  const auto full = evaluate_row(data, folds, select_rows("full")[0], opt);
  ASSERT_EQ(full.folds.size(), 4u);
  for (const auto& f : full.folds) {
    ASSERT_TRUE(f.scores[kAffordance] && f.scores[kSubActivity] && f.scores[kHighLevel]);
    // Chance is 1/12 and 1/10; a few test labels are rare in 16 training videos.
    EXPECT_GE(f.scores[kAffordance]->micro_p, 0.85);
    EXPECT_GE(f.scores[kSubActivity]->micro_p, 0.85);
    EXPECT_GE(f.segmental_f1[2], 0.8);
    EXPECT_TRUE(f.converged);
    // The true-label reference is measured for every row with an activity classifier.
    EXPECT_GE(f.high_level_truth_reference, 0.0);
    EXPECT_LE(f.high_level_truth_reference, 1.0);
  }
  const auto object_only = evaluate_row(data, folds, select_rows("object_only")[0], opt);
  EXPECT_TRUE(object_only.has(kAffordance));
  EXPECT_FALSE(object_only.has(kSubActivity));
  EXPECT_EQ(evaluate_row(data, folds, select_rows("max_class")[0], opt).folds[0].high_level_truth_reference, -1);
}

TEST(Protocol, TrueLabelRowsAreTheTrainingSubjectsVideosInTheRowsNodeKinds) {
  const auto data = learning::synthetic::make_dataset(24, 17, 0.1);
  const auto folds = synthetic_folds(data);
  const auto rows = learning::truth_examples(data, folds, {1, 2, 3}, mrf::ModelOptions::object_only());
  ASSERT_EQ(rows.size(), 18u);  // 3 subjects x 6 videos, the test subject's none
  std::set<std::string> test_ids;
  for (const auto& id : folds.folds[0].test()) test_ids.insert(id);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const auto* v = data.find(i % 6 < 4 ? folds.folds[1 + i / 6].fold[i % 6] : folds.folds[1 + i / 6].cvfold[i % 6 - 4]);
    ASSERT_NE(v, nullptr);
    EXPECT_EQ(test_ids.count(v->id), 0u);
    EXPECT_EQ(rows[i].activity, v->activity);
    EXPECT_EQ(rows[i].group, v->subject);
    ASSERT_EQ(rows[i].affordance.size(), v->segments.size());
    for (std::size_t s = 0; s < v->segments.size(); ++s) {
      EXPECT_EQ(rows[i].sub_activity[s], dataset::kUnlabeled);  // object-only: no sub-activity nodes
      for (int o = 0; o < v->num_objects; ++o) EXPECT_EQ(rows[i].affordance[s][o], v->segments[s].affordances[o]);
    }
  }
  EXPECT_THROW(learning::truth_examples(data, folds, {4}, mrf::ModelOptions::full()), std::invalid_argument);
}

TEST(Protocol, CrossSubjectActivityTrainingNeverSeesTheSubjectItLabelsOrTheTestSubject) {
  auto data = learning::synthetic::make_dataset(24, 23, 0.1);
  for (std::size_t i = 0; i < data.videos.size(); ++i) data.videos[i].subject = static_cast<int>(i / 6) + 1;
  const auto folds = synthetic_folds(data);
  learning::TrainOptions to;
  to.ssvm.C = 10.0;
  to.jobs = 2;
  learning::InnerModels inner(data, folds, mrf::ModelOptions::full(), to, "synthetic");
  auto ids_of = [&](int k) {
    std::set<std::string> ids(folds.folds[k].fold.begin(), folds.folds[k].fold.end());
    ids.insert(folds.folds[k].cvfold.begin(), folds.folds[k].cvfold.end());
    return ids;
  };
  // Outer fold 1 (index 0) is the test subject: training folds 1, 2, 3.
  const std::vector<int> training = {1, 2, 3};
  const auto rows = learning::cross_subject_examples(inner, training, "exact", 2);
  std::map<int, int> per_subject;
  for (const auto& r : rows) ++per_subject[r.group];
  EXPECT_EQ(per_subject, (std::map<int, int>{{2, 6}, {3, 6}, {4, 6}}));  // every training video, once
  EXPECT_EQ(inner.trained(), 3);
  for (int j : training) {
    std::vector<int> others;
    for (int o : training)
      if (o != j) others.push_back(o);
    const auto& m = inner.model(others);
    const std::set<std::string> seen(m.training_videos.begin(), m.training_videos.end());
    EXPECT_EQ(seen.size(), 8u);  // the two other subjects' fold files
    for (int excluded : {0, j})
      for (const auto& id : ids_of(excluded)) EXPECT_EQ(seen.count(id), 0u) << "fold " << excluded + 1;
  }
  // Outer fold 2: the pair {3, 4} is shared with outer fold 1; two new pairs.
  learning::cross_subject_examples(inner, {0, 2, 3}, "exact", 2);
  EXPECT_EQ(inner.trained(), 5);
  EXPECT_THROW(learning::cross_subject_examples(inner, {2}, "exact", 2), std::invalid_argument);
  EXPECT_THROW(learning::parse_activity_training("cross"), std::invalid_argument);
  EXPECT_EQ(learning::parse_activity_training(learning::to_string(learning::ActivityTraining::CrossSubjectAndCvFold)),
            learning::ActivityTraining::CrossSubjectAndCvFold);

  // train_model with the shared inner SSVMs: the pairs of outer folds 1 and 2 are reused, and the
  // model is the one a private cache gives.
  const auto shared = learning::train_model(data, folds, {1, 2, 3}, mrf::ModelOptions::full(), to, "synthetic", &inner);
  EXPECT_EQ(inner.trained(), 5);
  const auto own = learning::train_model(data, folds, {1, 2, 3}, mrf::ModelOptions::full(), to, "synthetic");
  ASSERT_TRUE(shared.activity && own.activity);
  EXPECT_EQ(shared.w, own.w);
  EXPECT_EQ(shared.activity->svm.weights(), own.activity->svm.weights());
  auto other = to;
  other.ssvm.C = 1.0;
  EXPECT_THROW(learning::train_model(data, folds, {1, 2, 3}, mrf::ModelOptions::full(), other, "synthetic", &inner),
               std::invalid_argument);

  // The protocol with cross-subject activity training (the default): every fold has a
  // high-level score.
  ProtocolOptions opt;
  opt.train.ssvm.C = 10.0;
  opt.train.jobs = 2;
  ASSERT_EQ(opt.train.activity, learning::ActivityTraining::CrossSubjectAndCvFold);
  const auto full = evaluate_row(data, folds, select_rows("full")[0], opt);
  ASSERT_EQ(full.folds.size(), 4u);
  for (const auto& f : full.folds) {
    ASSERT_TRUE(f.scores[kHighLevel]);
    EXPECT_GT(f.activity_C, 0.0);
  }
}

TEST(Protocol, TunedNodeClassifiersLearnSyntheticNodeLabels) {
  // The node labels of the synthetic videos are carried by tell-tale node bits, so per-node SVMs
  // learn them; the C of each must come from the grid, chosen on the training subjects.
  auto data = learning::synthetic::make_dataset(24, 31, 0.1);
  for (std::size_t i = 0; i < data.videos.size(); ++i) data.videos[i].subject = static_cast<int>(i / 6) + 1;
  const auto folds = synthetic_folds(data);
  ProtocolOptions opt;
  opt.train.jobs = 2;
  opt.train.activity = learning::ActivityTraining::CrossSubjectAndCvFold;
  const auto row = select_rows("nodes_only_tuned");
  ASSERT_EQ(row.size(), 1u);
  ASSERT_EQ(row[0].method, Method::NodeClassifiers);
  const auto r = evaluate_row(data, folds, row[0], opt);
  ASSERT_EQ(r.folds.size(), 4u);
  const std::vector<double> grid = learning::NodeClassifierOptions{}.C_grid;
  for (const auto& f : r.folds) {
    ASSERT_TRUE(f.scores[kAffordance] && f.scores[kSubActivity] && f.scores[kHighLevel]);
    // Chance is 1/12 and 1/10. Only ~36 sub-activity examples for 10 classes train each fold
    // (the structured SVM above also has the object nodes' evidence through its edges).
    EXPECT_GE(f.scores[kAffordance]->micro_p, 0.8);
    EXPECT_GE(f.scores[kSubActivity]->micro_p, 0.6);
    for (double C : f.node_C) EXPECT_NE(std::find(grid.begin(), grid.end(), C), grid.end()) << C;
    EXPECT_TRUE(f.converged);
    EXPECT_GT(f.activity_C, 0.0);
  }
}

TEST(Protocol, NodeClassifiersReportAnIterationCap) {
  auto data = learning::synthetic::make_dataset(12, 9, 0.1);
  std::vector<const dataset::Video*> videos;
  for (std::size_t i = 0; i < data.videos.size(); ++i) {
    data.videos[i].subject = static_cast<int>(i % 2) + 1;
    videos.push_back(&data.videos[i]);
  }
  learning::NodeClassifierOptions capped;
  capped.C_grid = {10.0};
  capped.max_iterations = 2;
  EXPECT_FALSE(learning::train_node_classifiers(videos, data.layout, capped).converged);
  capped.max_iterations = 20000;
  EXPECT_TRUE(learning::train_node_classifiers(videos, data.layout, capped).converged);
}

TEST(Protocol, NodeClassifiersNeedTwoSubjectsAndLabels) {
  auto data = learning::synthetic::make_dataset(6, 5, 0.1);
  std::vector<const dataset::Video*> videos;
  for (auto& v : data.videos) {
    v.subject = 1;
    videos.push_back(&v);
  }
  try {
    learning::train_node_classifiers(videos, data.layout);
    ADD_FAILURE() << "one subject accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("fewer than two subjects"), std::string::npos) << e.what();
  }
  for (auto& v : data.videos)
    for (auto& s : v.segments) s.sub_activity = dataset::kUnlabeled;
  data.videos[0].subject = 3;
  try {
    learning::train_node_classifiers(videos, data.layout);
    ADD_FAILURE() << "no labelled sub-activity accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("no labelled sub-activity"), std::string::npos) << e.what();
  }
}

TEST(Protocol, MaxClassOnRealGroundTruthFeatures) {
  AFFORD_REQUIRE_CAD120(mat, "features/groundtruth/CAD120.mat");
  AFFORD_REQUIRE_CAD120(folds_dir, "folds");
  const auto data = dataset::read_features(mat);
  const auto folds = dataset::read_folds(folds_dir, data);
  const ProtocolOptions defaults;
  const auto r = evaluate_row(data, folds, select_rows("max_class")[0], defaults);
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
