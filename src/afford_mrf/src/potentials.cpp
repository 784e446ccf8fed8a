#include "afford_mrf/potentials.hpp"

#include <stdexcept>
#include <string>

#include "afford_dataset/labels.hpp"
#include "afford_mrf/loss.hpp"
#include "blocks.hpp"

namespace afford::mrf {

namespace {

void check_weights(const FeatureMap& fm, const std::vector<double>& w) {
  if (static_cast<int>(w.size()) != fm.dimension())
    throw std::invalid_argument("weights have " + std::to_string(w.size()) +
                                " entries, the feature map (" + fm.options().name() + ") " +
                                std::to_string(fm.dimension()));
}

}  // namespace

Potentials build_potentials(const dataset::Video& v, const FeatureMap& fm,
                            const std::vector<double>& w) {
  check_weights(fm, w);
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

TransposedWeights::TransposedWeights(const FeatureMap& fm, std::vector<double> w)
    : fm_(fm), w_(std::move(w)) {
  check_weights(fm, w_);
  t_.assign(w_.size(), 0.0);
  const auto& o = fm.offsets();
  const auto& L = fm.layout();
  constexpr int K1 = dataset::kNumAffordances, K2 = dataset::kNumSubActivities;
  // (offset, label combinations, features) of every block: w[base + c*F + f] -> t[base + f*P + c]
  const int blocks[6][3] = {{o.object_node, K1, L.object_node},
                            {o.sub_activity_node, K2, L.sub_activity_node},
                            {o.object_object, K1 * K1, L.object_object},
                            {o.object_sub_activity, K1 * K2, L.object_sub_activity},
                            {o.temporal_object, K1 * K1, L.temporal_object},
                            {o.temporal_sub_activity, K2 * K2, L.temporal_sub_activity}};
  for (const auto& [base, P, F] : blocks) {
    if (base < 0) continue;
    for (int c = 0; c < P; ++c)
      for (int f = 0; f < F; ++f) t_[base + f * P + c] = w_[base + c * F + f];
  }
}

Potentials build_potentials(const dataset::Video& v, const TransposedWeights& tw) {
  const FeatureMap& fm = tw.feature_map();
  detail::check_video(v, fm.layout());
  Potentials p;
  p.graph = build_graph(v, fm.options());
  const Graph& g = p.graph;
  const double* t = tw.transposed().data();
  p.unary.resize(g.nodes.size());
  for (int u = 0; u < static_cast<int>(g.nodes.size()); ++u) {
    const auto term = detail::node_term(v, g, fm.offsets(), fm.layout(), u);
    const int P = g.nodes[u].num_labels;
    auto& row = p.unary[u];
    row.assign(P, 0.0);
    for (auto f : *term.bits) {
      const double* r = t + term.base + static_cast<std::size_t>(f) * P;
      for (int k = 0; k < P; ++k) row[k] += r[k];
    }
  }
  p.pairwise.resize(g.edges.size());
  detail::Term terms[2];
  std::vector<double> sum;
  for (int e = 0; e < static_cast<int>(g.edges.size()); ++e) {
    const int ka = g.nodes[g.edges[e].a].num_labels, kb = g.nodes[g.edges[e].b].num_labels;
    const int P = ka * kb;  // the block's label combinations (index la*stride_a + lb*stride_b)
    auto& tab = p.pairwise[e];
    tab.assign(static_cast<std::size_t>(P), 0.0);
    const int nt = detail::edge_terms(v, g, fm.offsets(), fm.layout(), e, terms);
    for (int k = 0; k < nt; ++k) {
      sum.assign(P, 0.0);
      for (auto f : *terms[k].bits) {
        const double* r = t + terms[k].base + static_cast<std::size_t>(f) * P;
        for (int c = 0; c < P; ++c) sum[c] += r[c];
      }
      for (int la = 0; la < ka; ++la)
        for (int lb = 0; lb < kb; ++lb)
          tab[la * kb + lb] += sum[la * terms[k].stride_a + lb * terms[k].stride_b];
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
    const double d = p.graph.nodes[u].kind == NodeKind::Object ? wo : wa;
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
