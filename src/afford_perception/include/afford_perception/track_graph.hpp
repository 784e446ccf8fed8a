// The paper's detection-track graph (Section "Object Detection and Tracking"): nodes are object
// boxes on detection frames, edges are tracks between them weighted by the track score
//   ts(e) = S(d_k^{i-1}, d_j^i) + S(^d_k^{i-1}, d_j^i) + lambda * D_j^i
// (S the colour-histogram correlation, ^d the tracked box at frame i, D the detection score),
// and each object's track is the highest-weighted path from its initial node. No tracking in
// here: the Perceiver tracks and adds what it saw; this is the bookkeeping and the choices.
#pragma once

#include <vector>

#include "afford_perception/appearance.hpp"
#include "afford_perception/detection.hpp"

namespace afford::perception {

struct GraphOptions {
  double merge_overlap = 0.3;      // a detection this close to a track (IoU) ...
  double merge_similarity = 0.5;   // ... and this similar (S) merges with it
  double isolated_score = 0.6;     // far from every track with this score: isolated (tracked both ways)
  double edge_overlap = 0.3;       // a track reaching a node this closely makes an edge
  double lambda = 1.0;             // weight of the detection score in ts(e)
  int isolated_carry = 2;          // detection frames a hypothesis no object's path reaches lives on
  int max_tracks_per_object = 2;   // running tracks at most (objects x this), the paths' own kept first
};

// A box with its appearance: a detection, or where a track stands.
struct Sighting {
  ImageBox box;
  ColourHistogram colour;
  double score = 0;  // detection score D (0 for a tracked box)
};

enum class DetectionKind { Merged, Isolated, Ignored };
struct Classified {
  DetectionKind kind = DetectionKind::Ignored;
  int track = -1;  // Merged: the index in `tracks` it merges with
};

// The paper's three kinds: near a track (IoU >= merge_overlap) and similar (S >= merge_similarity):
// merged, each track with at most its most similar detection; far from every track with
// score >= isolated_score: isolated; the rest ignored.
std::vector<Classified> classify_detections(const std::vector<Sighting>& detections,
                                            const std::vector<Sighting>& tracks, const GraphOptions& options);

double track_score(const Sighting& from, const Sighting& tracked, const Sighting& to, double lambda);

// One tracked frame between nodes.
struct TrackStep {
  Detection detection;
  LostReason lost = LostReason::None;
};

struct GraphNode {
  int frame = 0;
  Sighting sighting;
  Detection detection;            // the node's own box (a detection, or the tracked box of a carry node)
  LostReason lost = LostReason::None;  // a carry node whose track has lost the object
  std::vector<TrackStep> forward;   // tracked from this node, frames frame+1, frame+2, ...
  std::vector<TrackStep> backward;  // isolated nodes: tracked back, frames frame-1, frame-2, ...
};

struct GraphEdge {
  int from = 0, to = 0;
  double weight = 0;
  bool backward = false;  // the frames between come from `to`'s backward track, else `from`'s forward one
};

class TrackGraph {
 public:
  int add_node(GraphNode node);  // nodes come in frame order; returns the id
  void add_edge(GraphEdge edge);  // from an earlier frame to a later one
  GraphNode& node(int id) { return nodes_[id]; }
  const GraphNode& node(int id) const { return nodes_[id]; }
  int size() const { return static_cast<int>(nodes_.size()); }
  const std::vector<int>& out_edges(int node) const { return out_[node]; }
  const GraphEdge& edge(int id) const { return edges_[id]; }

  // The highest-weighted path from `start`, as edge ids (empty: no edge leaves it).
  std::vector<int> best_path(int start) const;

  // What the path from `start` says about `frame` (>= start's frame): the node's box on a node's
  // frame, else the edge's track, else (past the path's end) its last node's forward track;
  // false when the path says nothing about the frame.
  bool box_at(const std::vector<int>& path, int start, int frame, TrackStep& out) const;

 private:
  std::vector<GraphNode> nodes_;
  std::vector<GraphEdge> edges_;
  std::vector<std::vector<int>> out_;
};

}  // namespace afford::perception
