// Benchmark of the full 4-fold training + evaluation (SSVM training with the QPBO oracle, exact
// MAP labeling, high-level classifier, metrics) on a features folder: wall time and peak memory
// (getrusage ru_maxrss), printed as ratios to the goals (2 minutes, 1 GiB on 2 cores, issue 7)
// and to the max-class baseline measured in the same run (the cost of reading the data and
// running the protocol without any learning). The settings default to `afford evaluate`'s
// (learning::TrainOptions: constraint cache 5, cap 20000 planes, cross-subject+cvfold activity
// rows: 6 pair SSVMs on top of the 4 fold SSVMs), so it times the main job's full-model row; `--activity-training
// cvfold` times the cheaper scheme (4 SSVMs):
//
//   build/afford_evaluation/bench_evaluate ../shared/cad120/features/groundtruth --jobs 2
//
// It also prints the load average before and after (the machine is shared: timings are only
// comparable under similar load) and each fold's training + labeling time and SSVM iterations.
//
//   bench_evaluate [FEATURES_FOLDER] [--rows full] [--jobs 2] [--folds DIR] [--verbose]
//                  [--cache 5] [--max-iterations 20000] [--activity-training cross-subject+cvfold]
#include <sys/resource.h>

#include <cstdio>
#include <cstdlib>

#include <chrono>
#include <cstring>
#include <iostream>
#include <string>

#include "afford_dataset/dataset.hpp"
#include "afford_evaluation/data_location.hpp"
#include "afford_evaluation/protocol.hpp"
#include "afford_learning/model/training_options.hpp"

using namespace afford;

namespace {

double peak_rss_mib() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss / 1024.0;  // ru_maxrss is in KiB on Linux
}

std::string load_average() {
  double l[3] = {0, 0, 0};
  if (getloadavg(l, 3) != 3) return "unknown";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.2f %.2f %.2f", l[0], l[1], l[2]);
  return buf;
}

double now_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace

int main(int argc, char** argv) {
  std::string features = evaluation::default_features_folder().string(), rows = "full", folds;
  bool verbose = false;
  evaluation::ProtocolOptions opt;  // as `afford evaluate`, but 2 threads
  opt.train.jobs = 2;
  std::string activity = learning::to_string(opt.train.activity);
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--rows" && i + 1 < argc) rows = argv[++i];
    else if (a == "--jobs" && i + 1 < argc) opt.train.jobs = std::stoi(argv[++i]);
    else if (a == "--folds" && i + 1 < argc) folds = argv[++i];
    else if (a == "--verbose") verbose = true;
    else if (a == "--cache" && i + 1 < argc) opt.train.ssvm.cache_size = std::stoi(argv[++i]);
    else if (a == "--max-iterations" && i + 1 < argc) opt.train.ssvm.max_iterations = std::stoi(argv[++i]);
    else if (a == "--activity-training" && i + 1 < argc) activity = argv[++i];
    else if (a == "--help" || a == "-h") {
      std::cout << "bench_evaluate [FEATURES_FOLDER] [--rows full] [--jobs 2] [--folds DIR] [--verbose] [--cache 5] "
                   "[--max-iterations 20000] [--activity-training cvfold|cross-subject|cross-subject+cvfold|truth+cvfold]\n";
      return 0;
    } else features = a;
  }
  const auto folds_dir = folds.empty() ? evaluation::default_folds_folder(features) : std::filesystem::path(folds);
  if (const auto missing = evaluation::missing_data(features, folds_dir)) {
    std::cerr << "bench_evaluate: " << *missing << "\n";
    return 2;
  }
  try {
    const std::string load_before = load_average();
    const double t0 = now_s();
    const auto data = dataset::read_features(features);
    const auto fl = dataset::read_folds(folds_dir, data);
    const double t_read = now_s() - t0;
    opt.train.activity = learning::parse_activity_training(activity);
    const double t1 = now_s();
    const auto base = evaluation::evaluate_row(data, fl, evaluation::select_rows("max_class")[0], opt);
    const double t_base = now_s() - t1 + t_read;
    std::vector<evaluation::RowResult> results{base};
    const double t2 = now_s();
    opt.train.log = &std::cerr;
    opt.train.progress = verbose ? &std::cerr : nullptr;
    for (const auto& row : evaluation::select_rows(rows))
      results.push_back(evaluation::evaluate_row(data, fl, row, opt));
    const double t_eval = now_s() - t2 + t_read;
    const double rss = peak_rss_mib();
    evaluation::print_table(std::cout, results);
    std::printf("\nbench evaluate (%s, rows %s, %d jobs, activity rows %s):\n", features.c_str(), rows.c_str(),
                opt.train.jobs, activity.c_str());
    std::printf("  read features + folds     %8.2f s\n", t_read);
    std::printf("  baseline (read + max class, 4 folds) %8.2f s\n", t_base);
    std::printf("  read + 4-fold train + evaluate       %8.2f s   = %.2fx the baseline, %.2fx the 120 s goal\n",
                t_eval, t_eval / t_base, t_eval / 120.0);
    std::printf("  peak memory (getrusage)   %8.1f MiB = %.2fx the 1024 MiB goal\n", rss, rss / 1024.0);
    for (std::size_t r = 1; r < results.size(); ++r)
      for (std::size_t k = 0; k < results[r].folds.size(); ++k) {
        const auto& f = results[r].folds[k];
        std::printf("  %s fold %zu: train + label %.1f s, %d SSVM iterations%s\n",
                    results[r].key.c_str(), k + 1, f.train_seconds, f.iterations,
                    f.converged ? "" : " (NOT converged)");
      }
    std::printf("  load average (1, 5, 15 min) before %s, after %s; cache %d, cap %d\n",
                load_before.c_str(), load_average().c_str(), opt.train.ssvm.cache_size,
                opt.train.ssvm.max_iterations);
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "bench_evaluate: " << e.what() << "\n";
    return 1;
  }
}
