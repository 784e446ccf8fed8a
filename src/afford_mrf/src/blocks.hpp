// Internal: where each node's and edge's feature bits land in Psi (shared by FeatureMap and
// build_potentials so that score(P, y) == w·Psi(x, y) by construction of one table).
#pragma once

#include <vector>

#include "afford_dataset/video.hpp"
#include "afford_mrf/feature_map.hpp"
#include "afford_mrf/graph.hpp"

namespace afford::mrf::detail {

// Psi index of bit f for labels (ka, kb): base + (ka*stride_a + kb*stride_b)*size + f
// (for a node term: kb = 0).
struct Term {
  const dataset::SparseBits* bits;
  int base, size, stride_a, stride_b;
  int index(int ka, int kb, int f) const { return base + (ka * stride_a + kb * stride_b) * size + f; }
};

// Checks the video against the layout (slot counts, bit ranges, temporal links): throws
// std::invalid_argument naming the video and the problem.
void check_video(const dataset::Video&, const dataset::FeatureLayout&);

Term node_term(const dataset::Video&, const Graph&, const BlockOffsets&,
               const dataset::FeatureLayout&, int node);
// One term, or two for object-object edges (both directions).
int edge_terms(const dataset::Video&, const Graph&, const BlockOffsets&,
               const dataset::FeatureLayout&, int edge, Term out[2]);

}  // namespace afford::mrf::detail
