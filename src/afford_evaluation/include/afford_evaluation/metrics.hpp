// The paper's labeling metrics (paper, Section "Experiments": micro and macro precision/recall over the 4 folds; the authors' get_avg_pr.pl) plus macro-F1 and
// the segmental F1@k of Lea et al. 2017, so results compare with later work.
//
// Per fold: per-class tp, pc (predicted count) and tc (true count) from a confusion matrix;
//   micro P = sum tp / sum pc, micro R = sum tp / sum tc (= accuracy when every node is predicted);
//   macro P, R = the mean of per-class P and R. Which classes are averaged differs by task, as in
//   the script: affordances average the classes with tc > 0, sub-activities (and high-level
//   activities) all classes, a class with pc = 0 counting P = 0.
//   macro F1 = the mean over the same classes of the per-class F1 = 2PR / (P + R) (0 when P = R = 0).
// Over folds: mean and standard error = population SD / sqrt(number of folds), as the paper's ±.
#pragma once

#include <string>
#include <vector>

namespace afford::evaluation {

// counts[predicted][truth], as the authors' per-fold matrices (rows = predicted, cols = true).
class ConfusionMatrix {
 public:
  explicit ConfusionMatrix(int classes = 0);
  // truth < 0 (unlabelled) is skipped entirely; predicted < 0 ("no prediction") counts in tc only.
  void add(int truth, int predicted);
  ConfusionMatrix& operator+=(const ConfusionMatrix& other);

  int classes() const { return classes_; }
  long at(int predicted, int truth) const { return counts_[predicted * classes_ + truth]; }
  long unpredicted(int truth) const { return unpredicted_[truth]; }
  long tp(int k) const { return at(k, k); }
  long pc(int k) const;  // predicted as k
  long tc(int k) const;  // truly k (predicted or not)
  long total() const;    // labelled nodes

 private:
  int classes_;
  std::vector<long> counts_;
  std::vector<long> unpredicted_;
};

enum class MacroAverage { ClassesWithTruth, AllClasses };

// Fractions in [0, 1].
struct Scores {
  double micro_p = 0, micro_r = 0, macro_p = 0, macro_r = 0, macro_f1 = 0;
};
Scores score(const ConfusionMatrix& m, MacroAverage rule);

// Frame-level counting, for labels that come from a segmentation other than the one scored
// against (automatic or combined segmentations): every frame is one unit, truth[f] and
// predicted[f] as add() takes them (afford_mrf's FrameLabels tracks, aligned on the same frames).
// Throws std::invalid_argument when the sizes differ.
void add_frames(ConfusionMatrix&, const std::vector<int>& truth, const std::vector<int>& predicted);

struct MeanSe {
  double mean = 0, se = 0;
};
// Mean and population SD / sqrt(n) of per-fold values (get_avg_pr.pl divides by n, not n - 1).
MeanSe mean_se(const std::vector<double>& per_fold);

// Segmental F1@overlap (Lea et al. 2017, as MS-TCN's eval.py): consecutive units with the same
// label form a segment; a predicted segment is a true positive when its IoU with the best-matching
// true segment of the same label reaches `overlap` and that true segment is not matched yet, else
// a false positive; unmatched true segments are false negatives. Counts are summed over videos.
// Here a unit is one temporal segment of the features (videos carry no frame ranges), or has the
// length given in `lengths`. Units whose true label is < 0 are removed first; predicted segments
// labelled < 0 are not predictions.
struct SegmentalCounts {
  double tp = 0, fp = 0, fn = 0;
  double f1() const;
};
void add_segmental(SegmentalCounts& counts, const std::vector<int>& truth,
                   const std::vector<int>& predicted, double overlap,
                   const std::vector<double>& lengths = {});

}  // namespace afford::evaluation
