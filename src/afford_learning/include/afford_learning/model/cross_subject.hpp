// Cross-subject training rows for the high-level activity classifier.
//
// The SSVM labels its own training subjects' held-out (cvfold) videos far more cleanly than a new
// subject's (sub-activity 92-94 % against 83-88 % correct on the ground-truth segmentation), so an
// activity SVM trained on those predictions never sees the errors it meets at test time. Here each
// training subject j is labelled by an SSVM trained on the fold files of the *other* training
// subjects only, which makes errors of the test-time kind (afford_evaluation/README.md measures
// the effect). Folds are numbered 0..3 (the fold files fold1..fold4.txt), one subject each.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "afford_dataset/folds.hpp"
#include "afford_dataset/video.hpp"
#include "afford_learning/model/activity_classifier.hpp"
#include "afford_learning/model/model_file.hpp"
#include "afford_learning/model/training_options.hpp"
#include "afford_mrf/model_options.hpp"

namespace afford::learning {

// Inner SSVMs keyed by the set of folds they were trained on, trained on first use. Models that
// share one (the 4 outer folds of an evaluation: 4 x 3 training subjects need only the 6 pairs)
// train each pair once; train_model makes its own when given none.
class InnerModels {
 public:
  // options.ssvm, include_cvfold, jobs, log and progress are used.
  InnerModels(const dataset::Dataset& data, const dataset::Folds& folds, mrf::ModelOptions variant,
              TrainOptions options, std::string segmentation);
  // The SSVM of the fold files of `fold_set` (indices 0..3, at least one); no activity classifier.
  const MrfModel& model(const std::vector<int>& fold_set);
  int trained() const { return static_cast<int>(models_.size()); }
  const dataset::Dataset& data() const { return data_; }
  const dataset::Folds& folds() const { return folds_; }
  // Throws std::invalid_argument when a model of `variant` trained with `options` on `data`
  // should not reuse these inner SSVMs.
  void check_shareable(const dataset::Dataset& data, const mrf::ModelOptions& variant,
                       const TrainOptions& options) const;

 private:
  const dataset::Dataset& data_;
  const dataset::Folds& folds_;
  mrf::ModelOptions variant_;
  TrainOptions options_;
  std::string segmentation_;
  std::map<unsigned, MrfModel> models_;  // bit k = fold k
};

// The videos of fold k with a known activity (its fold then cvfold file, as listed).
std::vector<const dataset::Video*> subject_videos(const dataset::Dataset& data,
                                                  const dataset::Folds& folds, int k);

// For every fold j of `training_folds` (at least two): fold j's videos labelled by the SSVM of the
// other training folds, as activity examples grouped by subject. The videos of folds outside
// `training_folds` are neither labelled nor trained on.
std::vector<ActivityExample> cross_subject_examples(InnerModels& inner,
                                                    const std::vector<int>& training_folds,
                                                    const std::string& engine, int jobs);

// Activity examples of the `videos` with a known activity, labelled by `model`.
std::vector<ActivityExample> labelled_examples(const MrfModel& model,
                                               const std::vector<const dataset::Video*>& videos,
                                               const std::string& engine, int jobs);

// The true labels of the videos of `training_folds` (each fold's fold then cvfold file, known
// activity only) as activity examples grouped by subject, the labels restricted to the node kinds
// of `variant` (-1 elsewhere, as a model of that variant predicts them).
std::vector<ActivityExample> truth_examples(const dataset::Dataset& data, const dataset::Folds& folds,
                                            const std::vector<int>& training_folds,
                                            const mrf::ModelOptions& variant);

// The candidates of the cross-subject modes: frac,occ=10 with 1..5 chunks, chosen with C by the
// leave-one-subject-out accuracy on the cross-subject rows. (The cvfold mode keeps the library's
// fixed 3 chunks: its inner accuracy, 93-100 % on clean labels, does not tell the sets apart.)
ActivityTrainingOptions cross_subject_activity_options();

// The activity classifier of `training` from its rows: `cross` (the cross-subject rows; used by
// the cross-subject modes), `cvfold` (unused by cross_subject) and `truth` (truth_examples of the
// training subjects; used by truth+cvfold only, which trains on truth + cvfold and chooses C on the
// cvfold rows, the predictions that carry labelling errors). The cvfold rows alone are a third of
// the training subjects' videos (on the simulated recordings with 3 videos per subject and
// activity, one video per activity and subject: 30 rows for 98 features), too few to learn 10
// activities from (afford_evaluation/README.md, "Simulated recordings").
ActivityClassifier train_activity(ActivityTraining training, const std::vector<ActivityExample>& cross,
                                  const std::vector<ActivityExample>& cvfold,
                                  const std::vector<ActivityExample>& truth = {});

}  // namespace afford::learning
