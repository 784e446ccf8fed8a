// The speed benchmark of the evaluation (`afford bench evaluate`): the full 4-fold training +
// evaluation (SSVM training with the QPBO oracle, exact MAP labeling, high-level classifier,
// metrics) of the chosen rows on a features folder, timed against a baseline of the same run, the
// max-class row (reading the data and running the protocol without any learning), and against the
// goals: 2 minutes and 1 GiB on 2 cores. Wall time by the steady clock, memory as the process's
// peak resident set (getrusage ru_maxrss). The load average is printed before and after: the
// machine may be shared, so only the ratios of one run compare.
#pragma once

#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

#include "afford_evaluation/protocol.hpp"

namespace afford::evaluation {

inline constexpr double kEvaluationGoalSeconds = 120.0;
inline constexpr double kEvaluationGoalMiB = 1024.0;

struct SpeedBenchmark {
  std::filesystem::path features, folds;  // a features folder and its fold lists (both checked)
  std::vector<RowSpec> rows;              // the rows timed (select_rows)
  std::string rows_list;                  // as given, for the report
  ProtocolOptions protocol;               // train.log and train.progress are used as given
};

// Reads the data, runs the baseline and the rows, prints the rows' table, then the timings, their
// ratios to the baseline and the goals, the peak memory, each fold's training time and SSVM
// iterations, and the load average. Throws what reading the data or the protocol throws.
void run_speed_benchmark(const SpeedBenchmark& bench, std::ostream& out);

}  // namespace afford::evaluation
