// Multiclass linear SVM (Crammer-Singer, as SVM-multiclass) written as a structured problem:
// Psi(x, y) puts [x, 1] in block y, Delta is 0/1 (times loss_scale). Used for the high-level
// activity classifier (activity_classifier.hpp) and, with known separating weights, to test the learner.
#pragma once

#include <vector>

#include "afford_learning/ssvm/cutting_plane.hpp"
#include "afford_learning/ssvm/structured_problem.hpp"

namespace afford::learning {

class MulticlassProblem : public StructuredProblem {
 public:
  // x: n rows of equal length d; y: classes in [0, num_classes).
  MulticlassProblem(std::vector<std::vector<double>> x, std::vector<int> y, int num_classes,
                    double loss_scale = 1.0, bool bias = true);

  int dimension() const override { return num_classes_ * block_; }
  int num_examples() const override { return static_cast<int>(x_.size()); }
  SparseVector psi_truth(int i) const override { return psi(i, y_[i]); }
  Separation separate(int i, const std::vector<double>& w) const override;

  SparseVector psi(int i, int label) const;

 private:
  std::vector<std::vector<double>> x_;
  std::vector<int> y_;
  int num_classes_, block_;
  double loss_scale_;
  bool bias_;
};

// A trained multiclass linear classifier: argmax_y w_y . [x, 1], ties to the lowest class.
class LinearMulticlass {
 public:
  LinearMulticlass() = default;
  LinearMulticlass(std::vector<double> w, int num_classes, int num_features, bool bias);

  int predict(const std::vector<double>& x) const;
  std::vector<double> scores(const std::vector<double>& x) const;
  int num_classes() const { return num_classes_; }
  int num_features() const { return num_features_; }
  bool bias() const { return bias_; }
  const std::vector<double>& weights() const { return w_; }

 private:
  std::vector<double> w_;
  int num_classes_ = 0, num_features_ = 0;
  bool bias_ = true;
};

// `converged`, when given, receives whether the learner reached eps before its iteration cap.
LinearMulticlass train_multiclass(const std::vector<std::vector<double>>& x,
                                  const std::vector<int>& y, int num_classes,
                                  const CuttingPlaneOptions& options, bool bias = true,
                                  bool* converged = nullptr);

}  // namespace afford::learning
