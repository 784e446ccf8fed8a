// The high-level activity features and classifier.
#include <gtest/gtest.h>

#include <random>

#include "afford_dataset/labels.hpp"
#include "afford_learning/model/activity_classifier.hpp"
#include "afford_learning/model/cross_subject.hpp"

using namespace afford;
using namespace afford::learning;

namespace {

constexpr int A = dataset::kNumSubActivities;
constexpr int F = dataset::kNumAffordances;

ActivityFeatureOptions plain() {  // whole-video fractions and the 10 occlusion chunks
  return ActivityFeatureOptions::parse("frac,occ=10");
}

}  // namespace

TEST(ActivityFeatures, NormalisedHistogramsAndOcclusion) {
  // 4 segments: sub-activities 0, 0, 3, -1 (no prediction); 2 objects: affordances.
  const auto f = activity_features({0, 0, 3, -1}, {{1, 2}, {1, 1}, {-1, 2}, {5, 1}},
                                   {0.5, 0.25, 0, 0, 0, 0, 0, 0, 0, 1}, plain());
  ASSERT_EQ(static_cast<int>(f.size()), 32);
  ASSERT_EQ(activity_feature_count(plain()), 32);
  EXPECT_DOUBLE_EQ(f[0], 0.5);   // 2 of 4 segments
  EXPECT_DOUBLE_EQ(f[3], 0.25);
  EXPECT_DOUBLE_EQ(f[A + 1], 4.0 / 8.0);  // 4 of 8 object-segments
  EXPECT_DOUBLE_EQ(f[A + 2], 2.0 / 8.0);
  EXPECT_DOUBLE_EQ(f[A + 5], 1.0 / 8.0);
  EXPECT_DOUBLE_EQ(f[A + F], 0.5);
  EXPECT_DOUBLE_EQ(f[A + F + 9], 1.0);
  // No occlusion data: zeros.
  EXPECT_DOUBLE_EQ(activity_features({0}, {{0}}, {}, plain())[A + F], 0.0);
}

TEST(ActivityFeatures, ChunksCountsBigramsPresenceOcclusionRunsSizes) {
  // 4 segments, 2 objects. Chunks of 2: segments {0, 1} and {2, 3}.
  const std::vector<int> sub = {0, 0, 3, 4};
  const std::vector<std::vector<int>> aff = {{1, 2}, {1, 1}, {2, 2}, {5, 1}};
  std::vector<double> occ(10);
  for (int i = 0; i < 10; ++i) occ[i] = i;
  const auto o = ActivityFeatureOptions::parse("frac,counts,chunks=2,bigrams,presence,occ=5,sizes");
  const auto f = activity_features(sub, aff, occ, o);
  ASSERT_EQ(static_cast<int>(f.size()), activity_feature_count(o));
  ASSERT_EQ(f.size(), 3u * (A + F) + (A + F) + A * A + F + 5 + 2);
  const int chunk1 = A + F, chunk2 = 2 * (A + F), counts = 3 * (A + F), bigrams = counts + A + F;
  EXPECT_DOUBLE_EQ(f[chunk1 + 0], 1.0);      // first half: only sub-activity 0
  EXPECT_DOUBLE_EQ(f[chunk1 + 3], 0.0);
  EXPECT_DOUBLE_EQ(f[chunk2 + 3], 0.5);      // second half: 3 and 4
  EXPECT_DOUBLE_EQ(f[chunk2 + A + 2], 0.5);  // 2 of its 4 object-segments are 2
  EXPECT_DOUBLE_EQ(f[counts + 0], 2.0);      // raw counts
  EXPECT_DOUBLE_EQ(f[counts + A + 1], 4.0);
  EXPECT_DOUBLE_EQ(f[bigrams + 0 * A + 0], 1.0 / 3);  // 0->0, 0->3, 3->4 of 3 transitions
  EXPECT_DOUBLE_EQ(f[bigrams + 0 * A + 3], 1.0 / 3);
  EXPECT_DOUBLE_EQ(f[bigrams + 3 * A + 4], 1.0 / 3);
  EXPECT_DOUBLE_EQ(f[bigrams + 4 * A + 3], 0.0);      // order matters
  const int presence = bigrams + A * A;
  EXPECT_DOUBLE_EQ(f[presence + 1], 1.0);  // both objects are 1 at some point
  EXPECT_DOUBLE_EQ(f[presence + 5], 0.5);  // only object 0 is ever 5
  const int occlusion = presence + F;
  EXPECT_DOUBLE_EQ(f[occlusion + 0], 0.5);  // mean of chunks 0 and 1
  EXPECT_DOUBLE_EQ(f[occlusion + 4], 8.5);
  EXPECT_DOUBLE_EQ(f[occlusion + 5], 0.4);  // 4 segments / 10
  EXPECT_DOUBLE_EQ(f[occlusion + 6], 0.4);  // 2 objects / 5
}

TEST(ActivityFeatures, DescriptionRoundTripsAndBadOptionsAreRefused) {
  for (const char* d : {"frac,occ=10", "frac,counts,chunks=3,bigrams,presence,occ=2,sizes",
                        "counts,occ=0"}) {
    EXPECT_EQ(ActivityFeatureOptions::parse(d).describe(), d);
  }
  EXPECT_EQ(ActivityFeatureOptions{}.describe(),
            ActivityFeatureOptions::parse(ActivityFeatureOptions{}.describe()).describe());
  EXPECT_THROW(ActivityFeatureOptions::parse("frac,occ=3"), std::invalid_argument);  // 10 % 3
  EXPECT_THROW(ActivityFeatureOptions::parse("frac,chunks=x"), std::invalid_argument);
  EXPECT_THROW(ActivityFeatureOptions::parse("frac,trigrams"), std::invalid_argument);
  try {
    ActivityFeatureOptions::parse("frac,trigrams");
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("trigrams"), std::string::npos);
  }
}

TEST(ActivityFeatures, ChunksTellApartActivitiesWithTheSameHistogram) {
  // "stacking" = 0 then 1, "unstacking" = 1 then 0: identical histograms, opposite order.
  std::vector<std::vector<double>> whole, halves;
  std::vector<int> y;
  for (int i = 0; i < 20; ++i) {
    const int len = 2 + i % 3;
    std::vector<int> sub;
    for (int s = 0; s < 2 * len; ++s) sub.push_back((s < len) == (i % 2 == 0) ? 0 : 1);
    const std::vector<std::vector<int>> aff(sub.size(), std::vector<int>{0});
    whole.push_back(activity_features(sub, aff, {}, ActivityFeatureOptions::parse("frac")));
    halves.push_back(activity_features(sub, aff, {}, ActivityFeatureOptions::parse("frac,chunks=2")));
    y.push_back(i % 2);
  }
  EXPECT_EQ(whole[0], whole[1]);  // no whole-video feature can separate them
  const auto a = train_activity_classifier(whole, y);
  const auto b = train_activity_classifier(halves, y);
  EXPECT_LE(a.loo_accuracy, 0.5);
  EXPECT_DOUBLE_EQ(b.loo_accuracy, 1.0);
}

TEST(ActivityClassifier, ChoosesTheFeatureSetThatValidatesBest) {
  // The same two order-only activities, as labelled videos in 4 groups: of the candidates, only
  // the chunked histograms separate them, and the classifier keeps the set it was trained on.
  std::vector<ActivityExample> videos;
  for (int i = 0; i < 16; ++i) {
    const int len = 2 + i % 3;
    ActivityExample e;
    for (int s = 0; s < 2 * len; ++s) e.sub_activity.push_back((s < len) == (i % 2 == 0) ? 0 : 1);
    e.affordance.assign(e.sub_activity.size(), std::vector<int>{0});
    e.activity = i % 2;
    e.group = i % 4;
    videos.push_back(e);
  }
  ActivityTrainingOptions o;
  o.feature_candidates = {ActivityFeatureOptions::parse("frac"),
                          ActivityFeatureOptions::parse("frac,chunks=2")};
  const auto clf = train_activity_classifier(videos, videos, o);
  EXPECT_EQ(clf.features.describe(), "frac,chunks=2,occ=0");
  EXPECT_DOUBLE_EQ(clf.loo_accuracy, 1.0);
  for (const auto& e : videos) EXPECT_EQ(clf.classify(e.sub_activity, e.affordance, {}), e.activity);
  o.feature_candidates.clear();
  EXPECT_THROW(train_activity_classifier(videos, videos, o), std::invalid_argument);
}

namespace {

// 40 videos, activity i % 10 has its own dominant bin plus noise; feature 0 scaled by `scale`.
void separable(std::vector<std::vector<double>>& x, std::vector<int>& y, double scale = 1.0) {
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> noise(0.0, 0.3);
  for (int i = 0; i < 40; ++i) {
    std::vector<double> f(activity_feature_count(plain()));
    for (auto& v : f) v = noise(rng);
    f[i % dataset::kNumActivities] += 1.0;
    f[0] *= scale;
    x.push_back(f);
    y.push_back(i % dataset::kNumActivities);
  }
}

}  // namespace

TEST(ActivityClassifier, EveryFormulationLearnsSeparableActivities) {
  std::vector<std::vector<double>> x;
  std::vector<int> y;
  separable(x, y);
  for (auto mc : {Multiclass::CrammerSinger, Multiclass::OneVsRest})
    for (bool standardize : {false, true}) {
      ActivityTrainingOptions o;
      o.multiclass = mc;
      o.standardize = standardize;
      o.C_grid = {0.001, 0.1, 10.0, 100.0};
      std::vector<int> groups;  // 4 groups of 10 (leave-one-out would take long for OvR)
      for (std::size_t i = 0; i < x.size(); ++i) groups.push_back(static_cast<int>(i / 10));
      const auto clf = train_activity_classifier(x, y, o, groups);
      EXPECT_GE(clf.loo_accuracy, 0.9) << static_cast<int>(mc) << standardize;
      int correct = 0;
      for (std::size_t i = 0; i < x.size(); ++i) correct += clf.predict(x[i]) == y[i];
      EXPECT_EQ(correct, 40) << static_cast<int>(mc) << standardize;
    }
  EXPECT_THROW(train_activity_classifier(std::vector<std::vector<double>>{}, std::vector<int>{}),
               std::invalid_argument);
}

TEST(ActivityClassifier, StandardisedClassifierIgnoresTheScaleOfAFeature) {
  // Standardising first and folding the scaling into the weights: scaling a raw feature by 1000
  // scales its weight by 1/1000, the predictions stay the same.
  std::vector<std::vector<double>> x, xs;
  std::vector<int> y, ys;
  separable(x, y);
  separable(xs, ys, 1000.0);
  ActivityTrainingOptions o;
  o.standardize = true;
  const auto a = train_activity_svm(x, y, 1.0, o), b = train_activity_svm(xs, ys, 1.0, o);
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(0.0, 1.3);
  for (int t = 0; t < 200; ++t) {
    std::vector<double> f(x[0].size());
    for (auto& v : f) v = u(rng);
    auto g = f;
    g[0] *= 1000.0;
    EXPECT_EQ(a.predict(f), b.predict(g));
  }
}

TEST(ActivityClassifier, ChoosesCByLeaveOneGroupOutOnTheValidationRows) {
  std::vector<std::vector<double>> x;
  std::vector<int> y;
  separable(x, y);
  ActivitySet train, validation;
  for (std::size_t i = 0; i < x.size(); ++i) {
    train.add(x[i], y[i], static_cast<int>(i % 4));
    // Validation rows: the same videos with their dominant bin removed (harder than training).
    auto v = x[i];
    v[y[i]] -= 1.0;
    validation.add(v, y[i], static_cast<int>(i % 4));
  }
  ActivityTrainingOptions o;
  o.C_grid = {1.0};
  const auto clf = train_activity_classifier(train, validation, o);
  // The same figure by hand: per group, train on the other groups, score its validation rows.
  int right = 0;
  for (int g = 0; g < 4; ++g) {
    std::vector<std::vector<double>> xs;
    std::vector<int> ys;
    for (std::size_t i = 0; i < x.size(); ++i)
      if (train.group[i] != g) {
        xs.push_back(x[i]);
        ys.push_back(y[i]);
      }
    const auto svm = train_activity_svm(xs, ys, 1.0, o);
    for (std::size_t i = 0; i < x.size(); ++i)
      if (validation.group[i] == g) right += svm.predict(validation.x[i]) == validation.y[i];
  }
  EXPECT_DOUBLE_EQ(clf.loo_accuracy, right / 40.0);
  EXPECT_LT(clf.loo_accuracy, 1.0);  // the validation rows are really the harder ones
  ActivitySet bad = train;
  bad.group.pop_back();
  EXPECT_THROW(train_activity_classifier(bad, validation, o), std::invalid_argument);
}

// The truth+cvfold mode of train_activity: its rows are the true-label rows and the cvfold
// predictions, C chosen on the predictions. With the cvfold rows of two activities only, the
// activity SVM cannot name a third; the true-label rows teach it.
TEST(ActivityTraining, TruthAndCvFoldModeLearnsFromTheTrueLabelRowsToo) {
  auto video = [](int activity, int subject) {
    ActivityExample e;
    e.sub_activity = {activity, activity, (activity + 1) % A};
    e.affordance = {{activity}, {activity}, {activity}};
    e.occlusion.assign(kOcclusionChunks, 0.0);
    e.activity = activity;
    e.group = subject;
    return e;
  };
  std::vector<ActivityExample> cvfold, truth;
  for (int subject = 1; subject <= 3; ++subject) {
    for (int a : {0, 1}) cvfold.push_back(video(a, subject));
    for (int a : {0, 1, 2}) truth.push_back(video(a, subject));
  }
  const auto test = video(2, 4);
  const auto with = train_activity(ActivityTraining::TruthAndCvFold, {}, cvfold, truth);
  EXPECT_EQ(with.classify(test.sub_activity, test.affordance, test.occlusion), 2);
  // The other modes ignore the true-label rows.
  const auto without = train_activity(ActivityTraining::CvFold, {}, cvfold, truth);
  EXPECT_NE(without.classify(test.sub_activity, test.affordance, test.occlusion), 2);
  const auto cross = train_activity(ActivityTraining::CrossSubject, cvfold, {}, truth);
  EXPECT_NE(cross.classify(test.sub_activity, test.affordance, test.occlusion), 2);
  EXPECT_EQ(parse_activity_training(to_string(ActivityTraining::TruthAndCvFold)), ActivityTraining::TruthAndCvFold);
  EXPECT_FALSE(uses_cross_subject_rows(ActivityTraining::TruthAndCvFold));
  EXPECT_TRUE(uses_cross_subject_rows(ActivityTraining::CrossSubjectAndCvFold));
}
