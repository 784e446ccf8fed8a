// The high-level activity features and classifier.
#include <gtest/gtest.h>

#include <random>

#include "afford_dataset/labels.hpp"
#include "afford_learning/activity_classifier.hpp"

using namespace afford;
using namespace afford::learning;

TEST(ActivityFeatures, NormalisedHistogramsAndOcclusion) {
  // 4 segments: sub-activities 0, 0, 3, -1 (no prediction); 2 objects: affordances.
  const auto f = activity_features({0, 0, 3, -1}, {{1, 2}, {1, 1}, {-1, 2}, {5, 1}},
                                   {0.5, 0.25, 0, 0, 0, 0, 0, 0, 0, 1});
  ASSERT_EQ(static_cast<int>(f.size()), 32);
  EXPECT_DOUBLE_EQ(f[0], 0.5);   // 2 of 4 segments
  EXPECT_DOUBLE_EQ(f[3], 0.25);
  const int A = dataset::kNumSubActivities;
  EXPECT_DOUBLE_EQ(f[A + 1], 4.0 / 8.0);  // 4 of 8 object-segments
  EXPECT_DOUBLE_EQ(f[A + 2], 2.0 / 8.0);
  EXPECT_DOUBLE_EQ(f[A + 5], 1.0 / 8.0);
  EXPECT_DOUBLE_EQ(f[A + 12], 0.5);
  EXPECT_DOUBLE_EQ(f[A + 12 + 9], 1.0);
  // No occlusion data: zeros.
  EXPECT_DOUBLE_EQ(activity_features({0}, {{0}}, {})[A + 12], 0.0);
}

TEST(ActivityClassifier, LearnsSeparableActivitiesAndPicksCByLeaveOneOut) {
  // Each activity has its own dominant sub-activity bin plus noise.
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> noise(0.0, 0.3);
  std::vector<std::vector<double>> x;
  std::vector<int> y;
  for (int i = 0; i < 40; ++i) {
    std::vector<double> f(activity_feature_count());
    for (auto& v : f) v = noise(rng);
    f[i % dataset::kNumActivities] += 1.0;
    x.push_back(f);
    y.push_back(i % dataset::kNumActivities);
  }
  const auto clf = train_activity_classifier(x, y);
  EXPECT_GE(clf.loo_accuracy, 0.9);
  int correct = 0;
  for (std::size_t i = 0; i < x.size(); ++i) correct += clf.predict(x[i]) == y[i];
  EXPECT_EQ(correct, 40);
  EXPECT_THROW(train_activity_classifier({}, {}), std::invalid_argument);
}
