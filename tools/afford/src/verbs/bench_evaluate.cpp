// `afford bench evaluate`: wall time and peak memory of the paper's 4-fold training + evaluation
// against the goals (2 minutes, 1 GiB on 2 cores) and against the max-class baseline of the same
// run (afford_evaluation/speed_benchmark.hpp does the work). The options are `afford evaluate`'s,
// with the defaults of learning::TrainOptions, so by default it times the main job's full-model row.
#include <iostream>
#include <memory>

#include "afford_evaluation/data_location.hpp"
#include "afford_evaluation/speed_benchmark.hpp"
#include "afford_learning/model/training_options.hpp"
#include "learner_options.hpp"
#include "verb_registry.hpp"
#include "verbs/bench.hpp"

namespace bench_evaluate_verb {

namespace evaluation = afford::evaluation;
namespace learning = afford::learning;
using afford::cli::ExitError;

struct Args {
  std::string features = evaluation::default_features_folder().string();
  std::string folds, rows = "full";
  evaluation::ProtocolOptions protocol;  // its defaults are the library's
  std::string activity_training = learning::to_string(protocol.train.activity);
  bool verbose = false;
};

void run(Args& a) {
  evaluation::SpeedBenchmark b;
  try {
    b.rows = evaluation::select_rows(a.rows);
  } catch (const std::invalid_argument& e) {
    throw ExitError{2, std::string("--rows: ") + e.what()};
  }
  b.rows_list = a.rows;
  b.protocol = a.protocol;
  try {
    b.protocol.train.activity = learning::parse_activity_training(a.activity_training);
  } catch (const std::invalid_argument& e) {
    throw ExitError{2, std::string("--activity-training: ") + e.what()};
  }
  // The arguments first, then the data: a typo is reported before a missing folder.
  b.features = a.features;
  b.folds = a.folds.empty() ? evaluation::default_folds_folder(b.features) : std::filesystem::path(a.folds);
  if (const auto missing = evaluation::missing_data(b.features, b.folds)) throw ExitError{2, *missing};
  b.protocol.train.log = &std::cerr;
  b.protocol.train.progress = a.verbose ? &std::cerr : nullptr;
  try {
    evaluation::run_speed_benchmark(b, std::cout);
  } catch (const std::exception& e) {
    throw ExitError{1, std::string("bench evaluate: ") + e.what()};
  }
}

void add_bench_evaluate(CLI::App& root) {
  auto a = std::make_shared<Args>();
  auto* cmd = afford::cli::bench_command(root)->add_subcommand(
      "evaluate",
      "Wall time and peak memory (getrusage) of the 4-fold training + evaluation of the given rows\n"
      "(`afford evaluate`'s protocol: SSVM with the QPBO oracle, exact MAP labeling, activity SVM,\n"
      "metrics), as ratios to the max-class baseline of the same run (reading the data and the\n"
      "protocol without learning) and to the goals (120 s, 1 GiB on 2 cores); prints the rows'\n"
      "table, each fold's training time and SSVM iterations, and the load average before and after");
  cmd->add_option("FEATURES_FOLDER", a->features, "folder with CAD120.mat (ground truth or an automatic segmentation)")
      ->capture_default_str();
  cmd->add_option("--folds", a->folds, "folder with fold1-4.txt, cvfold1-4.txt (default: FEATURES_FOLDER/../../folds)");
  cmd->add_option("--rows", a->rows, "comma list of the rows timed (as `afford evaluate --rows`)")->capture_default_str();
  auto& train = a->protocol.train;
  cmd->add_option("--jobs,-j", train.jobs, "threads for oracle calls and labeling (0 = all cores)")->capture_default_str();
  cmd->add_option("--cache", train.ssvm.cache_size, "SSVM constraint cache per video (0 = plain -w 3)")
      ->capture_default_str();
  cmd->add_option("--max-iterations", train.ssvm.max_iterations, "SSVM cap on cutting planes (cached ones included)")
      ->capture_default_str();
  afford::cli::add_learner_options(cmd, train.ssvm);
  cmd->add_option("--activity-training", a->activity_training,
                  "rows of the high-level activity SVM: cvfold or truth+cvfold (4 SSVMs in all),\n"
                  "cross-subject or cross-subject+cvfold (6 more SSVMs, on the training subjects' pairs)")
      ->capture_default_str();
  cmd->add_flag("--verbose,-v", a->verbose, "print every SSVM iteration");
  cmd->callback([a] { run(*a); });
}

AFFORD_REGISTER_VERB("bench evaluate", add_bench_evaluate);

}  // namespace bench_evaluate_verb
