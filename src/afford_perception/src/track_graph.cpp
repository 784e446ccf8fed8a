#include "afford_perception/track_graph.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace afford::perception {

std::vector<Classified> classify_detections(const std::vector<Sighting>& dets, const std::vector<Sighting>& tracks,
                                            const GraphOptions& o) {
  std::vector<Classified> out(dets.size());
  // Each track takes its most similar close detection, most similar pairs first.
  std::vector<bool> track_taken(tracks.size(), false);
  struct Pair { double s; std::size_t d, t; };
  std::vector<Pair> pairs;
  for (std::size_t d = 0; d < dets.size(); ++d)
    for (std::size_t t = 0; t < tracks.size(); ++t) {
      const double s = similarity(dets[d].colour, tracks[t].colour);
      if (overlap(dets[d].box, tracks[t].box) >= o.merge_overlap && s >= o.merge_similarity) pairs.push_back({s, d, t});
    }
  std::sort(pairs.begin(), pairs.end(), [](const Pair& a, const Pair& b) { return a.s > b.s; });
  for (const Pair& p : pairs) {
    if (out[p.d].kind == DetectionKind::Merged || track_taken[p.t]) continue;
    out[p.d] = {DetectionKind::Merged, static_cast<int>(p.t)};
    track_taken[p.t] = true;
  }
  for (std::size_t d = 0; d < dets.size(); ++d) {
    if (out[d].kind == DetectionKind::Merged || dets[d].score < o.isolated_score) continue;
    bool near = false;
    for (const Sighting& t : tracks) near = near || overlap(dets[d].box, t.box) >= o.merge_overlap;
    if (!near) out[d].kind = DetectionKind::Isolated;
  }
  return out;
}

double track_score(const Sighting& from, const Sighting& tracked, const Sighting& to, double lambda) {
  return similarity(from.colour, to.colour) + similarity(tracked.colour, to.colour) + lambda * to.score;
}

int TrackGraph::add_node(GraphNode n) {
  if (!nodes_.empty() && n.frame < nodes_.back().frame)
    throw std::invalid_argument("track graph: node at frame " + std::to_string(n.frame) + " after frame " +
                                std::to_string(nodes_.back().frame));
  nodes_.push_back(std::move(n));
  out_.emplace_back();
  return size() - 1;
}

void TrackGraph::add_edge(GraphEdge e) {
  if (e.from < 0 || e.to < 0 || e.from >= size() || e.to >= size() || nodes_[e.from].frame >= nodes_[e.to].frame)
    throw std::invalid_argument("track graph: an edge must join an earlier node to a later one");
  out_[e.from].push_back(static_cast<int>(edges_.size()));
  edges_.push_back(e);
}

std::vector<int> TrackGraph::best_path(int start) const {
  // Nodes are in frame order and edges go forward in time: a backward sweep is the DAG's DP.
  std::vector<double> value(nodes_.size(), 0);
  std::vector<int> next(nodes_.size(), -1);
  for (int n = size() - 1; n >= start; --n)
    for (int e : out_[n]) {
      const double v = edges_[e].weight + value[edges_[e].to];
      if (next[n] < 0 || v > value[n]) { value[n] = v; next[n] = e; }
    }
  std::vector<int> path;
  for (int n = start; next[n] >= 0; n = edges_[next[n]].to) path.push_back(next[n]);
  return path;
}

bool TrackGraph::box_at(const std::vector<int>& path, int start, int frame, TrackStep& out) const {
  int at = start;
  for (int e : path) {
    const GraphEdge& edge = edges_[e];
    const GraphNode &a = nodes_[edge.from], &b = nodes_[edge.to];
    if (frame == a.frame) break;
    if (frame < b.frame) {
      if (edge.backward) {
        const std::size_t i = static_cast<std::size_t>(b.frame - frame - 1);
        if (i < b.backward.size()) { out = b.backward[i]; return true; }
      } else {
        const std::size_t i = static_cast<std::size_t>(frame - a.frame - 1);
        if (i < a.forward.size()) { out = a.forward[i]; return true; }
      }
      return false;
    }
    at = edge.to;
  }
  const GraphNode& n = nodes_[at];
  if (frame == n.frame) { out = {n.detection, n.lost}; return true; }
  const std::size_t i = static_cast<std::size_t>(frame - n.frame - 1);
  if (frame > n.frame && i < n.forward.size()) { out = n.forward[i]; return true; }
  return false;
}

}  // namespace afford::perception
