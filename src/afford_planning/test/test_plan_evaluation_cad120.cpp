// On the real CAD-120 files: feature slot k is object k of activityLabel.txt for every fold video
// (and a broken annotation is caught); with the true labels as predictions, one observation is
// right on its own video's truth and many are right on the object's truth (100 %), which checks
// the instance bookkeeping on every real video; observe_test_subjects refuses a model trained on
// its test subject.
#include <gtest/gtest.h>

#include "afford_dataset/dataset.hpp"
#include "afford_mrf/labeling.hpp"
#include "afford_planning/plan_evaluation.hpp"
#include "afford_test_support/cad120.hpp"

using namespace afford;
using namespace afford::planning;

namespace {

struct Real {
  dataset::Dataset data;
  dataset::Folds folds;
  dataset::LabelSet annotations;
  std::vector<const dataset::Video*> fold_videos() const {
    std::vector<const dataset::Video*> out;
    for (const auto& id : folds.all_ids()) out.push_back(data.find(id));
    return out;
  }
};

const Real& real() {
  static const Real r = [] {
    Real x;
    x.data = dataset::read_features(afford::testing::cad120_path("features/groundtruth"));
    x.folds = dataset::read_folds(afford::testing::cad120_path("folds"), x.data);
    x.annotations = dataset::read_label_files(afford::testing::cad120_path("annotations"));
    return x;
  }();
  return r;
}

#define REQUIRE_DATA()                                                  \
  AFFORD_REQUIRE_CAD120(mat_, "features/groundtruth/CAD120.mat");       \
  AFFORD_REQUIRE_CAD120(folds_, "folds");                               \
  AFFORD_REQUIRE_CAD120(annotations_, "annotations")

}  // namespace

TEST(PlanEvaluationCad120, FeatureSlotsAreActivityLabelObjects) {
  REQUIRE_DATA();
  const auto& r = real();
  const auto videos = r.fold_videos();
  ASSERT_EQ(videos.size(), 124u);
  for (const auto* v : videos) ASSERT_NE(v, nullptr);
  const auto problems = check_object_slots(videos, r.annotations);
  EXPECT_TRUE(problems.empty()) << problems.size() << " problems, first: " << problems.front();

  // The check can fail: swap two object columns of one multi-object video's labels.
  auto broken = r.annotations;
  for (auto& lv : broken.videos)
    if (lv.object_types.size() >= 2) {
      for (auto& s : lv.segments) std::swap(s.affordances[0], s.affordances[1]);
      const auto p = check_object_slots(videos, broken);
      ASSERT_FALSE(p.empty());
      EXPECT_NE(p.front().find(lv.id), std::string::npos) << p.front();
      break;
    }
  dataset::LabelSet empty;
  EXPECT_EQ(check_object_slots(videos, empty).size(), videos.size());
}

TEST(PlanEvaluationCad120, TrueLabelsAsPredictionsAreRightOnEveryInstance) {
  REQUIRE_DATA();
  const auto& r = real();
  std::vector<ObservedVideo> observed;
  std::size_t objects = 0;
  for (const auto* v : r.fold_videos()) {
    ObservedVideo o;
    o.video = v;
    o.object_types = r.annotations.find(v->id)->object_types;
    o.predicted = mrf::truth_of(*v);
    observed.push_back(o);
    objects += v->num_objects;
  }
  const auto e = evaluate_planning(observed);
  EXPECT_EQ(e.instances.size(), objects);
  const auto own = manipulation_table(e, TruthScope::Video).back();
  EXPECT_EQ(own.movement_single.right, own.movement_single.instances);
  EXPECT_EQ(own.constrained_single.right, own.constrained_single.instances);
  const auto object = manipulation_table(e, TruthScope::Object).back();
  EXPECT_EQ(object.movement_multi.right, object.movement_multi.instances);
  EXPECT_EQ(object.constrained_multi.right, object.constrained_multi.instances);
  EXPECT_GT(object.constrained_multi.instances, 0);
  // No activity scores: no video gets a task.
  for (const auto& d : e.videos) EXPECT_EQ(d.plan.reason, Reason::ActivityUnknown);
}

TEST(PlanEvaluationCad120, RefusesAModelTrainedOnItsTestSubject) {
  REQUIRE_DATA();
  const auto& r = real();
  std::vector<learning::MrfModel> models(4);
  models[2].training_videos = {r.folds.folds[2].cvfold.front()};
  try {
    observe_test_subjects(r.data, r.folds, r.annotations, models);
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("fold 3"), std::string::npos) << e.what();
  }
  EXPECT_THROW(observe_test_subjects(r.data, r.folds, r.annotations, {}), std::invalid_argument);
}
