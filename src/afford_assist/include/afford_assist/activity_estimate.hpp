// The high-level activity of a video from its labels so far: the model's activity classifier
// (afford_learning/model/activity_classifier.hpp: label histograms + occlusion features, multiclass
// linear SVM) on the segments seen. On the whole video's labels it is exactly offline
// learning::classify_activity (same features, same SVM); before the last segment the occlusion
// features are not known yet (they cover the whole video) and count as zeros, as offline
// features do for a video without them.
#pragma once

#include <filesystem>
#include <vector>

#include "afford_learning/model/activity_classifier.hpp"
#include "afford_mrf/labeling.hpp"

namespace afford::assist {

struct ActivityScores {
  int activity = -1;            // argmax of scores (ties to the lower id), -1 before any segment
  std::vector<double> scores;   // one per activity (SVM decision values)
};

// Throws std::invalid_argument when `occlusion` is neither empty nor kOcclusionChunks finite
// values, or the labels do not fit the classifier's feature count.
ActivityScores estimate_activity(const learning::ActivityClassifier& classifier,
                                 const mrf::Labeling& labels, const std::vector<double>& occlusion);

// The activity classifier of a saved model (the file the labeling stage loads). The one place
// that reads it, so that a model folder format needs a change here only. Throws
// learning::ModelError naming the file when it cannot be read or has no activity classifier.
learning::ActivityClassifier load_activity_classifier(const std::filesystem::path& model);

}  // namespace afford::assist
