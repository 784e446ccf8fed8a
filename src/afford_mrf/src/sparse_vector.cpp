#include "afford_mrf/sparse_vector.hpp"

#include <algorithm>
#include <numeric>

namespace afford::mrf {

double dot(const std::vector<double>& w, const SparseVector& v) {
  double s = 0.0;
  for (std::size_t k = 0; k < v.index.size(); ++k) s += w[v.index[k]] * v.value[k];
  return s;
}

void add_scaled(std::vector<double>& w, const SparseVector& v, double scale) {
  for (std::size_t k = 0; k < v.index.size(); ++k) w[v.index[k]] += scale * v.value[k];
}

SparseVector sparse_from_dense(const std::vector<double>& dense) {
  SparseVector out;
  for (std::size_t i = 0; i < dense.size(); ++i)
    if (dense[i] != 0.0) {
      out.index.push_back(static_cast<int>(i));
      out.value.push_back(dense[i]);
    }
  return out;
}

SparseVector canonical(std::vector<int> index, std::vector<double> value) {
  std::vector<std::size_t> order(index.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return index[a] < index[b]; });
  SparseVector out;
  for (std::size_t k : order) {
    if (!out.index.empty() && out.index.back() == index[k]) {
      out.value.back() += value[k];
    } else {
      out.index.push_back(index[k]);
      out.value.push_back(value[k]);
    }
  }
  SparseVector nz;
  for (std::size_t k = 0; k < out.index.size(); ++k)
    if (out.value[k] != 0.0) {
      nz.index.push_back(out.index[k]);
      nz.value.push_back(out.value[k]);
    }
  return nz;
}

double squared_norm(const SparseVector& v) {
  double s = 0.0;
  for (double x : v.value) s += x * x;
  return s;
}

}  // namespace afford::mrf
