// `afford train`: train one model (SSVM weights + high-level activity classifier) and save it.
#include <iostream>
#include <memory>

#include "afford_dataset/dataset.hpp"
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
  std::string out = "model.txt", folds, variant = "full", oracle = "qpbo";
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
  const auto data = dataset::read_features(features);
  const auto folds = dataset::read_folds(folds_dir, data);
  // One fold: its training set and held-out set. All: every subject's fold files for the SSVM and
  // every cvfold file for the activity classifier (the same split, with no test subject).
  std::vector<std::string> train_ids, held_ids;
  for (int k = 0; k < 4; ++k) {
    const auto& f = folds.folds[k];
    if (a.fold) {
      if (k + 1 != a.fold) continue;
      train_ids = f.train;
      held_ids = f.held_out;
    } else {
      train_ids.insert(train_ids.end(), f.fold.begin(), f.fold.end());
      held_ids.insert(held_ids.end(), f.cvfold.begin(), f.cvfold.end());
    }
  }
  const auto train = lookup(data, train_ids), held = lookup(data, held_ids);
  std::cerr << "afford train: " << options.name() << " model on " << train.size()
            << " videos of " << features.string() << ", activity classifier on " << held.size()
            << " held-out videos\n";
  learning::TrainOptions to;
  to.C = a.C;
  to.epsilon = a.epsilon;
  to.oracle = a.oracle;
  to.jobs = a.jobs;
  to.max_iterations = a.max_iterations;
  to.cache_size = a.cache;
  to.progress = a.quiet ? nullptr : &std::cerr;
  const std::string name = fs::weakly_canonical(fs::absolute(features)).filename().string();
  const auto model = learning::train_model(data, train, held, options, to, name);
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
      "high-level activity SVM on its predictions for their cvfold (held-out) videos.\n"
      "--fold K leaves subject K out, as one fold of `afford evaluate`; without it all four\n"
      "subjects are used. The model file records the layout, labels, videos and settings.");
  cmd->add_option("FEATURES_FOLDER", a->features, "folder with CAD120.mat")->capture_default_str();
  cmd->add_option("--out,-o", a->out, "model file to write")->capture_default_str();
  cmd->add_option("--fold", a->fold, "leave out subject K (1..4); 0 = train on all subjects")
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
