#include "afford_evaluation/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace afford::evaluation {

ConfusionMatrix::ConfusionMatrix(int classes)
    : classes_(classes), counts_(static_cast<std::size_t>(classes) * classes, 0),
      unpredicted_(classes, 0) {}

void ConfusionMatrix::add(int truth, int predicted) {
  if (truth < 0) return;
  if (truth >= classes_ || predicted >= classes_)
    throw std::out_of_range("ConfusionMatrix::add: label outside [0, " +
                            std::to_string(classes_) + ")");
  if (predicted < 0)
    ++unpredicted_[truth];
  else
    ++counts_[predicted * classes_ + truth];
}

ConfusionMatrix& ConfusionMatrix::operator+=(const ConfusionMatrix& o) {
  if (o.classes_ != classes_) throw std::invalid_argument("ConfusionMatrix: class counts differ");
  for (std::size_t i = 0; i < counts_.size(); ++i) counts_[i] += o.counts_[i];
  for (int k = 0; k < classes_; ++k) unpredicted_[k] += o.unpredicted_[k];
  return *this;
}

long ConfusionMatrix::pc(int k) const {
  long s = 0;
  for (int t = 0; t < classes_; ++t) s += at(k, t);
  return s;
}

long ConfusionMatrix::tc(int k) const {
  long s = unpredicted_[k];
  for (int p = 0; p < classes_; ++p) s += at(p, k);
  return s;
}

long ConfusionMatrix::total() const {
  long s = 0;
  for (int k = 0; k < classes_; ++k) s += tc(k);
  return s;
}

void add_frames(ConfusionMatrix& m, const std::vector<int>& truth, const std::vector<int>& predicted) {
  if (truth.size() != predicted.size())
    throw std::invalid_argument("add_frames: " + std::to_string(truth.size()) + " true frames but " +
                                std::to_string(predicted.size()) + " predicted");
  for (std::size_t f = 0; f < truth.size(); ++f) m.add(truth[f], predicted[f]);
}

Scores score(const ConfusionMatrix& m, MacroAverage rule) {
  Scores s;
  long tp = 0, pc = 0, tc = 0;
  double sum_p = 0, sum_r = 0, sum_f1 = 0;
  int averaged = 0;
  for (int k = 0; k < m.classes(); ++k) {
    tp += m.tp(k);
    pc += m.pc(k);
    tc += m.tc(k);
    if (rule == MacroAverage::ClassesWithTruth && m.tc(k) == 0) continue;
    const double p = m.pc(k) ? static_cast<double>(m.tp(k)) / m.pc(k) : 0.0;
    const double r = m.tc(k) ? static_cast<double>(m.tp(k)) / m.tc(k) : 0.0;
    sum_p += p;
    sum_r += r;
    sum_f1 += p + r > 0 ? 2 * p * r / (p + r) : 0.0;
    ++averaged;
  }
  s.micro_p = pc ? static_cast<double>(tp) / pc : 0.0;
  s.micro_r = tc ? static_cast<double>(tp) / tc : 0.0;
  if (averaged) {
    s.macro_p = sum_p / averaged;
    s.macro_r = sum_r / averaged;
    s.macro_f1 = sum_f1 / averaged;
  }
  return s;
}

MeanSe mean_se(const std::vector<double>& v) {
  MeanSe r;
  if (v.empty()) return r;
  for (double x : v) r.mean += x;
  r.mean /= v.size();
  double ss = 0;
  for (double x : v) ss += (x - r.mean) * (x - r.mean);
  r.se = std::sqrt(ss / v.size()) / std::sqrt(static_cast<double>(v.size()));
  return r;
}

double SegmentalCounts::f1() const {
  const double p = tp + fp > 0 ? tp / (tp + fp) : 0.0;
  const double r = tp + fn > 0 ? tp / (tp + fn) : 0.0;
  return p + r > 0 ? 2 * p * r / (p + r) : 0.0;
}

namespace {

struct Run {
  int label;
  double start, end;
};

std::vector<Run> runs(const std::vector<int>& labels, const std::vector<double>& starts,
                      const std::vector<double>& ends) {
  std::vector<Run> out;
  for (std::size_t i = 0; i < labels.size(); ++i) {
    if (!out.empty() && out.back().label == labels[i])
      out.back().end = ends[i];
    else
      out.push_back({labels[i], starts[i], ends[i]});
  }
  return out;
}

}  // namespace

void add_segmental(SegmentalCounts& counts, const std::vector<int>& truth,
                   const std::vector<int>& predicted, double overlap,
                   const std::vector<double>& lengths) {
  if (truth.size() != predicted.size() || (!lengths.empty() && lengths.size() != truth.size()))
    throw std::invalid_argument("add_segmental: truth, prediction and lengths differ in size");
  std::vector<int> t, p;
  std::vector<double> starts, ends;
  double at = 0;
  for (std::size_t i = 0; i < truth.size(); ++i) {
    if (truth[i] < 0) continue;
    const double len = lengths.empty() ? 1.0 : lengths[i];
    t.push_back(truth[i]);
    p.push_back(predicted[i]);
    starts.push_back(at);
    ends.push_back(at + len);
    at += len;
  }
  const auto true_runs = runs(t, starts, ends);
  const auto pred_runs = runs(p, starts, ends);
  std::vector<bool> hit(true_runs.size(), false);
  for (const auto& pr : pred_runs) {
    if (pr.label < 0) continue;
    double best = -1;
    std::size_t best_j = 0;
    for (std::size_t j = 0; j < true_runs.size(); ++j) {
      if (true_runs[j].label != pr.label) continue;
      const double inter = std::min(pr.end, true_runs[j].end) - std::max(pr.start, true_runs[j].start);
      const double uni = std::max(pr.end, true_runs[j].end) - std::min(pr.start, true_runs[j].start);
      const double iou = inter / uni;
      if (iou > best) { best = iou; best_j = j; }
    }
    if (best >= overlap && !hit[best_j]) {
      counts.tp += 1;
      hit[best_j] = true;
    } else {
      counts.fp += 1;
    }
  }
  for (bool h : hit) counts.fn += h ? 0 : 1;
}

}  // namespace afford::evaluation
