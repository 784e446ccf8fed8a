// High-level activity classification (paper, Section "High-level Activity Classification"):
// a multiclass linear SVM on the histograms of a video's predicted sub-activity labels (10) and
// affordance labels (12) plus its occlusion features (the fraction of occluded objects in uniform
// time chunks, CAD120.mat `occlusion_features`, 10 chunks). Trained on predictions for videos the
// SSVM did not see, never on the test subject.
//
// The paper gives neither the histogram normalisation, n, C nor the multiclass formulation;
// ActivityFeatureOptions / ActivityTrainingOptions hold the variants measured in
// afford_evaluation/README.md (bench_activity), their defaults are the chosen ones.
#pragma once

#include <string>
#include <vector>

#include "afford_learning/ssvm/cutting_plane.hpp"
#include "afford_learning/ssvm/multiclass.hpp"

namespace afford::learning {

inline constexpr int kOcclusionChunks = 10;  // as given in occlusion_features

struct ActivityFeatureOptions {
  // Label histograms, each bin divided by the number of segments (sub-activities) or
  // object-segments (affordances): the whole video, then per time chunk when chunks > 1 (the
  // segments split into `chunks` equal runs; the order of sub-activities tells e.g. stacking from
  // unstacking).
  int chunks = 3;
  bool fractions = true;
  bool counts = false;         // raw counts as well (the paper says "histograms")
  bool bigrams = false;        // sub-activity transitions s-1 -> s (10 x 10), / (segments - 1)
  bool object_presence = false;  // per affordance: fraction of the objects that ever take it
  int occlusion_chunks = kOcclusionChunks;  // 0 = none; else a divisor of 10 (chunks averaged)
  bool sizes = false;          // number of segments / 10 and of objects / 5
  // A name such as "frac,chunks=2,occ=10" for logs, tables and model files; parse reads it back
  // (throws std::invalid_argument naming the unknown item).
  std::string describe() const;
  static ActivityFeatureOptions parse(const std::string& description);
  bool operator==(const ActivityFeatureOptions& o) const { return describe() == o.describe(); }
};

// The feature vector of one video. Predictions of -1 (node kind not in the model) count in no
// bin; missing occlusion data gives zeros. Throws std::invalid_argument for bad options.
std::vector<double> activity_features(const std::vector<int>& sub_activity,
                                      const std::vector<std::vector<int>>& affordance,
                                      const std::vector<double>& occlusion,
                                      const ActivityFeatureOptions& options = {});
int activity_feature_count(const ActivityFeatureOptions& options = {});

enum class Multiclass {
  CrammerSinger,  // one joint problem (SVM-multiclass), Delta 0/1
  OneVsRest,     // one binary SVM per activity, argmax of the scores
};

struct ActivityTrainingOptions {
  // Feature sets tried; with more than one, the set is chosen with C (see below).
  std::vector<ActivityFeatureOptions> feature_candidates = {ActivityFeatureOptions{}};
  std::vector<double> C_grid = {0.0001, 0.001, 0.01, 0.1, 1.0, 10.0, 100.0};
  double epsilon = 0.001;
  Multiclass multiclass = Multiclass::CrammerSinger;
  // Standardise every feature (training mean and SD) before training; the scaling is folded back
  // into the weights, so the classifier still reads the raw features.
  bool standardize = true;
};

struct ActivityClassifier {
  LinearMulticlass svm;
  ActivityFeatureOptions features;  // what svm reads
  double C = 0;
  double loo_accuracy = 0;  // of the chosen C on the validation scheme used (see below)
  int predict(const std::vector<double>& x) const { return svm.predict(x); }
  // The activity of a labelled video: its features under `features`, then the SVM.
  int classify(const std::vector<int>& sub_activity, const std::vector<std::vector<int>>& affordance,
               const std::vector<double>& occlusion) const {
    return svm.predict(activity_features(sub_activity, affordance, occlusion, features));
  }
};

// One labelled video as the activity classifier sees it: its (predicted or true) labels, its
// occlusion features, its activity and a group (the subject) for the choice of C.
struct ActivityExample {
  std::vector<int> sub_activity;
  std::vector<std::vector<int>> affordance;
  std::vector<double> occlusion;
  int activity = -1;
  int group = 0;
};

// Rows of activity features with their activities and a group each (e.g. the subject).
struct ActivitySet {
  std::vector<std::vector<double>> x;
  std::vector<int> y;
  std::vector<int> group;
  void add(std::vector<double> features, int activity, int g) {
    x.push_back(std::move(features));
    y.push_back(activity);
    group.push_back(g);
  }
};

// One fixed C.
LinearMulticlass train_activity_svm(const std::vector<std::vector<double>>& features,
                                    const std::vector<int>& activities, double C,
                                    const ActivityTrainingOptions& options = {});

// C chosen over options.C_grid by leave-one-group-out (ties to the smaller C): for each group, an
// SVM trained on the `train` rows of the other groups scores the `validation` rows of that group;
// then the SVM is retrained on all `train` rows. The validation rows may differ from the training
// rows (e.g. train on ground-truth histograms, validate on held-out predictions, as at test time).
ActivityClassifier train_activity_classifier(const ActivitySet& train, const ActivitySet& validation,
                                             const ActivityTrainingOptions& options = {});
// From labelled videos: every feature set of options.feature_candidates with every C, the pair
// with the best leave-one-group-out accuracy on `validation` (ties to the earlier set, smaller C).
ActivityClassifier train_activity_classifier(const std::vector<ActivityExample>& train,
                                             const std::vector<ActivityExample>& validation,
                                             const ActivityTrainingOptions& options = {});
// Validation = training rows; `groups` empty: leave-one-out.
ActivityClassifier train_activity_classifier(const std::vector<std::vector<double>>& features,
                                             const std::vector<int>& activities,
                                             const ActivityTrainingOptions& options = {},
                                             const std::vector<int>& groups = {});

}  // namespace afford::learning
