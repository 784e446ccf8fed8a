// High-level activity classification (paper §"High-level Activity Classification", SPEC §6):
// a multiclass linear SVM on the normalised histograms of a video's predicted sub-activity labels
// (10) and affordance labels (12) plus its occlusion features (the fraction of occluded objects in
// each of 10 uniform time chunks, CAD120.mat `occlusion_features`). Trained on the predictions for
// held-out videos, never on the labels the SSVM was trained on (which would be too clean).
//
// The paper gives no C. It is chosen by leave-one-out accuracy on the training set over a fixed
// grid (ties to the smaller C), so nothing is tuned on test data.
#pragma once

#include <vector>

#include "afford_learning/cutting_plane.hpp"
#include "afford_learning/multiclass.hpp"

namespace afford::learning {

inline constexpr int kOcclusionChunks = 10;

// 10 + 12 + 10 features: the sub-activity histogram over labelled predictions / number of
// segments, the affordance histogram / number of object-segments, the occlusion chunks (zeros when
// the video has none). Predictions of -1 (node kind not in the model) count in no bin.
std::vector<double> activity_features(const std::vector<int>& sub_activity,
                                      const std::vector<std::vector<int>>& affordance,
                                      const std::vector<double>& occlusion);
int activity_feature_count();

struct ActivityTrainingOptions {
  std::vector<double> C_grid = {0.01, 0.1, 1.0, 10.0, 100.0};
  double epsilon = 0.001;
};

struct ActivityClassifier {
  LinearMulticlass svm;
  double C = 0;
  double loo_accuracy = 0;  // of the chosen C on the training set
  int predict(const std::vector<double>& features) const { return svm.predict(features); }
};

ActivityClassifier train_activity_classifier(const std::vector<std::vector<double>>& features,
                                             const std::vector<int>& activities,
                                             const ActivityTrainingOptions& options = {});

}  // namespace afford::learning
