// The tree's one sparse vector: the joint feature maps Psi(x, y) that FeatureMap builds and the
// structural SVM learner averages into cutting planes. Indices sorted ascending and unique; values
// may be fractional (relaxed labelings). Its own small library (afford_mrf::afford_sparse_vector,
// no dependencies), so that the generic learner uses it without linking the CAD-120 model.
#pragma once

#include <cstddef>
#include <vector>

namespace afford::mrf {

struct SparseVector {
  std::vector<int> index;
  std::vector<double> value;

  std::size_t size() const { return index.size(); }
};

// w . v for a dense w (indices must lie inside w), summed in index order.
double dot(const std::vector<double>& w, const SparseVector& v);
// w += scale * v.
void add_scaled(std::vector<double>& w, const SparseVector& v, double scale);
// The non-zero entries of a dense vector.
SparseVector sparse_from_dense(const std::vector<double>& dense);
// Sorts by index and sums duplicates; drops exact zeros. For Psi builders that emit in any order.
SparseVector canonical(std::vector<int> index, std::vector<double> value);
double squared_norm(const SparseVector& v);

}  // namespace afford::mrf
