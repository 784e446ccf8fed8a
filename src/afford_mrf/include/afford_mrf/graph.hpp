// The per-video MRF graph: node and edge numbering shared by Potentials, FractionalLabeling and
// the engines.
//
// Nodes, segment by segment: the n object nodes of the segment (slot order, 12 classes) then its
// sub-activity node (10 classes), each kind only if the model has it.
// Edges, in this order:
//   object_object          per segment, unordered pairs i < j (a = object i, b = object j);
//                          its potential holds BOTH directed feature blocks with shared weights,
//                          as in the authors' code (format_svm_seg.pl writes both directions,
//                          svmstruct_mrf_act.py scores both with one weight block):
//                          theta(ka, kb) = w_oo[ka,kb]·phi_ij + w_oo[kb,ka]·phi_ji
//   object_sub_activity    per segment, per object (a = object, b = the sub-activity node)
//   temporal_object        per segment s >= 1, per slot (a = slot in s-1, b = same slot in s):
//                          matched by object slot (= objId). The authors' svmstruct_mrf_act.py
//                          instead reused the object's index in segment s for segment s-1, which
//                          pairs different objects when the file order differs (a Perl hash order)
//   temporal_sub_activity  per segment s >= 1 (a = sub-activity of s-1, b = of s)
#pragma once

#include <vector>

#include "afford_dataset/video.hpp"
#include "afford_mrf/labeling.hpp"
#include "afford_mrf/model_options.hpp"

namespace afford::mrf {

enum class NodeKind { Object, SubActivity };
enum class EdgeKind { ObjectObject, ObjectSubActivity, TemporalObject, TemporalSubActivity };

struct Node {
  NodeKind kind;
  int segment;
  int object;       // slot for object nodes, -1 for the sub-activity node
  int num_labels;   // 12 or 10
};

struct Edge {
  EdgeKind kind;
  int a, b;         // node indices, see the order above
};

struct Graph {
  int num_segments = 0;
  int num_objects = 0;
  std::vector<Node> nodes;
  std::vector<Edge> edges;
  // node index of (segment, slot) / of the sub-activity node of a segment; -1 when absent
  std::vector<std::vector<int>> object_node;   // [segment][slot]
  std::vector<int> sub_activity_node;          // [segment]
};

Graph build_graph(const dataset::Video&, const ModelOptions&);

// Per-node labels of a Labeling in graph order (-1 where the Labeling has none) and back.
std::vector<int> node_labels(const Graph&, const Labeling&);
Labeling labeling_from_nodes(const Graph&, const std::vector<int>& labels);
// The 0/1 relaxed labeling of an integral one (edges = products); -1 nodes are all zero.
FractionalLabeling to_fractional(const Graph&, const Labeling&);

}  // namespace afford::mrf
