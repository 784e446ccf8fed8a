// Cross-subject training data for the high-level activity classifier.
//
// The SSVM labels its own training subjects' held-out (cvfold) videos far more cleanly than a new
// subject's (sub-activity 92-94 % against 83-88 % correct on the ground-truth segmentation), so an
// activity SVM trained on those predictions never sees the errors it meets at test time. Here each
// training subject j is labelled by an SSVM trained on the fold files of the *other* training
// subjects only, which makes errors of the test-time kind (afford_evaluation/README.md measures
// the effect). Folds are numbered 0..3 (the fold files fold1..fold4.txt), one subject each.
#pragma once

#include <map>
#include <ostream>
#include <string>
#include <vector>

#include "afford_dataset/folds.hpp"
#include "afford_dataset/video.hpp"
#include "afford_learning/activity_classifier.hpp"
#include "afford_learning/model_file.hpp"
#include "afford_learning/model_training.hpp"
#include "afford_mrf/model_options.hpp"

namespace afford::evaluation {

// Where the high-level activity SVM gets its training rows.
enum class ActivityTraining {
  cvfold,                    // the main SSVM's predictions for the training subjects' cvfold videos
  cross_subject,             // each training subject labelled by the SSVM of the others (above)
  cross_subject_and_cvfold,  // both sets of rows; C still validated on the cross-subject rows
};
// "cvfold", "cross-subject", "cross-subject+cvfold"; std::invalid_argument naming the known ones.
ActivityTraining parse_activity_training(const std::string& name);
std::string to_string(ActivityTraining t);

// Inner SSVMs keyed by the set of folds they were trained on, trained on first use: the outer
// folds of a protocol run share them (4 outer folds x 3 training subjects need only the 6 pairs).
class InnerModels {
 public:
  // include_cvfold: train on the folds' cvfold files as well (ProtocolOptions::
  // train_on_all_training_subject_videos).
  InnerModels(const dataset::Dataset& data, const dataset::Folds& folds, mrf::ModelOptions options,
              learning::TrainOptions train_options, std::string segmentation,
              bool include_cvfold = false, std::ostream* log = nullptr);
  // The SSVM of the fold files of `fold_set` (indices 0..3, at least one); no activity classifier.
  const learning::MrfModel& model(const std::vector<int>& fold_set);
  int trained() const { return static_cast<int>(models_.size()); }
  const dataset::Dataset& data() const { return data_; }
  const dataset::Folds& folds() const { return folds_; }

 private:
  const dataset::Dataset& data_;
  const dataset::Folds& folds_;
  mrf::ModelOptions options_;
  learning::TrainOptions train_options_;
  std::string segmentation_;
  bool include_cvfold_;
  std::ostream* log_;
  std::map<unsigned, learning::MrfModel> models_;  // bit k = fold k
};

// The videos of fold k with a known activity (its fold then cvfold file, as listed).
std::vector<const dataset::Video*> subject_videos(const dataset::Dataset& data,
                                                  const dataset::Folds& folds, int k);

// For every fold j of `training_folds` (at least two): fold j's videos labelled by the SSVM of the
// other training folds, as activity examples grouped by subject. The videos of folds outside
// `training_folds` are neither labelled nor trained on.
std::vector<learning::ActivityExample> cross_subject_examples(InnerModels& inner,
                                                              const std::vector<int>& training_folds,
                                                              const std::string& engine, int jobs);

// Activity examples of `videos` labelled by `model`.
std::vector<learning::ActivityExample> labelled_examples(const learning::MrfModel& model,
                                                         const std::vector<const dataset::Video*>& videos,
                                                         const std::string& engine, int jobs);

// The candidates of the cross-subject modes: frac,occ=10 with 1..5 chunks, chosen with C by the
// leave-one-subject-out accuracy on the cross-subject rows. (The cvfold mode keeps the library's
// fixed 3 chunks: its inner accuracy, 93-100 % on clean labels, does not tell the sets apart.)
learning::ActivityTrainingOptions cross_subject_activity_options();

// The activity classifier of `training` for a model trained on `training_folds`, given the main
// model's predictions for their cvfold videos (`cvfold`, used by cvfold and
// cross_subject_and_cvfold).
learning::ActivityClassifier train_activity(ActivityTraining training, InnerModels& inner,
                                            const std::vector<int>& training_folds,
                                            const std::vector<learning::ActivityExample>& cvfold,
                                            const std::string& engine, int jobs);

// The same from given rows: `cross` (the cross-subject rows; unused by cvfold) and `cvfold`.
learning::ActivityClassifier train_activity(ActivityTraining training,
                                            const std::vector<learning::ActivityExample>& cross,
                                            const std::vector<learning::ActivityExample>& cvfold);

}  // namespace afford::evaluation
