#include "afford_mrf/potentials.hpp"

#include <stdexcept>
#include <string>

#include "afford_mrf/loss.hpp"
#include "blocks.hpp"

namespace afford::mrf {

Potentials build_potentials(const dataset::Video& v, const FeatureMap& fm,
                            const std::vector<double>& w) {
  if (static_cast<int>(w.size()) != fm.dimension())
    throw std::invalid_argument("weights have " + std::to_string(w.size()) +
                                " entries, the feature map (" + fm.options().name() + ") " +
                                std::to_string(fm.dimension()));
  detail::check_video(v, fm.layout());
  Potentials p;
  p.graph = build_graph(v, fm.options());
  const Graph& g = p.graph;
  p.unary.resize(g.nodes.size());
  for (int u = 0; u < static_cast<int>(g.nodes.size()); ++u) {
    const auto t = detail::node_term(v, g, fm.offsets(), fm.layout(), u);
    auto& row = p.unary[u];
    row.assign(g.nodes[u].num_labels, 0.0);
    for (int k = 0; k < g.nodes[u].num_labels; ++k) {
      const double* wk = w.data() + t.index(k, 0, 0);
      double s = 0;
      for (auto f : *t.bits) s += wk[f];
      row[k] = s;
    }
  }
  p.pairwise.resize(g.edges.size());
  detail::Term terms[2];
  for (int e = 0; e < static_cast<int>(g.edges.size()); ++e) {
    const int ka = g.nodes[g.edges[e].a].num_labels, kb = g.nodes[g.edges[e].b].num_labels;
    auto& tab = p.pairwise[e];
    tab.assign(static_cast<std::size_t>(ka) * kb, 0.0);
    const int nt = detail::edge_terms(v, g, fm.offsets(), fm.layout(), e, terms);
    for (int k = 0; k < nt; ++k)
      for (int la = 0; la < ka; ++la)
        for (int lb = 0; lb < kb; ++lb) {
          const double* wl = w.data() + terms[k].index(la, lb, 0);
          double s = 0;
          for (auto f : *terms[k].bits) s += wl[f];
          tab[la * kb + lb] += s;
        }
  }
  return p;
}

void add_loss_augmentation(Potentials& p, const dataset::Video& v, const Labeling& truth) {
  const auto labels = node_labels(p.graph, truth);
  const double wo = object_loss_weight(v), wa = sub_activity_loss_weight();
  for (std::size_t u = 0; u < labels.size(); ++u) {
    if (labels[u] < 0) continue;
    // |y - y^| summed over classes = sum_k y^_k (1 - 2 y_k) + 1 for a one-hot truth y
    const double d = p.graph.nodes[u].kind == NodeKind::object ? wo : wa;
    for (int k = 0; k < p.graph.nodes[u].num_labels; ++k) p.unary[u][k] += k == labels[u] ? -d : d;
    p.constant += d;
  }
  p.loss_augmented = true;
}

double score(const Potentials& p, const std::vector<int>& labels) {
  const Graph& g = p.graph;
  if (labels.size() != g.nodes.size())
    throw std::invalid_argument("labels for " + std::to_string(labels.size()) + " nodes, graph has " +
                                std::to_string(g.nodes.size()));
  double s = p.constant;
  for (std::size_t u = 0; u < labels.size(); ++u)
    if (labels[u] >= 0) s += p.unary[u][labels[u]];
  for (std::size_t e = 0; e < g.edges.size(); ++e) {
    const int la = labels[g.edges[e].a], lb = labels[g.edges[e].b];
    if (la >= 0 && lb >= 0) s += p.pairwise[e][la * g.nodes[g.edges[e].b].num_labels + lb];
  }
  return s;
}

double score(const Potentials& p, const Labeling& y) { return score(p, node_labels(p.graph, y)); }

double score(const Potentials& p, const FractionalLabeling& y) {
  const Graph& g = p.graph;
  if (y.node.size() != g.nodes.size() || y.edge.size() != g.edges.size())
    throw std::invalid_argument("fractional labeling does not match the graph");
  double s = p.constant;
  for (std::size_t u = 0; u < g.nodes.size(); ++u)
    for (std::size_t k = 0; k < p.unary[u].size(); ++k) s += p.unary[u][k] * y.node[u].at(k);
  for (std::size_t e = 0; e < g.edges.size(); ++e)
    for (std::size_t k = 0; k < p.pairwise[e].size(); ++k) s += p.pairwise[e][k] * y.edge[e].at(k);
  return s;
}

}  // namespace afford::mrf
