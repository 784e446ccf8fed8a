// One evaluated row of the paper's table (a model variant or a baseline) and the ways it is
// reported: the console table (one row a line, starting with its name), results.csv in long form
// (`row,task,metric,mean,se`, values in %), the Markdown table, and the confusion matrices as CSV
// and PNG (rows = predicted, columns = true, as the authors' per-fold matrices).
#pragma once

#include <array>
#include <filesystem>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "afford_evaluation/metrics.hpp"

namespace afford::evaluation {

enum Task { kAffordance = 0, kSubActivity = 1, kHighLevel = 2 };
inline constexpr std::array<const char*, 3> kTaskNames = {"affordance", "sub-activity", "high-level"};
// Segmental F1 overlaps for sub-activities.
inline constexpr std::array<double, 3> kSegmentalOverlaps = {0.10, 0.25, 0.50};

struct FoldResult {
  int subject = 0;
  std::array<std::optional<Scores>, 3> scores;  // absent for a task the row does not predict
  std::array<double, 3> segmental_f1{};         // sub-activity, kSegmentalOverlaps
  std::array<ConfusionMatrix, 3> confusion;
  int iterations = 0;
  bool converged = true;
  double train_seconds = 0;
  double activity_C = 0;
  std::array<double, 2> node_C{};  // the tuned nodes-only row: C of the sub-activity, affordance SVMs
  std::string activity_features;  // the activity classifier's feature set (describe())
  // Diagnostic (ProtocolOptions::compare_activity_training): high-level micro accuracy when the
  // activity SVM is trained on the predictions for all training-subject videos (the SSVM's own
  // 63 training videos too) instead of the 30 held-out ones; -1 when not measured.
  double high_level_all_training = -1;
  // The true-label reference of the high-level task: the activity classifier trained on the same
  // videos in the same way (--activity-training, C and feature set chosen on the training subjects)
  // but with every row's labels the true ones, scored on the test subject's true labels: what the
  // high-level figure would be with perfect sub-activity and affordance labels. -1 for a row
  // without an activity classifier (max class).
  double high_level_truth_reference = -1;
};

struct RowResult {
  std::string name;  // as printed, e.g. "full model"
  std::string key;   // as --rows takes it, e.g. "full"
  std::vector<FoldResult> folds;

  bool has(Task t) const { return !folds.empty() && folds[0].scores[t].has_value(); }
  ConfusionMatrix confusion(Task t) const;  // summed over folds
};

// One figure of results.csv: metric in micro, macro_p, macro_r, macro_f1, f1@0.10, f1@0.25, f1@0.50.
struct Figure {
  std::string row, task, metric;
  MeanSe value;  // in %
};
std::vector<Figure> figures(const RowResult& row);

void print_table(std::ostream& out, const std::vector<RowResult>& rows);
std::string markdown_table(const std::vector<RowResult>& rows);
// The writers write atomically (afford_files): a reader sees the old file or the whole new one;
// a full disk or unwritable folder throws an error naming the file and the reason.
void write_results_csv(const std::filesystem::path& file, const std::vector<RowResult>& rows);
// CSV with a header naming the orientation, then one line per predicted class.
void write_confusion_csv(const std::filesystem::path& file, const ConfusionMatrix& m,
                         const std::vector<std::string>& class_names);
// Heat map normalised per true class (each column sums to 1), class names on both axes.
void write_confusion_png(const std::filesystem::path& file, const ConfusionMatrix& m,
                         const std::vector<std::string>& class_names, const std::string& title);

}  // namespace afford::evaluation
