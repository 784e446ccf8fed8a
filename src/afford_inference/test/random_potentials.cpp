#include "random_potentials.hpp"

#include <limits>

namespace afford::inference::testing {

mrf::Potentials random_potentials(std::mt19937& rng, int n, int S, const mrf::ModelOptions& o,
                                  double unary_sd, double pairwise_sd) {
  dataset::Video v;
  v.id = "random";
  v.num_objects = n;
  v.segments.resize(S);
  v.temporal.resize(S > 0 ? S - 1 : 0);
  mrf::Potentials p;
  p.graph = mrf::build_graph(v, o);
  std::normal_distribution<double> gu(0, unary_sd), gp(0, pairwise_sd);
  for (const auto& nd : p.graph.nodes) {
    std::vector<double> row(nd.num_labels);
    for (auto& x : row) x = gu(rng);
    p.unary.push_back(row);
  }
  for (const auto& e : p.graph.edges) {
    std::vector<double> tab(static_cast<std::size_t>(p.graph.nodes[e.a].num_labels) *
                            p.graph.nodes[e.b].num_labels);
    for (auto& x : tab) x = gp(rng);
    p.pairwise.push_back(tab);
  }
  p.constant = gu(rng);
  return p;
}

double brute_force_map(const mrf::Potentials& p, std::vector<int>* best) {
  const auto& g = p.graph;
  std::vector<int> x(g.nodes.size(), 0);
  double top = -std::numeric_limits<double>::infinity();
  while (true) {
    const double s = mrf::score(p, x);
    if (s > top) {
      top = s;
      if (best) *best = x;
    }
    std::size_t u = 0;
    while (u < x.size() && ++x[u] == g.nodes[u].num_labels) x[u++] = 0;
    if (u == x.size()) break;
  }
  return top;
}

}  // namespace afford::inference::testing
