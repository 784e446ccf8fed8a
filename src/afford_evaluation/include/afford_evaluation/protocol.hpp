// The paper's evaluation protocol (4-fold leave-one-subject-out over the authors' fold files,
// paper §"Experiments"). Per fold k and table row:
//   1. predict: train on the other subjects (for the structured-SVM rows learning::train_model:
//      the SSVM on their fold files, 63 videos, or on all their 93 videos; the high-level activity
//      SVM on its predictions, training_options.hpp) and label the test subject's 31 videos
//      with the exact MAP engine;
//   2. score affordances, sub-activities and high-level activities on the test subject;
//   3. log the fold's line.
// Rows: the baselines and ablations of the paper's table (paper_rows()).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "afford_dataset/folds.hpp"
#include "afford_dataset/video.hpp"
#include "afford_evaluation/results.hpp"
#include "afford_learning/model/training_options.hpp"
#include "afford_mrf/model_options.hpp"

namespace afford::evaluation {

// How a row predicts.
enum class Method {
  MaxClass,         // the most frequent training label of each node kind and activity
  StructuredSvm,    // learning::train_model with the row's model variant
  NodeClassifiers,  // per-node linear SVMs, C chosen on the training subjects (node_classifier.hpp)
};

struct RowSpec {
  std::string name;  // as printed
  std::string key;   // for --rows
  Method method = Method::StructuredSvm;
  mrf::ModelOptions options;  // which node kinds the row labels (and the SSVM's variant)
  // The loss-augmented engine of the row's SSVMs (its cross-subject ones included); empty: the
  // options' (--oracle). Set by the rows beyond the paper.
  std::string oracle;
  // The row's SSVMs (its cross-subject ones included) train on the training subjects' fold and
  // cvfold files, 93 videos, whatever --train-set says. Set by a row beyond the paper.
  bool all_training_videos = false;
};

// max class, SVM multiclass (nodes only), SVM multiclass with C tuned (nodes only), object only,
// sub-activity only, no temporal interactions, no object interactions, full model.
std::vector<RowSpec> paper_rows();
// Rows beyond the paper: full_exact (the full model's SSVMs trained with exact loss-augmented MAP
// instead of the authors' QPBO relaxation) and full_exact_all (that, and every SSVM trained on
// all the training subjects' videos: the paper's SSVMs leave their cvfold files out).
std::vector<RowSpec> beyond_paper_rows();
// "all" (the paper's rows) or a comma list of keys of either list (max_class, nodes_only,
// nodes_only_tuned, object_only, sub_activity_only, no_temporal, no_object_object, full,
// full_exact, full_exact_all); std::invalid_argument naming the known keys otherwise.
std::vector<RowSpec> select_rows(const std::string& list);

struct ProtocolOptions {
  // How each fold's model is trained; train.log also gets the protocol's progress lines.
  learning::TrainOptions train;
  bool compare_activity_training = false;  // also measure FoldResult::high_level_all_training
  std::filesystem::path models_dir;        // save each fold's model here when set
  std::string segmentation;                // recorded in the model files
  int only_fold = -1;                      // 0..3: evaluate that fold alone (its honest features
                                           // folder); -1: all four
};

RowResult evaluate_row(const dataset::Dataset& data, const dataset::Folds& folds,
                       const RowSpec& row, const ProtocolOptions& options);

}  // namespace afford::evaluation
