// Per-class scores of each node given its neighbours' labels (online_labeler.hpp, "Scores"):
//   score(u, k) = unary[u][k] + sum over edges e = (u, v) or (v, u) of pairwise[e] at (k, y_v)
// Nodes whose neighbours are unlabelled (-1) get nothing from those edges.
#pragma once

#include <vector>

#include "afford_mrf/potentials.hpp"

namespace afford::streaming {

// [node][class] in graph order; `labels` in graph order (mrf::node_labels).
std::vector<std::vector<double>> conditional_scores(const mrf::Potentials& potentials,
                                                    const std::vector<int>& labels);

}  // namespace afford::streaming
