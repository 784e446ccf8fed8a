// Sparse vectors as the learner sees them: the joint feature maps Psi(x, y) and the averaged
// cutting planes. Indices sorted ascending and unique; values may be fractional (relaxed labelings).
#pragma once

#include <vector>

namespace afford::learning {

struct SparseVector {
  std::vector<int> index;
  std::vector<double> value;

  std::size_t size() const { return index.size(); }
};

// w . v for a dense w (indices must lie inside w).
double dot(const std::vector<double>& w, const SparseVector& v);
// w += scale * v.
void add_scaled(std::vector<double>& w, const SparseVector& v, double scale);
// The non-zero entries of a dense vector.
SparseVector sparse_from_dense(const std::vector<double>& dense);
// Sorts by index and sums duplicates; drops exact zeros. For Psi builders that emit in any order.
SparseVector canonical(std::vector<int> index, std::vector<double> value);
double squared_norm(const SparseVector& v);

}  // namespace afford::learning
