// Training and using a complete model (SSVM weights + high-level activity classifier), shared by
// the evaluation protocol and the `afford train` / `afford label` verbs.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "afford_dataset/video.hpp"
#include "afford_learning/model_file.hpp"
#include "afford_mrf/labeling.hpp"
#include "afford_mrf/model_options.hpp"

namespace afford::learning {

struct TrainOptions {
  double C = 0.1, epsilon = 0.01;  // SPEC §5
  std::string oracle = "qpbo";     // loss-augmented inference (the paper's relaxation)
  std::string engine = "exact";    // MAP for labeling the held-out videos
  int max_iterations = 2000;
  int cache_size = 0;              // constraint cache per example (0 = plain SVMstruct -w 3)
  int jobs = 0;                    // 0 = all cores
  std::ostream* progress = nullptr;  // SSVM iterations
};

// Trains the SSVM on `train`; when `held_out` has videos with a known activity, labels them and
// trains the activity classifier on those predictions. Fills every field of the model file.
MrfModel train_model(const dataset::Dataset& data, const std::vector<const dataset::Video*>& train,
                     const std::vector<const dataset::Video*>& held_out,
                     const mrf::ModelOptions& options, const TrainOptions& train_options,
                     const std::string& segmentation);

// MAP labels of each video (every node present; -1 where the model has no such node), in
// parallel. Throws ModelError (via check_fits) if the model does not fit a video.
std::vector<mrf::Labeling> label_videos(const MrfModel& model,
                                        const std::vector<const dataset::Video*>& videos,
                                        const std::string& engine = "exact", int jobs = 0);

// `labels` resized to every node of the video, -1 where it has none.
mrf::Labeling complete_labeling(const dataset::Video& video, mrf::Labeling labels);

// The high-level activity of a labelled video; -1 when the model has no activity classifier.
int classify_activity(const MrfModel& model, const dataset::Video& video,
                      const mrf::Labeling& labels);

}  // namespace afford::learning
