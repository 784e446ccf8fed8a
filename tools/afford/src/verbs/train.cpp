// `afford train`: train one model (SSVM weights + high-level activity classifier) and save it, as a
// model folder (model_folder.hpp: model file, bin thresholds, manifest) or as a plain model file.
#include <algorithm>
#include <iostream>
#include <memory>
#include <sstream>

#include "afford_dataset/dataset.hpp"
#include "afford_evaluation/data_location.hpp"
#include "afford_learning/model/model_file.hpp"
#include "afford_learning/model/model_folder.hpp"
#include "afford_learning/model/model_training.hpp"
#include "afford_learning/model/training_options.hpp"
#include "afford_mrf/model_options.hpp"
#include "learner_options.hpp"
#include "verb_registry.hpp"

namespace train_verb {

namespace fs = std::filesystem;
using namespace afford;

struct Args {
  std::string features = evaluation::default_features_folder().string();
  std::string out = "model", folds, variant = "full", subjects;
  int fold = 0;
  learning::TrainOptions train;  // its defaults are the options' defaults
  std::string activity_training = learning::to_string(train.activity);
  bool quiet = false;
  bool if_missing = false;
};

// The training folds (0..3): --subjects, all but --fold, or all four.
std::vector<int> training_folds_of(const Args& a) {
  if (a.fold < 0 || a.fold > 4) throw cli::ExitError{2, "--fold must be 1..4 (or 0 for all subjects)"};
  if (a.fold && !a.subjects.empty()) throw cli::ExitError{2, "--fold and --subjects exclude each other"};
  std::vector<int> training_folds;
  if (a.subjects.empty()) {
    for (int k = 0; k < 4; ++k)
      if (k + 1 != a.fold) training_folds.push_back(k);
    return training_folds;
  }
  std::stringstream list(a.subjects);
  for (std::string item; std::getline(list, item, ',');) {
    int k = 0;
    try {
      std::size_t used = 0;
      k = std::stoi(item, &used);
      if (used != item.size()) k = 0;
    } catch (const std::exception&) {
    }
    if (k < 1 || k > 4) throw cli::ExitError{2, "--subjects: '" + item + "' is not a fold number 1..4"};
    if (std::find(training_folds.begin(), training_folds.end(), k - 1) != training_folds.end())
      throw cli::ExitError{2, "--subjects: fold " + item + " is listed twice"};
    training_folds.push_back(k - 1);
  }
  if (training_folds.empty()) throw cli::ExitError{2, "--subjects: no fold number given"};
  return training_folds;
}

// -o names a plain model file when it has an extension (model.txt, fold1.model) or is an existing
// file (/dev/null); anything else is a model folder.
bool names_plain_file(const fs::path& out) {
  if (fs::is_directory(out)) return false;
  return out.has_extension() || fs::exists(out);
}

// --if-missing: true when --out already holds a model of the same variant and training folds
// (reused, nothing trained); a damaged model or one of other settings is an error, never
// silently reused nor overwritten.
bool keep_existing(const Args& a, const std::vector<int>& training_folds) {
  if (!a.if_missing || !fs::exists(a.out)) return false;
  learning::ModelFolder existing;
  try {
    existing = learning::load_model_folder(a.out);
  } catch (const learning::ModelError& e) {
    throw cli::ExitError{2, std::string("--if-missing: ") + a.out + " exists but is not a usable model (" +
                                e.what() + "); remove it or name another --out"};
  }
  std::string folds;
  for (int k : training_folds) folds += (folds.empty() ? "" : " ") + std::to_string(k + 1);
  const std::string variant = existing.model.options.name();
  if (existing.has_manifest() && (existing.manifest["training_folds"] != folds || variant != a.variant))
    throw cli::ExitError{2, "--if-missing: " + a.out + " holds a " + variant + " model trained on folds " +
                                existing.manifest["training_folds"] + ", not a " + a.variant +
                                " model on folds " + folds + "; remove it or name another --out"};
  std::cout << "kept " << a.out << " (" << variant << " model";
  if (existing.has_manifest()) std::cout << " trained on folds " << folds;
  std::cout << ", " << existing.model.w.size() << " weights; --if-missing: nothing trained)\n";
  return true;
}

void run(const Args& a) {
  const fs::path features(a.features);
  const fs::path folds_dir = a.folds.empty() ? evaluation::default_folds_folder(features) : fs::path(a.folds);
  if (const auto missing = evaluation::missing_data(features, folds_dir))
    throw cli::ExitError{2, *missing};
  mrf::ModelOptions variant;
  try {
    variant = mrf::ModelOptions::from_name(a.variant);
  } catch (const std::invalid_argument& e) {
    throw cli::ExitError{2, std::string("--variant: ") + e.what()};
  }
  learning::TrainOptions options = a.train;
  try {
    options.activity = learning::parse_activity_training(a.activity_training);
  } catch (const std::invalid_argument& e) {
    throw cli::ExitError{2, std::string("--activity-training: ") + e.what()};
  }
  const auto training_folds = training_folds_of(a);
  if (keep_existing(a, training_folds)) return;
  if (learning::uses_cross_subject_rows(options.activity) && training_folds.size() < 2)
    throw cli::ExitError{2, "--activity-training " + a.activity_training + " needs at least 2 subjects"};
  options.log = &std::cerr;
  options.progress = a.quiet ? nullptr : &std::cerr;
  const auto data = dataset::read_features(features);
  const auto folds = dataset::read_folds(folds_dir, data);
  std::cerr << "afford train: " << variant.name() << " model on folds";
  for (int k : training_folds) std::cerr << " " << k + 1;
  std::cerr << " of " << features.string() << ", activity classifier on "
            << learning::to_string(options.activity) << " rows\n";
  const auto model = learning::train_model(data, folds, training_folds, variant, options,
                                           evaluation::segmentation_name(features));
  std::string what = "model file";
  if (names_plain_file(a.out)) {
    learning::save_model(model, a.out);
  } else {
    learning::TrainingRecord record;
    record.training_folds = training_folds;
    for (int k : training_folds) record.training_subjects.push_back(folds.folds[k].subject);
    record.options = options;
    learning::save_model_folder(a.out, model, record);
    const auto stumps = learning::bin_stumps_beside(model.features_source).size();
    what = "model folder, " + (stumps ? std::to_string(stumps) + " bin-threshold files" : std::string("no bin thresholds"));
  }
  std::cout << "saved " << a.out << " (" << what << "; " << model.w.size() << " weights, " << model.iterations
            << " SSVM iterations" << (model.converged ? "" : ", NOT converged") << ")\n";
}

void add_train(CLI::App& root) {
  auto a = std::make_shared<Args>();
  auto* cmd = root.add_subcommand(
      "train",
      "Train a labeling model on a CAD-120 features folder and save it: the SSVM (1-slack cutting\n"
      "plane, C, epsilon, QPBO oracle) on the fold files of the training subjects, then the\n"
      "high-level activity SVM on its predictions for their cvfold (held-out) videos and on each\n"
      "training subject's videos labelled by an SSVM of the other subjects (--activity-training).\n"
      "--fold K leaves subject K out, as one fold of `afford evaluate`; --subjects picks any set;\n"
      "without either all four subjects are used. The model records the layout, labels, videos and settings;\n"
      "the folder's manifest also the subjects, options, bin thresholds and a checksum of each file.");
  cmd->add_option("FEATURES_FOLDER", a->features, "folder with CAD120.mat")->capture_default_str();
  cmd->add_option("--out,-o", a->out,
                  "model folder to write (model.txt, the features' binStumps*.txt, manifest.txt); "
                  "a name with an extension (model.txt) or an existing file writes the model file alone")
      ->capture_default_str();
  cmd->add_option("--fold", a->fold, "leave out subject K (1..4); 0 = train on all subjects")
      ->capture_default_str();
  cmd->add_option("--subjects", a->subjects,
                  "train on these folds only (comma list of fold numbers 1..4, e.g. 2,3); "
                  "excludes --fold");
  cmd->add_option("--activity-training", a->activity_training,
                  "rows of the activity SVM: cvfold (the SSVM's predictions for the training "
                  "subjects' cvfold videos), cross-subject (each training subject labelled by an SSVM "
                  "of the other training subjects: one more SSVM training per subject, 3 with --fold, "
                  "4 without), cross-subject+cvfold (both; as afford evaluate), truth+cvfold (the true "
                  "labels of the training subjects' videos and the cvfold predictions, C on the latter)")
      ->capture_default_str();
  cmd->add_option("--folds", a->folds, "folder with the fold lists (default: FEATURES_FOLDER/../../folds)");
  cmd->add_option("--variant", a->variant,
                  "model variant: full, nodes_only, object_only, sub_activity_only, no_temporal, "
                  "no_object_object")
      ->capture_default_str();
  cmd->add_option("--C", a->train.ssvm.C, "SSVM regularisation C")->capture_default_str();
  cmd->add_option("--epsilon", a->train.ssvm.epsilon, "SSVM stopping tolerance")->capture_default_str();
  cmd->add_option("--oracle", a->train.ssvm.oracle, "loss-augmented inference: qpbo, lp, exact, glpk")
      ->capture_default_str();
  cmd->add_option("--jobs,-j", a->train.jobs, "threads (0 = all cores)")->capture_default_str();
  cmd->add_option("--max-iterations", a->train.ssvm.max_iterations,
                  "SSVM cap on cutting planes (cached ones included)")
      ->capture_default_str();
  cmd->add_option("--cache", a->train.ssvm.cache_size, "SSVM constraint cache per video (0 = plain 1-slack)")
      ->capture_default_str();
  afford::cli::add_learner_options(cmd, a->train.ssvm);
  cmd->add_flag("--quiet,-q", a->quiet, "no per-iteration progress");
  cmd->add_flag("--if-missing", a->if_missing,
                "reuse --out when it already holds a model of the same variant and training folds "
                "(checked: a damaged model or other settings is an error); train only when it is absent");
  cmd->callback([a] { run(*a); });
}

AFFORD_REGISTER_VERB("train", add_train);

}  // namespace train_verb
