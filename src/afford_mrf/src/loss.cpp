#include "afford_mrf/loss.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "afford_dataset/labels.hpp"
#include "afford_mrf/graph.hpp"

namespace afford::mrf {

double object_loss_weight(const dataset::Video& v) {
  return v.num_objects > 0 ? 1.0 / (dataset::kNumAffordances * v.num_objects) : 0.0;
}
double sub_activity_loss_weight() { return 1.0 / dataset::kNumSubActivities; }

namespace {
void check_sizes(const dataset::Video& v, const Labeling& y, const char* what) {
  if (y.sub_activity.size() != v.segments.size() || y.affordance.size() != v.segments.size())
    throw std::invalid_argument("video " + v.id + ": " + what + " labeling has " +
                                std::to_string(y.sub_activity.size()) + " segments, the video " +
                                std::to_string(v.segments.size()));
}
int object_label(const Labeling& y, std::size_t s, int i) {
  const auto& a = y.affordance[s];
  return i < static_cast<int>(a.size()) ? a[i] : -1;
}
// |onehot(t) - onehot(p)| summed over classes: 0 right, 2 wrong, 1 for "no prediction"
double indicator_distance(int t, int p) { return p < 0 ? 1.0 : (p == t ? 0.0 : 2.0); }
}  // namespace

double loss(const dataset::Video& v, const Labeling& truth, const Labeling& pred) {
  check_sizes(v, truth, "true");
  check_sizes(v, pred, "predicted");
  const double wo = object_loss_weight(v), wa = sub_activity_loss_weight();
  double l = 0;
  for (std::size_t s = 0; s < v.segments.size(); ++s) {
    if (truth.sub_activity[s] >= 0) l += wa * indicator_distance(truth.sub_activity[s], pred.sub_activity[s]);
    for (int i = 0; i < v.num_objects; ++i) {
      const int t = object_label(truth, s, i);
      if (t >= 0) l += wo * indicator_distance(t, object_label(pred, s, i));
    }
  }
  return l;
}

double loss(const dataset::Video& v, const Labeling& truth, const FractionalLabeling& pred) {
  check_sizes(v, truth, "true");
  const double wo = object_loss_weight(v), wa = sub_activity_loss_weight();
  // the fractional labeling may come from any model variant: find its nodes by size
  ModelOptions o;
  const int per_full = v.num_objects + 1;
  const std::size_t S = v.segments.size();
  const bool first_is_object = !pred.node.empty() && pred.node[0].size() == dataset::kNumAffordances;
  if (pred.node.size() == S * per_full) {
  } else if (pred.node.size() == S * static_cast<std::size_t>(v.num_objects) && first_is_object) {
    o.sub_activity_nodes = false;
  } else if (pred.node.size() == S) {
    o.object_nodes = false;
  } else {
    throw std::invalid_argument("video " + v.id + ": fractional labeling has " +
                                std::to_string(pred.node.size()) + " nodes");
  }
  const Graph g = build_graph(v, o);
  auto dist = [&](int t, const std::vector<double>& x) {
    double d = 0;
    for (int k = 0; k < static_cast<int>(x.size()); ++k) d += std::fabs((k == t ? 1.0 : 0.0) - x[k]);
    return d;
  };
  double l = 0;
  for (std::size_t s = 0; s < S; ++s) {
    const int ua = g.sub_activity_node[s];
    if (truth.sub_activity[s] >= 0)
      l += wa * (ua >= 0 ? dist(truth.sub_activity[s], pred.node[ua]) : 1.0);
    for (int i = 0; i < v.num_objects; ++i) {
      const int t = object_label(truth, s, i);
      if (t < 0) continue;
      const int u = g.object_node[s][i];
      l += wo * (u >= 0 ? dist(t, pred.node[u]) : 1.0);
    }
  }
  return l;
}

}  // namespace afford::mrf
