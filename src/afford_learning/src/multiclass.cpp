#include "afford_learning/ssvm/multiclass.hpp"

#include <stdexcept>
#include <string>

namespace afford::learning {

MulticlassProblem::MulticlassProblem(std::vector<std::vector<double>> x, std::vector<int> y,
                                     int num_classes, double loss_scale, bool bias)
    : x_(std::move(x)), y_(std::move(y)), num_classes_(num_classes), loss_scale_(loss_scale),
      bias_(bias) {
  if (x_.size() != y_.size())
    throw std::invalid_argument("MulticlassProblem: " + std::to_string(x_.size()) +
                                " feature rows but " + std::to_string(y_.size()) + " labels");
  const std::size_t d = x_.empty() ? 0 : x_[0].size();
  for (std::size_t i = 0; i < x_.size(); ++i) {
    if (x_[i].size() != d)
      throw std::invalid_argument("MulticlassProblem: row " + std::to_string(i) + " has " +
                                  std::to_string(x_[i].size()) + " features, expected " +
                                  std::to_string(d));
    if (y_[i] < 0 || y_[i] >= num_classes_)
      throw std::invalid_argument("MulticlassProblem: label " + std::to_string(y_[i]) +
                                  " of row " + std::to_string(i) + " is outside [0, " +
                                  std::to_string(num_classes_) + ")");
  }
  block_ = static_cast<int>(d) + (bias_ ? 1 : 0);
}

SparseVector MulticlassProblem::psi(int i, int label) const {
  SparseVector v;
  const int base = label * block_;
  for (std::size_t f = 0; f < x_[i].size(); ++f)
    if (x_[i][f] != 0.0) {
      v.index.push_back(base + static_cast<int>(f));
      v.value.push_back(x_[i][f]);
    }
  if (bias_) {
    v.index.push_back(base + block_ - 1);
    v.value.push_back(1.0);
  }
  return v;
}

Separation MulticlassProblem::separate(int i, const std::vector<double>& w) const {
  int best = 0;
  double best_score = 0.0;
  for (int c = 0; c < num_classes_; ++c) {
    const double s = dot(w, psi(i, c)) + (c == y_[i] ? 0.0 : loss_scale_);
    if (c == 0 || s > best_score) { best = c; best_score = s; }
  }
  return {psi(i, best), best == y_[i] ? 0.0 : loss_scale_};
}

LinearMulticlass::LinearMulticlass(std::vector<double> w, int num_classes, int num_features,
                                   bool bias)
    : w_(std::move(w)), num_classes_(num_classes), num_features_(num_features), bias_(bias) {
  if (static_cast<int>(w_.size()) != num_classes_ * (num_features_ + (bias_ ? 1 : 0)))
    throw std::invalid_argument("LinearMulticlass: weight vector has " + std::to_string(w_.size()) +
                                " entries, expected classes x (features + bias)");
}

std::vector<double> LinearMulticlass::scores(const std::vector<double>& x) const {
  if (static_cast<int>(x.size()) != num_features_)
    throw std::invalid_argument("LinearMulticlass: " + std::to_string(x.size()) +
                                " features given, the model has " + std::to_string(num_features_));
  const int block = num_features_ + (bias_ ? 1 : 0);
  std::vector<double> s(num_classes_, 0.0);
  for (int c = 0; c < num_classes_; ++c) {
    for (int f = 0; f < num_features_; ++f) s[c] += w_[c * block + f] * x[f];
    if (bias_) s[c] += w_[c * block + block - 1];
  }
  return s;
}

int LinearMulticlass::predict(const std::vector<double>& x) const {
  const auto s = scores(x);
  int best = 0;
  for (int c = 1; c < num_classes_; ++c)
    if (s[c] > s[best]) best = c;
  return best;
}

LinearMulticlass train_multiclass(const std::vector<std::vector<double>>& x,
                                  const std::vector<int>& y, int num_classes,
                                  const CuttingPlaneOptions& options, bool bias, bool* converged) {
  MulticlassProblem problem(x, y, num_classes, 1.0, bias);
  auto res = train_cutting_plane(problem, options);
  if (converged) *converged = res.converged;
  const int d = x.empty() ? 0 : static_cast<int>(x[0].size());
  return LinearMulticlass(std::move(res.w), num_classes, d, bias);
}

}  // namespace afford::learning
