#include "random_potentials.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>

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

double chain_dp_map(const mrf::Potentials& p) {
  const auto& g = p.graph;
  const int S = g.num_segments;
  std::vector<std::vector<int>> nodes(S);
  for (std::size_t u = 0; u < g.nodes.size(); ++u) nodes[g.nodes[u].segment].push_back(static_cast<int>(u));
  // every joint state of segment s as full node labels (other segments' entries unused)
  std::vector<std::vector<std::vector<int>>> states(S);
  for (int s = 0; s < S; ++s) {
    std::vector<int> x(g.nodes.size(), 0);
    while (true) {
      states[s].push_back(x);
      std::size_t i = 0;
      while (i < nodes[s].size() && ++x[nodes[s][i]] == g.nodes[nodes[s][i]].num_labels)
        x[nodes[s][i++]] = 0;
      if (i == nodes[s].size()) break;
    }
  }
  std::vector<std::vector<std::size_t>> into(S);   // edges from segment s-1 to s
  for (std::size_t e = 0; e < g.edges.size(); ++e) {
    const int sa = g.nodes[g.edges[e].a].segment, sb = g.nodes[g.edges[e].b].segment;
    if (sb == sa + 1) into[sb].push_back(e);
    else if (sa != sb) throw std::invalid_argument("chain_dp_map: an edge does not join consecutive segments");
  }
  auto pair = [&](std::size_t e, int la, int lb) {
    return p.pairwise[e][la * g.nodes[g.edges[e].b].num_labels + lb];
  };
  std::vector<double> V;
  for (int s = 0; s < S; ++s) {
    std::vector<double> own(states[s].size());
    for (std::size_t k = 0; k < states[s].size(); ++k) {
      const auto& x = states[s][k];
      double v = 0;
      for (int u : nodes[s]) v += p.unary[u][x[u]];
      for (std::size_t e = 0; e < g.edges.size(); ++e)
        if (g.nodes[g.edges[e].a].segment == s && g.nodes[g.edges[e].b].segment == s)
          v += pair(e, x[g.edges[e].a], x[g.edges[e].b]);
      own[k] = v;
    }
    if (s == 0) {
      V = own;
      continue;
    }
    std::vector<double> next(states[s].size(), -std::numeric_limits<double>::infinity());
    for (std::size_t k = 0; k < states[s].size(); ++k)
      for (std::size_t q = 0; q < states[s - 1].size(); ++q) {
        double v = V[q] + own[k];
        for (std::size_t e : into[s]) v += pair(e, states[s - 1][q][g.edges[e].a], states[s][k][g.edges[e].b]);
        next[k] = std::max(next[k], v);
      }
    V = std::move(next);
  }
  return p.constant + (V.empty() ? 0.0 : *std::max_element(V.begin(), V.end()));
}

}  // namespace afford::inference::testing
