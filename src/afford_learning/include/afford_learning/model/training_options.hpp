// How a CAD-120 model is trained: the one place for the main job's settings. `afford train`,
// `afford evaluate`, `afford bench evaluate` and the pipeline read their defaults from these structs, so a
// default-constructed TrainOptions is the configuration the README's numbers were made with.
#pragma once

#include <iosfwd>
#include <string>

namespace afford::learning {

// The structural SVM of the MRF. C and epsilon are the authors' svm_python_learn -c 0.1 -e 0.01;
// the cache and the cap are ours (the cache reaches the same eps guarantee with fewer oracle
// calls; cutting_plane.hpp).
struct SsvmOptions {
  double C = 0.1;
  double epsilon = 0.01;
  std::string oracle = "qpbo";  // loss-augmented inference (the paper's relaxation)
  int max_iterations = 20000;   // cap on cutting planes, cached ones included
  int cache_size = 5;           // constraint cache per video (0 = plain SVMstruct -w 3)
  // "cutting-plane": the 1-slack learner (cutting_plane.hpp), as the authors; "bcfw":
  // block-coordinate Frank-Wolfe on the n-slack dual (block_coordinate_fw.hpp), same objective,
  // stopped at the gap the cutting plane guarantees (C * epsilon).
  std::string learner = "cutting-plane";
  int bcfw_batch = 2;           // BCFW oracles per step at the same w (the machine's 2 cores)
  int bcfw_max_passes = 500;    // BCFW cap on passes over the videos
  bool operator==(const SsvmOptions& o) const {
    return C == o.C && epsilon == o.epsilon && oracle == o.oracle &&
           max_iterations == o.max_iterations && cache_size == o.cache_size && learner == o.learner &&
           bcfw_batch == o.bcfw_batch && bcfw_max_passes == o.bcfw_max_passes;
  }
  bool operator!=(const SsvmOptions& o) const { return !(*this == o); }
};

// Where the high-level activity SVM gets its training rows.
enum class ActivityTraining {
  CvFold,                    // the SSVM's predictions for the training subjects' cvfold videos
  CrossSubject,             // each training subject labelled by an SSVM of the other ones
  CrossSubjectAndCvFold,  // both sets of rows; C still validated on the cross-subject rows
  // The true labels of all the training subjects' videos plus the cvfold predictions, C validated
  // on the cvfold predictions (the rows with labelling errors): no SSVM beyond the fold's, and
  // every activity of the training subjects in the rows (cross_subject.hpp train_activity).
  TruthAndCvFold,
};
// The learners SsvmOptions::learner names; check_learner throws std::invalid_argument naming them.
inline constexpr const char* kLearners[] = {"cutting-plane", "bcfw"};
void check_learner(const std::string& name);

// "cvfold", "cross-subject", "cross-subject+cvfold", "truth+cvfold"; std::invalid_argument naming
// the known ones.
ActivityTraining parse_activity_training(const std::string& name);
std::string to_string(ActivityTraining training);
// Whether `training` needs the cross-subject rows (SSVMs of pairs of training subjects).
inline bool uses_cross_subject_rows(ActivityTraining training) {
  return training == ActivityTraining::CrossSubject || training == ActivityTraining::CrossSubjectAndCvFold;
}

struct TrainOptions {
  SsvmOptions ssvm;
  // cross_subject_and_cvfold measured best on the ground-truth segmentation (87.9 % high-level
  // against 79.8 % for cvfold, afford_evaluation/README.md).
  ActivityTraining activity = ActivityTraining::CrossSubjectAndCvFold;
  // false: the SSVM trains on the training subjects' fold files only (63 videos, as the authors'
  // makefold.sh); true: on their cvfold files as well (93).
  bool include_cvfold = false;
  std::string engine = "exact";      // MAP labeling of the activity classifier's rows
  int jobs = 0;                      // threads; 0 = all cores
  std::ostream* log = nullptr;       // a line per SSVM trained, skipped video, ...
  std::ostream* progress = nullptr;  // a line per SSVM iteration
};

}  // namespace afford::learning
