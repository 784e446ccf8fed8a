// The one interface the structural SVM learner sees (the split of dlib's structural_svm_problem and
// pystruct's model): n training examples, a joint feature map Psi of fixed dimension, a loss, and
// the loss-augmented separation oracle for margin rescaling. The learner never sees labels: the
// oracle returns Psi and the loss of the labeling it found.
#pragma once

#include <vector>

#include "afford_mrf/sparse_vector.hpp"

namespace afford::learning {

// Psi and the planes are the tree's one sparse vector (afford_mrf/sparse_vector.hpp): the MRF's
// feature map hands its Psi to the learner as is.
using mrf::SparseVector;
using mrf::add_scaled;
using mrf::canonical;
using mrf::dot;
using mrf::sparse_from_dense;
using mrf::squared_norm;

// What the separation oracle found for one example: argmax_y Delta(y_i, y) + w . Psi(x_i, y).
// A relaxation (LP/QPBO) may return a fractional y: then psi and loss are those of the relaxed
// labeling, and the cutting plane is a valid constraint of the relaxed problem.
struct Separation {
  SparseVector psi;   // Psi(x_i, y_hat)
  double loss = 0.0;  // Delta(y_i, y_hat) >= 0
};

class StructuredProblem {
 public:
  virtual ~StructuredProblem() = default;
  virtual int dimension() const = 0;
  virtual int num_examples() const = 0;
  // Psi(x_i, y_i), the ground truth's feature vector.
  virtual SparseVector psi_truth(int i) const = 0;
  // Must be thread-safe: the learner calls it for several examples at once.
  virtual Separation separate(int i, const std::vector<double>& w) const = 0;
};

}  // namespace afford::learning
