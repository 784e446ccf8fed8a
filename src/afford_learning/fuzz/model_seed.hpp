// The model fuzz_model_folder puts beside its manifests and afford_fuzz_seeds writes the seed
// folders of: small, deterministic, with a high-level activity classifier.
#pragma once

#include "afford_learning/model/model_file.hpp"
#include "afford_test_support/random_model.hpp"
#include "afford_test_support/synthetic_videos.hpp"

namespace afford::fuzz {

inline learning::MrfModel seed_model() {
  auto model = test_support::random_model(learning::synthetic::small_layout(), 17);
  model.training_videos = {"0100000001", "0100000002"};
  return model;
}

}  // namespace afford::fuzz
