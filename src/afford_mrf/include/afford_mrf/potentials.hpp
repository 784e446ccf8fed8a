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

// w with every block stored feature-major: the weights of all label combinations of one feature
// next to each other. A node's or edge's table is then a sum of one contiguous row per set bit
// instead of one strided sum per label combination (144 for an object pair), which is where
// building potentials spent its time. Built once per w and shared by every video (the learner's
// oracle builds all training videos' potentials for each w). Same dimension checks as above.
class TransposedWeights {
 public:
  TransposedWeights(const FeatureMap&, std::vector<double> w);
  const std::vector<double>& weights() const { return w_; }          // w as given
  const std::vector<double>& transposed() const { return t_; }
  const FeatureMap& feature_map() const { return fm_; }

 private:
  const FeatureMap& fm_;
  std::vector<double> w_, t_;
};

// The same tables as build_potentials(video, fm, w), bit for bit (the sums run in the same order).
Potentials build_potentials(const dataset::Video&, const TransposedWeights&);

// Margin rescaling: afterwards score(P, y) = w·Psi(x,y) + Delta(truth, y) for every y (Delta of
// loss.hpp, restricted to the nodes P has). Unlabelled true nodes get nothing.
void add_loss_augmentation(Potentials&, const dataset::Video&, const Labeling& truth);

// Nodes labelled -1 (and their edges) contribute nothing.
double score(const Potentials&, const Labeling&);
double score(const Potentials&, const std::vector<int>& node_labels);   // graph order
double score(const Potentials&, const FractionalLabeling&);

}  // namespace afford::mrf
