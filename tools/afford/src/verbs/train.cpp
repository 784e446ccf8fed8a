// `afford train`: train one model (SSVM weights + high-level activity classifier) and save it.
#include <algorithm>
#include <iostream>
#include <memory>
#include <sstream>

#include "afford_dataset/dataset.hpp"
#include "afford_evaluation/cross_subject.hpp"
#include "afford_evaluation/data_location.hpp"
#include "afford_learning/model_file.hpp"
#include "afford_learning/model_training.hpp"
#include "afford_mrf/model_options.hpp"
#include "verb_registry.hpp"

namespace {

namespace fs = std::filesystem;
using namespace afford;

struct Args {
  std::string features = evaluation::default_features_folder().string();
  std::string out = "model.txt", folds, variant = "full", oracle = "qpbo", subjects,
              activity_training = "cross-subject+cvfold";
  int fold = 0, jobs = 0, max_iterations = 20000, cache = 5;
  double C = 0.1, epsilon = 0.01;
  bool quiet = false;
};

std::vector<const dataset::Video*> lookup(const dataset::Dataset& d,
                                          const std::vector<std::string>& ids) {
  std::vector<const dataset::Video*> out;
  for (const auto& id : ids)
    if (const auto* v = d.find(id)) out.push_back(v);
  return out;
}

void run(const Args& a) {
  const fs::path features(a.features);
  const fs::path folds_dir = a.folds.empty() ? evaluation::default_folds_folder(features) : fs::path(a.folds);
  if (const auto missing = evaluation::missing_data(features, folds_dir))
    throw cli::ExitError{2, *missing};
  mrf::ModelOptions options;
  try {
    options = mrf::ModelOptions::from_name(a.variant);
  } catch (const std::invalid_argument& e) {
    throw cli::ExitError{2, std::string("--variant: ") + e.what()};
  }
  if (a.fold < 0 || a.fold > 4) throw cli::ExitError{2, "--fold must be 1..4 (or 0 for all subjects)"};
  if (a.fold && !a.subjects.empty()) throw cli::ExitError{2, "--fold and --subjects exclude each other"};
  evaluation::ActivityTraining activity_training{};
  try {
    activity_training = evaluation::parse_activity_training(a.activity_training);
  } catch (const std::invalid_argument& e) {
    throw cli::ExitError{2, std::string("--activity-training: ") + e.what()};
  }
  // The training folds (0..3): --subjects, all but --fold, or all four.
  std::vector<int> training_folds;
  if (!a.subjects.empty()) {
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
  } else {
    for (int k = 0; k < 4; ++k)
      if (k + 1 != a.fold) training_folds.push_back(k);
  }
  if (activity_training != evaluation::ActivityTraining::cvfold && training_folds.size() < 2)
    throw cli::ExitError{2, "--activity-training " + a.activity_training + " needs at least 2 subjects"};
  const auto data = dataset::read_features(features);
  const auto folds = dataset::read_folds(folds_dir, data);
  // The SSVM trains on the training folds' fold files; the activity classifier on its predictions
  // for their cvfold files (cvfold) or on cross-subject predictions (cross_subject.hpp).
  std::vector<std::string> train_ids, held_ids;
  for (int k : training_folds) {
    const auto& f = folds.folds[k];
    train_ids.insert(train_ids.end(), f.fold.begin(), f.fold.end());
    held_ids.insert(held_ids.end(), f.cvfold.begin(), f.cvfold.end());
  }
  const auto train = lookup(data, train_ids), held = lookup(data, held_ids);
  std::cerr << "afford train: " << options.name() << " model on " << train.size()
            << " videos of " << features.string() << ", activity classifier on "
            << (activity_training == evaluation::ActivityTraining::cvfold
                    ? std::to_string(held.size()) + " held-out videos"
                    : evaluation::to_string(activity_training) + " predictions")
            << "\n";
  learning::TrainOptions to;
  to.C = a.C;
  to.epsilon = a.epsilon;
  to.oracle = a.oracle;
  to.jobs = a.jobs;
  to.max_iterations = a.max_iterations;
  to.cache_size = a.cache;
  to.progress = a.quiet ? nullptr : &std::cerr;
  const std::string name = fs::weakly_canonical(fs::absolute(features)).filename().string();
  const bool cvfold = activity_training == evaluation::ActivityTraining::cvfold;
  auto model = learning::train_model(data, train, cvfold ? held : decltype(held){}, options, to, name);
  if (!cvfold) {
    evaluation::InnerModels inner(data, folds, options, to, name, false, &std::cerr);
    std::vector<learning::ActivityExample> cv;
    if (activity_training == evaluation::ActivityTraining::cross_subject_and_cvfold)
      cv = evaluation::labelled_examples(model, held, to.engine, to.jobs);
    model.activity = evaluation::train_activity(activity_training, inner, training_folds, cv,
                                                to.engine, to.jobs);
  }
  learning::save_model(model, a.out);
  std::cout << "saved " << a.out << " (" << model.w.size() << " weights, " << model.iterations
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
      "without either all four subjects are used. The model file records the layout, labels, videos and settings.");
  cmd->add_option("FEATURES_FOLDER", a->features, "folder with CAD120.mat")->capture_default_str();
  cmd->add_option("--out,-o", a->out, "model file to write")->capture_default_str();
  cmd->add_option("--fold", a->fold, "leave out subject K (1..4); 0 = train on all subjects")
      ->capture_default_str();
  cmd->add_option("--subjects", a->subjects,
                  "train on these folds only (comma list of fold numbers 1..4, e.g. 2,3); "
                  "excludes --fold");
  cmd->add_option("--activity-training", a->activity_training,
                  "rows of the activity SVM: cvfold (the SSVM's predictions for the training "
                  "subjects' cvfold videos), cross-subject (each training subject labelled by an SSVM "
                  "of the other training subjects: one more SSVM training per subject, 3 with --fold, "
                  "4 without), cross-subject+cvfold (both; as afford evaluate)")
      ->capture_default_str();
  cmd->add_option("--folds", a->folds, "folder with the fold lists (default: FEATURES_FOLDER/../../folds)");
  cmd->add_option("--variant", a->variant,
                  "model variant: full, nodes_only, object_only, sub_activity_only, no_temporal, "
                  "no_object_object")
      ->capture_default_str();
  cmd->add_option("--C", a->C, "SSVM regularisation C")->capture_default_str();
  cmd->add_option("--epsilon", a->epsilon, "SSVM stopping tolerance")->capture_default_str();
  cmd->add_option("--oracle", a->oracle, "loss-augmented inference: qpbo, lp, exact, glpk")
      ->capture_default_str();
  cmd->add_option("--jobs,-j", a->jobs, "threads (0 = all cores)")->capture_default_str();
  cmd->add_option("--max-iterations", a->max_iterations, "SSVM cap on cutting planes (cached ones included)")->capture_default_str();
  cmd->add_option("--cache", a->cache, "SSVM constraint cache per video (0 = plain 1-slack)")
      ->capture_default_str();
  cmd->add_flag("--quiet,-q", a->quiet, "no per-iteration progress");
  cmd->callback([a] { run(*a); });
}

AFFORD_REGISTER_VERB("train", add_train);

}  // namespace
