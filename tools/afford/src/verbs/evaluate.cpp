// `afford evaluate`: the paper's 4-fold leave-one-subject-out evaluation on a features folder,
// printing the paper's table and writing results.csv, results.md, confusion matrices and models.
#include <chrono>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include "afford_dataset/dataset.hpp"
#include "afford_dataset/labels.hpp"
#include "afford_evaluation/data_location.hpp"
#include "afford_evaluation/paper_reference.hpp"
#include "afford_evaluation/protocol.hpp"
#include "afford_evaluation/results.hpp"
#include "afford_files/atomic_write.hpp"
#include "afford_learning/model/training_options.hpp"
#include "learner_options.hpp"
#include "verb_registry.hpp"

namespace evaluate_verb {

namespace fs = std::filesystem;
using namespace afford;

struct Args {
  std::string features = evaluation::default_features_folder().string();
  std::string out, folds, rows = "all", train_set = "folds";
  learning::TrainOptions train;  // its defaults are the options' defaults
  std::string activity_training = learning::to_string(train.activity);
  bool verbose = false, compare_activity = false;
  int fold = 0;  // 1..4: that fold alone
};

// The command as results.md records it: the options that differ from the defaults.
std::string command_line(const Args& a) {
  const learning::TrainOptions defaults;
  std::string c = "afford evaluate " + a.features;
  if (a.rows != "all") c += " --rows " + a.rows;
  if (a.train_set != "folds") c += " --train-set " + a.train_set;
  if (a.train.ssvm.oracle != defaults.ssvm.oracle) c += " --oracle " + a.train.ssvm.oracle;
  if (a.train.ssvm.cache_size != defaults.ssvm.cache_size) c += " --cache " + std::to_string(a.train.ssvm.cache_size);
  if (a.train.ssvm.learner != defaults.ssvm.learner)
    c += " --learner " + a.train.ssvm.learner + " --bcfw-batch " + std::to_string(a.train.ssvm.bcfw_batch);
  if (a.activity_training != learning::to_string(defaults.activity))
    c += " --activity-training " + a.activity_training;
  if (a.fold) c += " --fold " + std::to_string(a.fold);
  return c;
}

template <std::size_t N>
std::vector<std::string> names(const std::array<std::string_view, N>& a) {
  return {a.begin(), a.end()};
}

std::string paper_markdown(const std::vector<evaluation::RowResult>& rows) {
  std::ostringstream md;
  md << "| method (paper, ground-truth segmentation) | aff. micro P/R | aff. macro P | aff. macro R "
        "| sub-act. micro P/R | sub-act. macro P | sub-act. macro R | high-level micro P/R "
        "| high-level macro P | high-level macro R |\n|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& r : rows)
    if (const auto p = evaluation::paper_row(r.name)) {
      md << "| " << r.name;
      for (const char* v : *p) md << " | " << v;
      md << " |\n";
    }
  return md.str();
}

// " (full model, exact oracle: exact)" for the rows that train with an oracle or a training
// set of their own.
std::string own_settings(const std::vector<evaluation::RowSpec>& rows) {
  std::string s;
  for (const auto& r : rows) {
    std::string own = r.oracle;
    if (r.all_training_videos) own += (own.empty() ? "" : ", ") + std::string("all 93 videos");
    if (!own.empty()) s += (s.empty() ? "" : "; ") + r.name + ": " + own;
  }
  return s.empty() ? s : " (" + s + ")";
}

void run(const Args& a, const std::string& command_line) {
  const fs::path features(a.features);
  const fs::path folds_dir = a.folds.empty() ? evaluation::default_folds_folder(features) : fs::path(a.folds);
  if (const auto missing = evaluation::missing_data(features, folds_dir))
    throw cli::ExitError{2, *missing};
  std::vector<evaluation::RowSpec> rows;
  try {
    rows = evaluation::select_rows(a.rows);
  } catch (const std::invalid_argument& e) {
    throw cli::ExitError{2, std::string("--rows: ") + e.what()};
  }
  if (a.train_set != "folds" && a.train_set != "all")
    throw cli::ExitError{2, "--train-set must be 'folds' (the authors' 63 videos) or 'all' (93)"};
  if (a.fold < 0 || a.fold > 4) throw cli::ExitError{2, "--fold must be 1..4"};
  evaluation::ProtocolOptions opt;
  opt.train = a.train;
  opt.only_fold = a.fold - 1;
  try {
    opt.train.activity = learning::parse_activity_training(a.activity_training);
  } catch (const std::invalid_argument& e) {
    throw cli::ExitError{2, std::string("--activity-training: ") + e.what()};
  }
  const std::string name = evaluation::segmentation_name(features);
  const fs::path out = a.out.empty() ? fs::path("results") / name : fs::path(a.out);

  std::cerr << "afford evaluate: reading " << features.string() << "\n";
  const auto t0 = std::chrono::steady_clock::now();
  const auto data = dataset::read_features(features);
  const auto folds = dataset::read_folds(folds_dir, data);
  for (const auto& n : folds.notes) std::cerr << "  note: " << n << "\n";
  std::cerr << "  " << data.videos.size() << " videos; 4 folds from " << folds_dir.string()
            << "; writing to " << out.string() << "\n";
  fs::create_directories(out / "confusion");

  opt.train.include_cvfold = a.train_set == "all";
  opt.train.log = &std::cerr;
  opt.train.progress = a.verbose ? &std::cerr : nullptr;
  opt.compare_activity_training = a.compare_activity;
  opt.models_dir = out / "models";
  opt.segmentation = name;

  std::vector<evaluation::RowResult> results;
  for (const auto& row : rows) {
    std::cerr << "row '" << row.name << "'\n";
    results.push_back(evaluation::evaluate_row(data, folds, row, opt));
    const auto& r = results.back();
    const std::array<std::vector<std::string>, 3> class_names = {
        names(dataset::kAffordanceNames), names(dataset::kSubActivityNames),
        names(dataset::kActivityNames)};
    for (int t = 0; t < 3; ++t) {
      const auto task = static_cast<evaluation::Task>(t);
      if (!r.has(task)) continue;
      const auto base = out / "confusion" / (r.key + "_" + evaluation::kTaskNames[t]);
      const auto m = r.confusion(task);
      evaluation::write_confusion_csv(base.string() + ".csv", m, class_names[t]);
      evaluation::write_confusion_png(base.string() + ".png", m, class_names[t],
                                      r.name + ": " + evaluation::kTaskNames[t] + " (" + name + ")");
    }
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  std::cout << "\nCAD-120 " << name << ", 4-fold leave-one-subject-out (SSVM C=" << a.train.ssvm.C
            << ", eps=" << a.train.ssvm.epsilon << ", oracle " << a.train.ssvm.oracle << own_settings(rows)
            << ", test engine "
            << a.train.engine
            << ", training set: " << (a.train_set == "all" ? "all 93 training-subject videos" : "fold files (63 videos)")
            << ")\n";
  evaluation::print_table(std::cout, results);
  std::cout << "\n" << seconds << " s in all\n";

  evaluation::write_results_csv(out / "results.csv", results);
  files::AtomicFile results_md(out / "results.md");
  std::ostream& md = results_md.stream();
  md << "# CAD-120 `" << name << "`: 4-fold leave-one-subject-out\n\n"
     << "Made by `" << command_line << "` in " << static_cast<int>(seconds) << " s. "
     << "Mean ± standard error (population SD / √4) over the 4 test subjects, in %.\n\n"
     << evaluation::markdown_table(results) << "\n"
     << "For comparison, the paper's table (ground-truth segmentation):\n\n"
     << paper_markdown(results);
  results_md.commit();
  std::cerr << "wrote " << (out / "results.csv").string() << ", results.md, confusion/, models/\n";
}

void add_evaluate(CLI::App& root) {
  auto a = std::make_shared<Args>();
  auto* cmd = root.add_subcommand(
      "evaluate",
      "Run the paper's evaluation on a CAD-120 features folder: for each of the 4 subjects, train\n"
      "the SSVM on the other three (1-slack cutting plane, QPBO oracle), label the test subject\n"
      "with exact MAP inference, classify its high-level activities (activity SVM trained on\n"
      "cross-subject predictions, see --activity-training), and print the paper's table\n"
      "(max class, SVM multiclass (nodes only), object only, sub-activity only, no temporal\n"
      "interactions, no object interactions, full model; micro P/R, macro P, macro R, mean ±\n"
      "standard error over folds), plus macro-F1 and segmental F1@{0.10,0.25,0.50}.\n"
      "Writes results.csv (row,task,metric,mean,se), results.md, confusion/*.csv|png and models/.");
  cmd->add_option("FEATURES_FOLDER", a->features,
                  "folder with CAD120.mat (ground truth or an automatic segmentation)")
      ->capture_default_str();
  cmd->add_option("--out", a->out, "output folder (default: ./results/<features folder name>)");
  cmd->add_option("--folds", a->folds, "folder with fold1-4.txt, cvfold1-4.txt (default: FEATURES_FOLDER/../../folds)");
  cmd->add_option("--rows", a->rows,
                  "comma list of rows: max_class, nodes_only, nodes_only_tuned (per-node linear SVMs, C by leave-one-subject-out on the training subjects), object_only, sub_activity_only, "
                  "no_temporal, no_object_object, full (default: all: the paper's table); beyond the paper: full_exact (the full model's SSVMs trained with "
                  "exact loss-augmented MAP instead of the authors' QPBO relaxation), full_exact_all (that, every SSVM trained on all 93 "
                  "training-subject videos: fold and cvfold files)")
      ->capture_default_str();
  cmd->add_option("--jobs,-j", a->train.jobs, "threads for oracle calls and labeling (0 = all cores)")
      ->capture_default_str();
  cmd->add_option("--C", a->train.ssvm.C, "SSVM regularisation C (the authors': 0.1)")->capture_default_str();
  cmd->add_option("--epsilon", a->train.ssvm.epsilon, "SSVM stopping tolerance")->capture_default_str();
  cmd->add_option("--oracle", a->train.ssvm.oracle, "loss-augmented inference engine: qpbo, lp, exact, glpk")
      ->capture_default_str();
  cmd->add_option("--engine", a->train.engine, "test-time MAP engine: exact, glpk")->capture_default_str();
  cmd->add_option("--train-set", a->train_set,
                  "folds: the other subjects' fold files (63 videos, as the authors); all: also "
                  "their cvfold files (93)")
      ->capture_default_str();
  cmd->add_option("--max-iterations", a->train.ssvm.max_iterations, "SSVM cap on cutting planes (cached ones included)")->capture_default_str();
  cmd->add_option("--cache", a->train.ssvm.cache_size,
                  "SSVM constraint cache per video (SVMstruct -w 4 style; 0 = plain -w 3 as the "
                  "authors; same eps guarantee, fewer oracle calls)")
      ->capture_default_str();
  afford::cli::add_learner_options(cmd, a->train.ssvm);
  cmd->add_flag("--compare-activity-training", a->compare_activity,
               "also report (in the log) the high-level accuracy of an activity SVM trained on "
               "the predictions for all training-subject videos, not only the held-out ones");
  cmd->add_option("--activity-training", a->activity_training,
                  "rows of the high-level activity SVM: cvfold = the fold's SSVM labels the training\n"
                  "subjects' cvfold videos (30; cleaner than a new subject's labels, 3 chunks);\n"
                  "cross-subject = each training subject's 31 videos labelled by an SSVM of the two\n"
                  "other training subjects, C and 1..5 chunks chosen by leave-one-subject-out on\n"
                  "them; cross-subject+cvfold = both row sets (groundtruth: 87.9 against 79.8 for\n"
                  "cvfold). The cross-subject modes cost 6 more SSVM trainings per row, on 42\n"
                  "videos each (2 subjects), shared by the 4 folds: ~2.5-6 min each at -j 1;\n"
                  "truth+cvfold = the true labels of all training-subject videos plus the cvfold\n"
                  "predictions, C chosen on the latter (no extra SSVM; the cheap choice on simulated\n"
                  "recordings, where 30 cvfold rows are one video per activity and subject)")
      ->capture_default_str();
  cmd->add_option("--fold", a->fold,
                  "evaluate fold K (1..4) alone: e.g. the folder `afford featurize` fitted without "
                  "subject K, the fold whose figures are honest there (default: all four)");
  cmd->add_flag("--verbose,-v", a->verbose, "print every SSVM iteration");
  cmd->callback([a] { run(*a, command_line(*a)); });
}

AFFORD_REGISTER_VERB("evaluate", add_evaluate);

}  // namespace evaluate_verb
