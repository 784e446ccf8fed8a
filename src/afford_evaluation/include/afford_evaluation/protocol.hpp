// The paper's evaluation protocol (SPEC §5 "Folds" and "Metrics"): 4-fold leave-one-subject-out
// over the authors' fold files. Per fold k and table row:
//   1. train the SSVM (1-slack, C, eps, QPBO oracle by default) on the other subjects' fold files
//      (63 videos, as makefold.sh) or, as an option, on all their 93 videos;
//   2. label the held-out videos (the other subjects' cvfold files, 30) and the test subject's 31
//      videos with the exact MAP engine;
//   3. train the high-level activity SVM on the held-out predictions (or, with
//      ActivityTraining::cross_subject, on each training subject's videos labelled by an SSVM of
//      the two other training subjects: cross_subject.hpp), classify the test videos;
//   4. score affordances, sub-activities and high-level activities on the test subject.
// Rows: the baselines and ablations of the paper's table (paper_rows()).
#pragma once

#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

#include "afford_dataset/folds.hpp"
#include "afford_dataset/video.hpp"
#include "afford_evaluation/cross_subject.hpp"
#include "afford_evaluation/results.hpp"
#include "afford_mrf/model_options.hpp"

namespace afford::evaluation {

struct RowSpec {
  std::string name;  // as printed
  std::string key;   // for --rows
  bool max_class = false;
  mrf::ModelOptions options;
  // Per-node linear SVMs with C chosen on the training subjects (learning/node_classifier.hpp)
  // instead of the structured SVM.
  bool node_classifier = false;
};

// max class, SVM multiclass (nodes only), SVM multiclass with C tuned (nodes only), object only,
// sub-activity only, no temporal interactions, no object interactions, full model.
std::vector<RowSpec> paper_rows();
// "all" or a comma list of keys (max_class, nodes_only, nodes_only_tuned, object_only,
// sub_activity_only, no_temporal, no_object_object, full); std::invalid_argument naming the known keys otherwise.
std::vector<RowSpec> select_rows(const std::string& list);

struct ProtocolOptions {
  double C = 0.1, epsilon = 0.01;
  std::string oracle = "qpbo";   // loss-augmented inference in training (the paper's)
  std::string engine = "exact";  // test-time MAP
  bool train_on_all_training_subject_videos = false;  // false: fold files only, as the authors
  int max_iterations = 2000;
  int cache_size = 0;            // SSVM constraint cache (0 = plain 1-slack, as SVMstruct -w 3)
  int jobs = 0;                  // 0 = all cores
  bool compare_activity_training = false;  // also measure FoldResult::high_level_all_training
  // cross_subject costs 6 more SSVM trainings per row (one per pair of subjects, shared by the folds).
  ActivityTraining activity_training = ActivityTraining::cvfold;
  std::ostream* log = nullptr;   // progress lines
  bool ssvm_progress = false;    // one line per SSVM iteration in the log
  std::filesystem::path models_dir;  // save each fold's model here when set
  std::string segmentation;          // recorded in the model files
};

RowResult evaluate_row(const dataset::Dataset& data, const dataset::Folds& folds,
                       const RowSpec& row, const ProtocolOptions& options);

}  // namespace afford::evaluation
