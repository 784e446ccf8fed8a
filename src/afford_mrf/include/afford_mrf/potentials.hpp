// The per-video MRF for weights w: the graph plus a score table per node and per edge, so that
//   score(y) = constant + sum_u unary[u][y_u] + sum_e pairwise[e][y_a * K_b + y_b] = w·Psi(x, y)
// (+ Delta(truth, y) after add_loss_augmentation). Engines maximise it.
#pragma once

#include <vector>

#include "afford_dataset/video.hpp"
#include "afford_mrf/feature_map.hpp"
#include "afford_mrf/graph.hpp"
#include "afford_mrf/labeling.hpp"

namespace afford::mrf {

struct Potentials {
  Graph graph;
  std::vector<std::vector<double>> unary;     // [node][class]
  std::vector<std::vector<double>> pairwise;  // [edge][ka * K_b + kb]
  double constant = 0;                        // the label-independent part of Delta
  bool loss_augmented = false;
};

// w must have fm.dimension() entries (std::invalid_argument otherwise).
Potentials build_potentials(const dataset::Video&, const FeatureMap&, const std::vector<double>& w);

// Margin rescaling: afterwards score(P, y) = w·Psi(x,y) + Delta(truth, y) for every y (Delta of
// loss.hpp, restricted to the nodes P has). Unlabelled true nodes get nothing.
void add_loss_augmentation(Potentials&, const dataset::Video&, const Labeling& truth);

// Nodes labelled -1 (and their edges) contribute nothing.
double score(const Potentials&, const Labeling&);
double score(const Potentials&, const std::vector<int>& node_labels);   // graph order
double score(const Potentials&, const FractionalLabeling&);

}  // namespace afford::mrf
