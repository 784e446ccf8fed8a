#include "afford_evaluation/results.hpp"

#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "afford_files/atomic_write.hpp"

namespace afford::evaluation {
namespace {

// The paper's three columns per task plus ours.
const std::array<const char*, 4> kMetrics = {"micro", "macro_p", "macro_r", "macro_f1"};

double metric_of(const Scores& s, int m) {
  switch (m) {
    case 0: return s.micro_p;  // micro P = micro R when every labelled node is predicted
    case 1: return s.macro_p;
    case 2: return s.macro_r;
    default: return s.macro_f1;
  }
}

MeanSe over_folds(const RowResult& row, Task t, int metric) {
  std::vector<double> v;
  for (const auto& f : row.folds) v.push_back(100.0 * metric_of(*f.scores[t], metric));
  return mean_se(v);
}

std::string cell(const MeanSe& v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f ± %.1f", v.mean, v.se);
  return buf;
}

}  // namespace

ConfusionMatrix RowResult::confusion(Task t) const {
  if (folds.empty()) return ConfusionMatrix();
  ConfusionMatrix sum(folds[0].confusion[t].classes());
  for (const auto& f : folds) sum += f.confusion[t];
  return sum;
}

std::vector<Figure> figures(const RowResult& row) {
  std::vector<Figure> out;
  for (int t = 0; t < 3; ++t) {
    if (!row.has(static_cast<Task>(t))) continue;
    for (int m = 0; m < 4; ++m)
      out.push_back({row.name, kTaskNames[t], kMetrics[m], over_folds(row, static_cast<Task>(t), m)});
    if (t == kSubActivity)
      for (int k = 0; k < 3; ++k) {
        std::vector<double> v;
        for (const auto& f : row.folds) v.push_back(100.0 * f.segmental_f1[k]);
        char name[16];
        std::snprintf(name, sizeof name, "f1@%.2f", kSegmentalOverlaps[k]);
        out.push_back({row.name, kTaskNames[t], name, mean_se(v)});
      }
  }
  return out;
}

void print_table(std::ostream& out, const std::vector<RowResult>& rows) {
  char buf[256];
  std::snprintf(buf, sizeof buf, "%-34s | %-38s | %-38s | %-38s\n", "", "affordance",
                "sub-activity", "high-level");
  out << buf;
  std::snprintf(buf, sizeof buf, "%-34s |", "method (mean ± s.e. over 4 folds, %)");
  out << buf;
  for (int t = 0; t < 3; ++t) out << "  micro P/R    macro P      macro R    |";
  out << "\n";
  for (const auto& row : rows) {
    std::snprintf(buf, sizeof buf, "%-34s |", row.name.c_str());
    out << buf;
    for (int t = 0; t < 3; ++t) {
      for (int m = 0; m < 3; ++m) {
        const std::string c = row.has(static_cast<Task>(t)) ? cell(over_folds(row, static_cast<Task>(t), m)) : "-";
        std::snprintf(buf, sizeof buf, " %-12s", c.c_str());
        out << buf;
      }
      out << " |";
    }
    out << "\n";
  }
  // The figures that compare with later work.
  out << "\nmacro-F1 and segmental F1 (sub-activity, over the segment sequence):\n";
  for (const auto& row : rows) {
    std::snprintf(buf, sizeof buf, "%-34s", row.name.c_str());
    out << buf;
    for (const auto& f : figures(row))
      if (f.metric != "micro" && f.metric != "macro_p" && f.metric != "macro_r")
        out << "  " << f.task << " " << f.metric << " " << cell(f.value);
    out << "\n";
  }
}

std::string markdown_table(const std::vector<RowResult>& rows) {
  std::ostringstream md;
  md << "| method | aff. micro P/R | aff. macro P | aff. macro R | sub-act. micro P/R | sub-act. macro P "
        "| sub-act. macro R | high-level micro P/R | high-level macro P | high-level macro R |\n";
  md << "|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& row : rows) {
    md << "| " << row.name;
    for (int t = 0; t < 3; ++t)
      for (int m = 0; m < 3; ++m)
        md << " | " << (row.has(static_cast<Task>(t)) ? cell(over_folds(row, static_cast<Task>(t), m)) : "-");
    md << " |\n";
  }
  md << "\n| method | aff. macro F1 | sub-act. macro F1 | sub-act. F1@0.10 | sub-act. F1@0.25 "
        "| sub-act. F1@0.50 | high-level macro F1 |\n|---|---|---|---|---|---|---|\n";
  for (const auto& row : rows) {
    md << "| " << row.name;
    const auto fs = figures(row);
    auto find = [&](const std::string& task, const std::string& metric) -> std::string {
      for (const auto& f : fs)
        if (f.task == task && f.metric == metric) return cell(f.value);
      return "-";
    };
    md << " | " << find("affordance", "macro_f1") << " | " << find("sub-activity", "macro_f1")
       << " | " << find("sub-activity", "f1@0.10") << " | " << find("sub-activity", "f1@0.25")
       << " | " << find("sub-activity", "f1@0.50") << " | " << find("high-level", "macro_f1")
       << " |\n";
  }
  return md.str();
}

void write_results_csv(const std::filesystem::path& file, const std::vector<RowResult>& rows) {
  files::AtomicFile atomic(file);
  std::ostream& out = atomic.stream();
  out << "row,task,metric,mean,se\n";
  char buf[64];
  for (const auto& row : rows)
    for (const auto& f : figures(row)) {
      std::snprintf(buf, sizeof buf, "%.4f,%.4f", f.value.mean, f.value.se);
      out << f.row << "," << f.task << "," << f.metric << "," << buf << "\n";
    }
  atomic.commit();
}

void write_confusion_csv(const std::filesystem::path& file, const ConfusionMatrix& m,
                         const std::vector<std::string>& names) {
  if (static_cast<int>(names.size()) != m.classes())
    throw std::invalid_argument("write_confusion_csv: class names do not match the matrix");
  files::AtomicFile atomic(file);
  std::ostream& out = atomic.stream();
  out << "# counts summed over the 4 folds; rows = predicted, columns = true (as the authors' "
         "get_confusion_matrix.pl); last row = true nodes without a prediction\n";
  out << "predicted\\true";
  for (const auto& n : names) out << "," << n;
  out << "\n";
  for (int p = 0; p < m.classes(); ++p) {
    out << names[p];
    for (int t = 0; t < m.classes(); ++t) out << "," << m.at(p, t);
    out << "\n";
  }
  out << "(none)";
  for (int t = 0; t < m.classes(); ++t) out << "," << m.unpredicted(t);
  out << "\n";
  atomic.commit();
}

}  // namespace afford::evaluation
