#include "afford_learning/activity_classifier.hpp"

#include <stdexcept>

#include "afford_dataset/labels.hpp"

namespace afford::learning {

int activity_feature_count() {
  return dataset::kNumSubActivities + dataset::kNumAffordances + kOcclusionChunks;
}

std::vector<double> activity_features(const std::vector<int>& sub_activity,
                                      const std::vector<std::vector<int>>& affordance,
                                      const std::vector<double>& occlusion) {
  std::vector<double> f(activity_feature_count(), 0.0);
  if (!sub_activity.empty())
    for (int a : sub_activity)
      if (a >= 0 && a < dataset::kNumSubActivities) f[a] += 1.0 / sub_activity.size();
  std::size_t object_segments = 0;
  for (const auto& seg : affordance) object_segments += seg.size();
  for (const auto& seg : affordance)
    for (int a : seg)
      if (a >= 0 && a < dataset::kNumAffordances)
        f[dataset::kNumSubActivities + a] += 1.0 / object_segments;
  const int base = dataset::kNumSubActivities + dataset::kNumAffordances;
  for (int c = 0; c < kOcclusionChunks && c < static_cast<int>(occlusion.size()); ++c)
    f[base + c] = occlusion[c];
  return f;
}

ActivityClassifier train_activity_classifier(const std::vector<std::vector<double>>& x,
                                             const std::vector<int>& y,
                                             const ActivityTrainingOptions& options) {
  if (x.empty()) throw std::invalid_argument("train_activity_classifier: no training videos");
  if (options.C_grid.empty()) throw std::invalid_argument("train_activity_classifier: empty C grid");
  CuttingPlaneOptions cp;
  cp.epsilon = options.epsilon;
  cp.jobs = 1;  // tiny problems: threads cost more than they bring
  ActivityClassifier best;
  best.loo_accuracy = -1;
  const int n = static_cast<int>(x.size());
  for (double C : options.C_grid) {
    cp.C = C;
    int correct = 0;
    for (int held = 0; held < n && n > 1; ++held) {
      std::vector<std::vector<double>> xs;
      std::vector<int> ys;
      for (int i = 0; i < n; ++i)
        if (i != held) {
          xs.push_back(x[i]);
          ys.push_back(y[i]);
        }
      const auto svm = train_multiclass(xs, ys, dataset::kNumActivities, cp);
      correct += svm.predict(x[held]) == y[held];
    }
    const double acc = n > 1 ? static_cast<double>(correct) / n : 0.0;
    if (acc > best.loo_accuracy) {
      best.loo_accuracy = acc;
      best.C = C;
    }
  }
  cp.C = best.C;
  best.svm = train_multiclass(x, y, dataset::kNumActivities, cp);
  return best;
}

}  // namespace afford::learning
