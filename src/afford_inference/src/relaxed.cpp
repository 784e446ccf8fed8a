#include "relaxed.hpp"

#include <algorithm>
#include <cmath>

namespace afford::inference::detail {

mrf::FractionalLabeling relaxed_from_nodes(const mrf::Potentials& p,
                                           std::vector<std::vector<double>> node) {
  mrf::FractionalLabeling f;
  f.node = std::move(node);
  const auto& g = p.graph;
  f.edge.resize(g.edges.size());
  for (std::size_t e = 0; e < g.edges.size(); ++e) {
    const auto& xa = f.node[g.edges[e].a];
    const auto& xb = f.node[g.edges[e].b];
    const int kb = static_cast<int>(xb.size());
    auto& z = f.edge[e];
    z.assign(xa.size() * xb.size(), 0.0);
    for (std::size_t la = 0; la < xa.size(); ++la)
      for (int lb = 0; lb < kb; ++lb) {
        const double a = xa[la], b = xb[lb];
        double v = a * b;
        if (a == 0.5 && b == 0.5) v = p.pairwise[e][la * kb + lb] > 0 ? 0.5 : 0.0;
        z[la * kb + lb] = v;
      }
  }
  return f;
}

std::vector<int> decode_argmax(const std::vector<std::vector<double>>& node, std::mt19937& rng) {
  std::vector<int> labels(node.size(), -1);
  std::vector<int> ties;
  for (std::size_t u = 0; u < node.size(); ++u) {
    const double m = *std::max_element(node[u].begin(), node[u].end());
    if (m <= 0) continue;
    ties.clear();
    for (std::size_t k = 0; k < node[u].size(); ++k)
      if (node[u][k] == m) ties.push_back(static_cast<int>(k));
    labels[u] = ties.size() == 1 ? ties[0]
                                 : ties[std::uniform_int_distribution<std::size_t>(0, ties.size() - 1)(rng)];
  }
  return labels;
}

bool is_one_hot(const std::vector<std::vector<double>>& node) {
  for (const auto& x : node) {
    int ones = 0;
    for (double v : x) {
      if (v == 1.0) ++ones;
      else if (v != 0.0) return false;
    }
    if (ones != 1) return false;
  }
  return true;
}

double certificate_tolerance(const mrf::Potentials& p) {
  double scale = std::fabs(p.constant);
  for (const auto& r : p.unary) for (double v : r) scale = std::max(scale, std::fabs(v));
  for (const auto& r : p.pairwise) for (double v : r) scale = std::max(scale, std::fabs(v));
  const double n = static_cast<double>(p.graph.nodes.size() + p.graph.edges.size());
  return 1e-9 * std::max(1.0, scale * std::max(1.0, n));
}

}  // namespace afford::inference::detail
