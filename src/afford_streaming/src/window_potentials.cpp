#include "afford_streaming/window_potentials.hpp"

#include <stdexcept>
#include <string>

#include "afford_mrf/graph.hpp"

namespace afford::streaming {

dataset::Video sub_video(const dataset::Video& v, int first, int last) {
  dataset::Video w;
  w.id = v.id;
  w.subject = v.subject;
  w.activity = v.activity;
  w.num_objects = v.num_objects;
  w.segments.assign(v.segments.begin() + first, v.segments.begin() + last);
  // temporal[s-1] links s-1 -> s: the links into segments first+1 .. last-1.
  if (last - first > 1) w.temporal.assign(v.temporal.begin() + first, v.temporal.begin() + last - 1);
  return w;
}

mrf::Potentials condition_on_first_segment(const mrf::Potentials& context, const mrf::Labeling& fixed,
                                           const dataset::Video& window,
                                           const mrf::ModelOptions& options) {
  mrf::Potentials out;
  out.graph = mrf::build_graph(window, options);
  const auto& cg = context.graph;
  // Nodes are numbered segment by segment: the fixed segment's come first.
  int offset = 0;
  while (offset < static_cast<int>(cg.nodes.size()) && cg.nodes[offset].segment == 0) ++offset;
  if (cg.nodes.size() != out.graph.nodes.size() + offset)
    throw std::logic_error("window potentials: the context has " + std::to_string(cg.nodes.size()) +
                           " nodes, the window " + std::to_string(out.graph.nodes.size()) + " + " +
                           std::to_string(offset));
  out.unary.assign(context.unary.begin() + offset, context.unary.end());
  std::vector<int> fixed_label(offset, -1);
  for (int u = 0; u < offset; ++u) {
    const auto& nd = cg.nodes[u];
    fixed_label[u] = nd.kind == mrf::NodeKind::SubActivity ? fixed.sub_activity.at(0)
                                                            : fixed.affordance.at(0).at(nd.object);
  }
  // Edges come kind by kind, segment by segment within a kind: dropping those that touch the
  // fixed segment leaves the window's own edges in the window graph's order.
  for (std::size_t e = 0; e < cg.edges.size(); ++e) {
    const auto& edge = cg.edges[e];
    if (edge.a >= offset && edge.b >= offset) {
      const auto& mine = out.graph.edges.at(out.pairwise.size());
      if (mine.kind != edge.kind || mine.a != edge.a - offset || mine.b != edge.b - offset)
        throw std::logic_error("window potentials: edge order differs from the window graph's");
      out.pairwise.push_back(context.pairwise[e]);
    } else if (edge.a < offset && edge.b >= offset) {
      const int la = fixed_label[edge.a];
      if (la < 0) continue;
      const int kb = cg.nodes[edge.b].num_labels;
      auto& unary = out.unary[edge.b - offset];
      for (int k = 0; k < kb; ++k) unary[k] += context.pairwise[e][la * kb + k];
    } else if (edge.a >= offset || edge.b >= offset) {
      throw std::logic_error("window potentials: an edge from the window back into the fixed segment");
    }
  }
  if (out.pairwise.size() != out.graph.edges.size())
    throw std::logic_error("window potentials: " + std::to_string(out.pairwise.size()) +
                           " edges kept, the window graph has " + std::to_string(out.graph.edges.size()));
  return out;
}

}  // namespace afford::streaming
