// One video's labels, integral (Labeling) or relaxed (FractionalLabeling), in the node and edge
// numbering of graph.hpp. 0-based classes in the order of afford_dataset/labels.hpp.
#pragma once

#include <vector>

#include "afford_dataset/video.hpp"
#include "afford_mrf/model_options.hpp"

namespace afford::mrf {

struct Labeling {
  std::vector<int> sub_activity;               // [segment], -1 = none / no prediction
  std::vector<std::vector<int>> affordance;    // [segment][object slot], -1 = none
};

// The ground truth of a video (Segment::sub_activity / affordances).
Labeling truth_of(const dataset::Video&);
// The same with the nodes a model variant does not have set to -1 (so loss() skips them): an
// ablated model is neither rewarded nor punished for node kinds it cannot predict.
Labeling truth_of(const dataset::Video&, const ModelOptions&);

// A relaxed labeling as the "lp" and "qpbo" engines return it, numbered like Graph (graph.hpp):
//   node[u][k]            value of the indicator "node u has class k", in [0,1]
//                         (0, 0.5 or 1 for QPBO; no sum-to-one: several or no classes may be on)
//   edge[e][ka * Kb + kb] value of z = y_a,ka * y_b,kb for edge e = (a, b), Kb = classes of b;
//                         the authors' QPBO oracle's rule (svmstruct_mrf_act.py; this header owns
//                         it): the product, except 0.5*0.5 -> 0.5 when the edge's coefficient
//                         for that pair is > 0, else 0. That gives the half-integral optimum of
//                         the paper's LP relaxation (Section "Inference and Learning Algorithm").
// An integral Labeling converts to the 0/1 FractionalLabeling of the same graph
// (to_fractional in graph.hpp).
struct FractionalLabeling {
  std::vector<std::vector<double>> node;
  std::vector<std::vector<double>> edge;
};

}  // namespace afford::mrf
