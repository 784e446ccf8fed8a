// Training and using a complete CAD-120 model (SSVM weights + high-level activity classifier).
// train_model is the one way a model is trained: `afford evaluate` (per fold), `afford train` and
// the pipeline call it, so a fold's model is the same file whichever of them made it.
#pragma once

#include <string>
#include <vector>

#include "afford_dataset/folds.hpp"
#include "afford_dataset/video.hpp"
#include "afford_learning/model/cross_subject.hpp"
#include "afford_learning/model/model_file.hpp"
#include "afford_learning/model/training_options.hpp"
#include "afford_mrf/labeling.hpp"
#include "afford_mrf/model_options.hpp"

namespace afford::learning {

// The videos a model of `training_folds` (indices 0..3) trains on, in fold order then list
// order: the SSVM's (their fold files, plus their cvfold files when include_cvfold) and the
// held-out ones (their cvfold files). Ids missing from `data` are skipped, with a line on `log`.
struct TrainingVideos {
  std::vector<const dataset::Video*> ssvm;
  std::vector<const dataset::Video*> held_out;
};
TrainingVideos training_videos(const dataset::Dataset& data, const dataset::Folds& folds,
                               const std::vector<int>& training_folds, bool include_cvfold,
                               std::ostream* log = nullptr);

// The complete model of the subjects `training_folds`: the SSVM on their videos, then the
// activity classifier on the rows options.activity names. `inner` shares the cross-subject SSVMs
// between calls (made with the same data, folds, variant and options); nullptr: a private one.
// Throws std::invalid_argument for fewer than 2 training folds with a cross-subject mode, and
// std::runtime_error when the folds have no videos in `data`.
MrfModel train_model(const dataset::Dataset& data, const dataset::Folds& folds,
                     const std::vector<int>& training_folds, const mrf::ModelOptions& variant,
                     const TrainOptions& options, const std::string& segmentation,
                     InnerModels* inner = nullptr);

// The SSVM alone on `videos` (no activity classifier): every other field of the model file.
MrfModel train_ssvm(const dataset::Dataset& data, const std::vector<const dataset::Video*>& videos,
                    const mrf::ModelOptions& variant, const SsvmOptions& ssvm, int jobs,
                    std::ostream* progress, const std::string& segmentation);

// MAP labels of each video (every node present; -1 where the model has no such node), in
// parallel. Throws ModelError if a video has more objects than the model's layout.
std::vector<mrf::Labeling> label_videos(const MrfModel& model,
                                        const std::vector<const dataset::Video*>& videos,
                                        const std::string& engine = "exact", int jobs = 0);

// `labels` resized to every node of the video, -1 where it has none.
mrf::Labeling complete_labeling(const dataset::Video& video, mrf::Labeling labels);

// The high-level activity of a labelled video; -1 when the model has no activity classifier.
int classify_activity(const MrfModel& model, const dataset::Video& video,
                      const mrf::Labeling& labels);

}  // namespace afford::learning
