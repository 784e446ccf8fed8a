#include "afford_streaming/node_scores.hpp"

#include <stdexcept>

namespace afford::streaming {

std::vector<std::vector<double>> conditional_scores(const mrf::Potentials& p,
                                                    const std::vector<int>& labels) {
  const auto& g = p.graph;
  if (labels.size() != g.nodes.size()) throw std::invalid_argument("conditional_scores: labels do not fit the graph");
  std::vector<std::vector<double>> s = p.unary;
  for (std::size_t e = 0; e < g.edges.size(); ++e) {
    const int a = g.edges[e].a, b = g.edges[e].b;
    const int ka = g.nodes[a].num_labels, kb = g.nodes[b].num_labels;
    const auto& table = p.pairwise[e];
    if (labels[b] >= 0)
      for (int k = 0; k < ka; ++k) s[a][k] += table[k * kb + labels[b]];
    if (labels[a] >= 0)
      for (int k = 0; k < kb; ++k) s[b][k] += table[labels[a] * kb + k];
  }
  return s;
}

}  // namespace afford::streaming
