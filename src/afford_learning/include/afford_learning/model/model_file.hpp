// Saved MRF models: the SSVM weights plus everything needed to use them safely, in a line-based
// text file (format version 1, shown in model_file.cpp's writer):
//   format version, feature layout (block sizes, object slots), model variant and its switches,
//   dimension, the three label maps, the segmentation and features source it was trained on,
//   the training video ids, C, epsilon, oracle, training outcome, the non-zero weights and,
//   optionally, the high-level activity classifier.
// load_model checks every field (version, label maps against labels.hpp, the dimension against
// the layout and switches, indices in range, the closing line against truncation) and
// check_fits refuses a model whose layout does not fit a dataset, each with a ModelError that
// names the file and the problem.
#pragma once

#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "afford_dataset/feature_layout.hpp"
#include "afford_dataset/video.hpp"
#include "afford_learning/model/activity_classifier.hpp"
#include "afford_mrf/model_options.hpp"

namespace afford::learning {

inline constexpr int kModelFormatVersion = 1;

class ModelError : public std::runtime_error {
 public:
  ModelError(const std::string& file, const std::string& problem)
      : std::runtime_error(file + ": " + problem) {}
};

struct MrfModel {
  dataset::FeatureLayout layout;
  mrf::ModelOptions options;
  std::string segmentation;            // e.g. "groundtruth", "m1_100": the features folder name
  std::string features_source;         // the file or folder trained on, for the record
  std::vector<std::string> training_videos;
  double C = 0.1, epsilon = 0.01;
  std::string oracle = "qpbo";
  int iterations = 0;
  bool converged = false;
  double primal = 0, dual = 0;
  std::vector<double> w;               // FeatureMap(layout, options).dimension() entries
  std::optional<ActivityClassifier> activity;
};

void save_model(const MrfModel& model, const std::filesystem::path& file);
MrfModel load_model(const std::filesystem::path& file);
// Throws ModelError when the model cannot label `dataset` (different layout, too many objects).
void check_fits(const MrfModel& model, const dataset::Dataset& dataset,
                const std::string& model_name);
// Throws ModelError when the model's layout differs from features of `layout` (`what` names them).
void check_layout(const MrfModel& model, const dataset::FeatureLayout& layout,
                  const std::string& model_name, const std::string& what);

}  // namespace afford::learning
