#include "afford_evaluation/speed_benchmark.hpp"

#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>

#include "afford_dataset/dataset.hpp"
#include "afford_evaluation/results.hpp"

namespace afford::evaluation {

namespace {

double peak_rss_mib() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) / 1024.0;  // ru_maxrss is in KiB on Linux
}

std::string load_average() {
  double l[3] = {0, 0, 0};
  if (getloadavg(l, 3) != 3) return "unknown";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.2f %.2f %.2f", l[0], l[1], l[2]);
  return buf;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// printf into a std::string (the report's columns are printf-aligned).
template <class... A>
std::string format(const char* f, A... a) {
  char buf[512];
  std::snprintf(buf, sizeof buf, f, a...);
  return buf;
}

}  // namespace

void run_speed_benchmark(const SpeedBenchmark& bench, std::ostream& out) {
  using Clock = std::chrono::steady_clock;
  const std::string load_before = load_average();
  const auto t0 = Clock::now();
  const auto data = dataset::read_features(bench.features);
  const auto folds = dataset::read_folds(bench.folds, data);
  const double t_read = seconds_since(t0);

  // Both figures include reading the data: the baseline is what any run of the protocol costs.
  const auto t1 = Clock::now();
  std::vector<RowResult> results{evaluate_row(data, folds, select_rows("max_class").front(), bench.protocol)};
  const double t_base = seconds_since(t1) + t_read;

  const auto t2 = Clock::now();
  for (const auto& row : bench.rows) results.push_back(evaluate_row(data, folds, row, bench.protocol));
  const double t_eval = seconds_since(t2) + t_read;
  const double rss = peak_rss_mib();

  print_table(out, results);
  const auto& train = bench.protocol.train;
  // Another learner than the authors' 1-slack cutting plane: the same rows with it, in this run,
  // after the first (whose peak memory is then already taken).
  const learning::SsvmOptions defaults;
  const bool compare = train.ssvm.learner != defaults.learner;
  std::vector<RowResult> baseline_learner;
  double t_cp = 0;
  if (compare) {
    ProtocolOptions cp = bench.protocol;
    cp.train.ssvm.learner = defaults.learner;
    const auto t3 = Clock::now();
    for (const auto& row : bench.rows) baseline_learner.push_back(evaluate_row(data, folds, row, cp));
    t_cp = seconds_since(t3) + t_read;
    out << "\nthe same rows with the " << defaults.learner << " learner:\n";
    print_table(out, baseline_learner);
  }
  out << format("\nbench evaluate (%s, rows %s, %d jobs, activity rows %s, learner %s):\n", bench.features.string().c_str(),
                bench.rows_list.c_str(), train.jobs, learning::to_string(train.activity).c_str(), train.ssvm.learner.c_str())
      << format("  read features + folds                %8.2f s\n", t_read)
      << format("  baseline (read + max class, 4 folds) %8.2f s\n", t_base)
      << format("  read + 4-fold train + evaluate       %8.2f s   = %.2fx the baseline, %.2fx the %.0f s goal\n",
                t_eval, t_eval / t_base, t_eval / kEvaluationGoalSeconds, kEvaluationGoalSeconds)
      << format("  peak memory (getrusage)              %8.1f MiB = %.2fx the %.0f MiB goal\n", rss,
                rss / kEvaluationGoalMiB, kEvaluationGoalMiB);
  if (compare)
    out << format("  the same rows, %-21s %8.2f s   = %.2fx this learner's time\n", (defaults.learner + ":").c_str(), t_cp,
                  t_cp / t_eval);
  const auto print_folds = [&](const std::vector<RowResult>& rows, const std::string& learner) {
    for (const auto& row : rows)
      for (std::size_t k = 0; k < row.folds.size(); ++k) {
        const auto& f = row.folds[k];
        out << format("  %s fold %zu (%s): train + label %.1f s, %d SSVM %s%s\n", row.key.c_str(), k + 1,
                      learner.c_str(), f.train_seconds, f.iterations, learner == "bcfw" ? "passes" : "iterations",
                      f.converged ? "" : " (NOT converged)");
      }
  };
  print_folds(std::vector<RowResult>(results.begin() + 1, results.end()), train.ssvm.learner);
  if (compare) print_folds(baseline_learner, defaults.learner);
  out << format("  load average (1, 5, 15 min) before %s, after %s; cache %d, cap %d\n", load_before.c_str(),
                load_average().c_str(), train.ssvm.cache_size, train.ssvm.max_iterations);
  out.flush();
}

}  // namespace afford::evaluation
