// afford_test_support::data (README.md): a model whose activity classifier is trained on the
// truth of `data` (MRF weights zero), for tests of the activity stage; random_occlusion() first
// gives the videos occlusion features the classifier can use (make_dataset leaves them 0).
#pragma once

#include <random>
#include <vector>

#include "afford_learning/model/activity_classifier.hpp"
#include "afford_learning/model/model_file.hpp"
#include "afford_mrf/feature_map.hpp"
#include "afford_mrf/labeling.hpp"

namespace afford::test_support {

inline void random_occlusion(dataset::Dataset& data, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (auto& v : data.videos)
    for (auto& o : v.occlusion) o = u(rng);
}

inline learning::MrfModel activity_model(const dataset::Dataset& data) {
  std::vector<learning::ActivityExample> train;
  for (const auto& v : data.videos) {
    const auto t = mrf::truth_of(v);
    train.push_back({t.sub_activity, t.affordance, v.occlusion, v.activity, v.subject});
  }
  learning::MrfModel model;
  model.layout = data.layout;
  model.options = mrf::ModelOptions::full();
  model.w.assign(mrf::FeatureMap(model.layout, model.options).dimension(), 0.0);
  learning::ActivityTrainingOptions o;
  o.C_grid = {1.0};
  model.activity = learning::train_activity_classifier(train, train, o);
  return model;
}

}  // namespace afford::test_support
