#include "afford_mrf/graph.hpp"

#include <stdexcept>
#include <string>

#include "afford_dataset/labels.hpp"

namespace afford::mrf {

Graph build_graph(const dataset::Video& v, const ModelOptions& o) {
  Graph g;
  g.num_segments = static_cast<int>(v.segments.size());
  g.num_objects = v.num_objects;
  const int n = v.num_objects;
  g.object_node.assign(g.num_segments, std::vector<int>(n, -1));
  g.sub_activity_node.assign(g.num_segments, -1);
  for (int s = 0; s < g.num_segments; ++s) {
    if (o.object_nodes)
      for (int i = 0; i < n; ++i) {
        g.object_node[s][i] = static_cast<int>(g.nodes.size());
        g.nodes.push_back({NodeKind::Object, s, i, dataset::kNumAffordances});
      }
    if (o.sub_activity_nodes) {
      g.sub_activity_node[s] = static_cast<int>(g.nodes.size());
      g.nodes.push_back({NodeKind::SubActivity, s, -1, dataset::kNumSubActivities});
    }
  }
  if (o.has_object_object())
    for (int s = 0; s < g.num_segments; ++s)
      for (int i = 0; i < n; ++i)
        for (int j = i + 1; j < n; ++j)
          g.edges.push_back({EdgeKind::ObjectObject, g.object_node[s][i], g.object_node[s][j]});
  if (o.has_object_sub_activity())
    for (int s = 0; s < g.num_segments; ++s)
      for (int i = 0; i < n; ++i)
        g.edges.push_back(
            {EdgeKind::ObjectSubActivity, g.object_node[s][i], g.sub_activity_node[s]});
  if (o.has_temporal_object())
    for (int s = 1; s < g.num_segments; ++s)
      for (int i = 0; i < n; ++i)
        g.edges.push_back(
            {EdgeKind::TemporalObject, g.object_node[s - 1][i], g.object_node[s][i]});
  if (o.has_temporal_sub_activity())
    for (int s = 1; s < g.num_segments; ++s)
      g.edges.push_back({EdgeKind::TemporalSubActivity, g.sub_activity_node[s - 1],
                         g.sub_activity_node[s]});
  return g;
}

std::vector<int> node_labels(const Graph& g, const Labeling& y) {
  if (static_cast<int>(y.sub_activity.size()) != g.num_segments ||
      static_cast<int>(y.affordance.size()) != g.num_segments)
    throw std::invalid_argument("labeling has " + std::to_string(y.sub_activity.size()) +
                                " segments, the graph " + std::to_string(g.num_segments));
  std::vector<int> labels(g.nodes.size(), -1);
  for (std::size_t u = 0; u < g.nodes.size(); ++u) {
    const Node& nd = g.nodes[u];
    int l = -1;
    if (nd.kind == NodeKind::SubActivity) {
      l = y.sub_activity[nd.segment];
    } else {
      const auto& a = y.affordance[nd.segment];
      if (nd.object < static_cast<int>(a.size())) l = a[nd.object];
    }
    if (l >= nd.num_labels || l < -1)
      throw std::invalid_argument("label " + std::to_string(l) + " out of range in segment " +
                                  std::to_string(nd.segment));
    labels[u] = l;
  }
  return labels;
}

Labeling labeling_from_nodes(const Graph& g, const std::vector<int>& labels) {
  Labeling y;
  y.sub_activity.assign(g.num_segments, -1);
  y.affordance.assign(g.num_segments, std::vector<int>(g.num_objects, -1));
  for (std::size_t u = 0; u < g.nodes.size(); ++u) {
    const Node& nd = g.nodes[u];
    if (nd.kind == NodeKind::SubActivity)
      y.sub_activity[nd.segment] = labels[u];
    else
      y.affordance[nd.segment][nd.object] = labels[u];
  }
  return y;
}

FractionalLabeling to_fractional(const Graph& g, const Labeling& y) {
  const auto labels = node_labels(g, y);
  FractionalLabeling f;
  f.node.resize(g.nodes.size());
  for (std::size_t u = 0; u < g.nodes.size(); ++u) {
    f.node[u].assign(g.nodes[u].num_labels, 0.0);
    if (labels[u] >= 0) f.node[u][labels[u]] = 1.0;
  }
  f.edge.resize(g.edges.size());
  for (std::size_t e = 0; e < g.edges.size(); ++e) {
    const Edge& ed = g.edges[e];
    const int kb = g.nodes[ed.b].num_labels;
    f.edge[e].assign(static_cast<std::size_t>(g.nodes[ed.a].num_labels) * kb, 0.0);
    if (labels[ed.a] >= 0 && labels[ed.b] >= 0) f.edge[e][labels[ed.a] * kb + labels[ed.b]] = 1.0;
  }
  return f;
}

}  // namespace afford::mrf
