#include <algorithm>
#include <numeric>
#include <stdexcept>

#include "afford_segmentation/segmentation.hpp"

namespace afford::segmentation {

GraphOptions GraphOptions::released_code(int method, double k) {
  GraphOptions o;
  o.method = method;
  o.k = k;
  o.filter = Filter::SequentialMinimum;
  o.distance = Distance::Squared;
  o.drop_last_frame = true;
  o.float_weights = true;
  return o;
}

std::vector<int> felzenszwalb_chain(const std::vector<double>& weights, double k, bool float_weights) {
  const std::size_t n = weights.size() + 1;
  std::vector<int> parent(n), size(n, 1);
  std::iota(parent.begin(), parent.end(), 0);
  std::vector<double> thr(n, k);
  auto find = [&](int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  std::vector<double> w = weights;
  if (float_weights) for (double& x : w) x = static_cast<float>(x);
  std::vector<int> order(w.size());
  std::iota(order.begin(), order.end(), 0);
  // Stable, so equal weights merge left to right (the code's std::sort leaves that unspecified).
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return w[a] < w[b]; });
  for (int e : order) {
    int a = find(e), b = find(e + 1);
    if (a == b || w[e] > thr[a] || w[e] > thr[b]) continue;
    if (size[a] < size[b]) std::swap(a, b);
    parent[b] = a;
    size[a] += size[b];
    thr[a] = w[e] + k / size[a];
  }
  std::vector<int> starts;
  for (std::size_t t = 0; t < n; ++t)
    if (t == 0 || find(static_cast<int>(t)) != find(static_cast<int>(t) - 1)) starts.push_back(static_cast<int>(t));
  return starts;
}

Segments cap_segments(const Segments& segments, int cap) {
  if (cap <= 0) return segments;
  Segments out;
  for (const auto& s : segments)
    for (std::size_t i = 0; i < s.size(); i += cap)
      out.emplace_back(s.begin() + i, s.begin() + std::min(s.size(), i + cap));
  return out;
}

Segments graph_segmentation(const raw::Skeleton& skeleton, const GraphOptions& o) {
  if (o.method != 1 && o.method != 2) throw std::invalid_argument("graph segmentation method must be 1 or 2");
  if (o.k <= 0) throw std::invalid_argument("graph segmentation k must be > 0");
  std::vector<Descriptor> d = skeleton_descriptors(skeleton);
  if (d.empty()) return {};
  smooth(d, o.filter);
  std::vector<double> w = chain_weights(d, o.method, o.distance);
  std::size_t n = d.size();
  if (o.drop_last_frame && n > 1) {
    --n;
    w.resize(n - 1);
  }
  const std::vector<int> starts = felzenszwalb_chain(w, o.k, o.float_weights);
  Segments segs;
  for (std::size_t s = 0; s < starts.size(); ++s) {
    const std::size_t end = s + 1 < starts.size() ? starts[s + 1] : n;
    std::vector<int> frames;
    for (std::size_t t = starts[s]; t < end; ++t) frames.push_back(skeleton.frames[t].frame);
    segs.push_back(std::move(frames));
  }
  return cap_segments(segs, o.max_segment_length);
}

}  // namespace afford::segmentation
