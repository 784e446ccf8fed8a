// afford_test_support::data (README.md): an MRF model with random weights for `layout`. Any
// weights serve tests that compare two ways of labeling (streamed and offline, wire and memory):
// they must agree whatever the weights.
#pragma once

#include <random>

#include "afford_learning/model/model_file.hpp"
#include "afford_mrf/feature_map.hpp"

namespace afford::test_support {

inline learning::MrfModel random_model(const dataset::FeatureLayout& layout, unsigned seed,
                                       mrf::ModelOptions options = mrf::ModelOptions::full()) {
  learning::MrfModel m;
  m.layout = layout;
  m.options = options;
  m.segmentation = "synthetic";
  std::mt19937 rng(seed);
  std::normal_distribution<double> g(0.0, 1.0);
  m.w.resize(mrf::FeatureMap(layout, options).dimension());
  for (auto& x : m.w) x = g(rng);
  return m;
}

}  // namespace afford::test_support
