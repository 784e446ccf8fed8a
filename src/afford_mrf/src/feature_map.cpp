#include "afford_mrf/feature_map.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <utility>

#include "afford_dataset/labels.hpp"
#include "afford_mrf/graph.hpp"
#include "blocks.hpp"

namespace afford::mrf {

namespace {
constexpr int K1 = dataset::kNumAffordances;
constexpr int K2 = dataset::kNumSubActivities;

// Sums (index, value) contributions into a sparse vector. Psi of a relaxed labeling has
// millions of contributions on a long video (every label pair of every edge), so they go into a
// per-thread dense buffer instead of being sorted: the learner's oracle spent half its time
// sorting pairs here. The result comes out sorted, exact zeros dropped.
class Accumulator {
 public:
  explicit Accumulator(int dimension) : b_(buffers()) {
    if (static_cast<int>(b_.sum.size()) < dimension) {
      b_.sum.assign(dimension, 0.0);
      b_.seen.assign(dimension, 0);
    }
    dimension_ = dimension;
    b_.touched.clear();
  }
  void add(int i, double x) {
    if (!b_.seen[i]) {
      b_.seen[i] = 1;
      b_.touched.push_back(i);
    }
    b_.sum[i] += x;
  }
  SparseVector take() {
    auto& touched = b_.touched;
    // Few indices: sort them; many: a scan of the flags is cheaper and already in order.
    if (touched.size() * 16 < static_cast<std::size_t>(dimension_)) {
      std::sort(touched.begin(), touched.end());
    } else {
      touched.clear();
      for (int i = 0; i < dimension_; ++i)
        if (b_.seen[i]) touched.push_back(i);
    }
    SparseVector v;
    v.index.reserve(touched.size());
    v.value.reserve(touched.size());
    for (int i : touched) {
      if (b_.sum[i] != 0.0) {
        v.index.push_back(i);
        v.value.push_back(b_.sum[i]);
      }
      b_.sum[i] = 0.0;
      b_.seen[i] = 0;
    }
    touched.clear();
    return v;
  }

 private:
  // One buffer per thread, reused across calls: the learner calls psi in parallel. Looked up
  // once per Accumulator: a thread_local access from a shared library costs a __tls_get_addr
  // call, which add() used to make for every contribution.
  struct Buffers {
    std::vector<double> sum;
    std::vector<char> seen;
    std::vector<int> touched;
  };
  static Buffers& buffers() {
    static thread_local Buffers b;
    return b;
  }
  Buffers& b_;
  int dimension_ = 0;
};
}  // namespace

namespace detail {

void check_video(const dataset::Video& v, const dataset::FeatureLayout& L) {
  auto fail = [&](const std::string& what) {
    throw std::invalid_argument("video " + v.id + ": " + what);
  };
  const int n = v.num_objects;
  if (n < 0 || n > L.max_objects)
    fail("has " + std::to_string(n) + " objects, the layout at most " +
         std::to_string(L.max_objects));
  if (!v.segments.empty() && v.temporal.size() + 1 != v.segments.size())
    fail(std::to_string(v.segments.size()) + " segments but " +
         std::to_string(v.temporal.size()) + " temporal links");
  auto check_bits = [&](const dataset::SparseBits& b, int size, const std::string& where) {
    for (auto f : b)
      if (static_cast<int>(f) >= size)
        fail(where + ": bit " + std::to_string(f) + " >= block size " + std::to_string(size));
  };
  for (std::size_t s = 0; s < v.segments.size(); ++s) {
    const auto& seg = v.segments[s];
    const std::string at = "segment " + std::to_string(s);
    if (static_cast<int>(seg.object_node.size()) < n ||
        static_cast<int>(seg.object_sub_activity.size()) < n ||
        static_cast<int>(seg.object_object.size()) < n)
      fail(at + ": fewer object blocks than its " + std::to_string(n) + " objects");
    for (int i = 0; i < n; ++i) {
      check_bits(seg.object_node[i], L.object_node, at + " object node " + std::to_string(i));
      check_bits(seg.object_sub_activity[i], L.object_sub_activity,
                 at + " object-sub-activity " + std::to_string(i));
      if (static_cast<int>(seg.object_object[i].size()) < n)
        fail(at + ": object-object row " + std::to_string(i) + " too short");
      for (int j = 0; j < n; ++j)
        if (i != j)
          check_bits(seg.object_object[i][j], L.object_object,
                     at + " object-object " + std::to_string(i) + "," + std::to_string(j));
    }
    check_bits(seg.sub_activity_node, L.sub_activity_node, at + " sub-activity node");
    if (s > 0) {
      const auto& t = v.temporal[s - 1];
      if (static_cast<int>(t.object.size()) < n) fail(at + ": fewer temporal object blocks");
      for (int i = 0; i < n; ++i)
        check_bits(t.object[i], L.temporal_object, at + " temporal object " + std::to_string(i));
      check_bits(t.sub_activity, L.temporal_sub_activity, at + " temporal sub-activity");
    }
  }
}

Term node_term(const dataset::Video& v, const Graph& g, const BlockOffsets& o,
               const dataset::FeatureLayout& L, int u) {
  const Node& nd = g.nodes[u];
  const auto& seg = v.segments[nd.segment];
  if (nd.kind == NodeKind::Object)
    return {&seg.object_node[nd.object], o.object_node, L.object_node, 1, 0};
  return {&seg.sub_activity_node, o.sub_activity_node, L.sub_activity_node, 1, 0};
}

int edge_terms(const dataset::Video& v, const Graph& g, const BlockOffsets& o,
               const dataset::FeatureLayout& L, int e, Term out[2]) {
  const Edge& ed = g.edges[e];
  const Node& a = g.nodes[ed.a];
  const Node& b = g.nodes[ed.b];
  switch (ed.kind) {
    case EdgeKind::ObjectObject: {
      const auto& seg = v.segments[a.segment];
      out[0] = {&seg.object_object[a.object][b.object], o.object_object, L.object_object, K1, 1};
      out[1] = {&seg.object_object[b.object][a.object], o.object_object, L.object_object, 1, K1};
      return 2;
    }
    case EdgeKind::ObjectSubActivity:
      out[0] = {&v.segments[a.segment].object_sub_activity[a.object], o.object_sub_activity,
                L.object_sub_activity, K2, 1};
      return 1;
    case EdgeKind::TemporalObject:
      out[0] = {&v.temporal[a.segment].object[a.object], o.temporal_object, L.temporal_object,
                K1, 1};
      return 1;
    case EdgeKind::TemporalSubActivity:
      out[0] = {&v.temporal[a.segment].sub_activity, o.temporal_sub_activity,
                L.temporal_sub_activity, K2, 1};
      return 1;
  }
  return 0;
}

}  // namespace detail

FeatureMap::FeatureMap(const dataset::FeatureLayout& layout, const ModelOptions& options)
    : layout_(layout), options_(options) {
  int d = 0;
  auto take = [&](bool on, int size) {
    if (!on) return -1;
    const int at = d;
    d += size;
    return at;
  };
  offsets_.object_node = take(options.object_nodes, K1 * layout.object_node);
  offsets_.sub_activity_node = take(options.sub_activity_nodes, K2 * layout.sub_activity_node);
  offsets_.object_object = take(options.has_object_object(), K1 * K1 * layout.object_object);
  offsets_.object_sub_activity =
      take(options.has_object_sub_activity(), K1 * K2 * layout.object_sub_activity);
  offsets_.temporal_object = take(options.has_temporal_object(), K1 * K1 * layout.temporal_object);
  offsets_.temporal_sub_activity =
      take(options.has_temporal_sub_activity(), K2 * K2 * layout.temporal_sub_activity);
  offsets_.dimension = d;
}

SparseVector FeatureMap::psi(const dataset::Video& v, const Labeling& y) const {
  detail::check_video(v, layout_);
  const Graph g = build_graph(v, options_);
  const auto labels = node_labels(g, y);
  Accumulator acc(offsets_.dimension);
  for (int u = 0; u < static_cast<int>(g.nodes.size()); ++u) {
    if (labels[u] < 0) continue;
    const auto t = detail::node_term(v, g, offsets_, layout_, u);
    for (auto f : *t.bits) acc.add(t.index(labels[u], 0, f), 1.0);
  }
  detail::Term terms[2];
  for (int e = 0; e < static_cast<int>(g.edges.size()); ++e) {
    const int la = labels[g.edges[e].a], lb = labels[g.edges[e].b];
    if (la < 0 || lb < 0) continue;
    const int nt = detail::edge_terms(v, g, offsets_, layout_, e, terms);
    for (int k = 0; k < nt; ++k)
      for (auto f : *terms[k].bits) acc.add(terms[k].index(la, lb, f), 1.0);
  }
  return acc.take();
}

SparseVector FeatureMap::psi(const dataset::Video& v, const FractionalLabeling& y) const {
  detail::check_video(v, layout_);
  const Graph g = build_graph(v, options_);
  if (y.node.size() != g.nodes.size() || y.edge.size() != g.edges.size())
    throw std::invalid_argument("video " + v.id + ": fractional labeling has " +
                                std::to_string(y.node.size()) + " nodes and " +
                                std::to_string(y.edge.size()) + " edges, the graph " +
                                std::to_string(g.nodes.size()) + " and " +
                                std::to_string(g.edges.size()));
  Accumulator acc(offsets_.dimension);
  for (int u = 0; u < static_cast<int>(g.nodes.size()); ++u) {
    const auto t = detail::node_term(v, g, offsets_, layout_, u);
    for (int k = 0; k < g.nodes[u].num_labels; ++k) {
      const double x = y.node[u].at(k);
      if (x == 0.0) continue;
      for (auto f : *t.bits) acc.add(t.index(k, 0, f), x);
    }
  }
  detail::Term terms[2];
  for (int e = 0; e < static_cast<int>(g.edges.size()); ++e) {
    const int ka = g.nodes[g.edges[e].a].num_labels, kb = g.nodes[g.edges[e].b].num_labels;
    const int nt = detail::edge_terms(v, g, offsets_, layout_, e, terms);
    for (int la = 0; la < ka; ++la)
      for (int lb = 0; lb < kb; ++lb) {
        const double z = y.edge[e].at(la * kb + lb);
        if (z == 0.0) continue;
        for (int k = 0; k < nt; ++k)
          for (auto f : *terms[k].bits) acc.add(terms[k].index(la, lb, f), z);
      }
  }
  return acc.take();
}

}  // namespace afford::mrf
