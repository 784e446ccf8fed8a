// The "SVM multiclass (nodes only)" baseline as a plain, tuned per-node classifier: one linear
// Crammer-Singer SVM over the sub-activity nodes' features (every labelled segment one example)
// and one over the object nodes' (every labelled object in every segment one example), each with
// its C chosen by leave-one-subject-out over the training subjects from a grid. No edges, no
// per-video weighting: the examples count alike, unlike the structured SVM's nodes-only variant
// (mrf::ModelOptions::nodes_only), whose loss is averaged per video and normalised per segment.
#pragma once

#include <vector>

#include "afford_dataset/feature_layout.hpp"
#include "afford_dataset/video.hpp"
#include "afford_learning/ssvm/multiclass.hpp"
#include "afford_mrf/labeling.hpp"

namespace afford::learning {

struct NodeClassifierOptions {
  std::vector<double> C_grid = {0.1, 0.3, 1.0, 3.0, 10.0, 30.0, 100.0};
  double epsilon = 0.01;  // cutting-plane tolerance (1-slack, 0/1 loss)
  int jobs = 0;
  int max_iterations = 20000;
};

struct NodeClassifiers {
  LinearMulticlass sub_activity, affordance;
  double sub_activity_C = 0, affordance_C = 0;
  // Leave-one-subject-out accuracy (%) of the chosen C, per task.
  double sub_activity_validation = 0, affordance_validation = 0;
  // Every training (the leave-one-subject-out ones included) reached eps before the cap.
  bool converged = true;
};

// Trains both classifiers on the labelled nodes of `train`; std::invalid_argument when a task
// has no labelled node or the videos come from fewer than two subjects.
NodeClassifiers train_node_classifiers(const std::vector<const dataset::Video*>& train,
                                       const dataset::FeatureLayout& layout,
                                       const NodeClassifierOptions& options = {});

// Every node labelled independently (the argmax of its classifier).
mrf::Labeling label_with_node_classifiers(const NodeClassifiers& classifiers,
                                          const dataset::Video& video,
                                          const dataset::FeatureLayout& layout);

}  // namespace afford::learning
