// Dinic's max flow on flat arrays, for the qpbo engine (internal header).
//
// It performs exactly the augmentations of the plain adjacency-list Dinic it replaced (same arc
// order per node, same breadth-first levels up to the sink's, same depth-first path choice, same
// floating-point operations), so flows, residual graphs and hence qpbo's labels are bit-identical;
// test_engines.cpp checks that against a copy of the old implementation. What changed is cost:
// adjacency in one CSR array instead of a vector per node, the search stops at the sink's level
// (deeper nodes are dead ends for the depth-first pass), and reset() keeps the buffers, so a
// thread_local instance makes repeated solves allocation-free.
#pragma once

#include <algorithm>
#include <limits>
#include <vector>

namespace afford::inference::detail {

class MaxFlow {
 public:
  // Empties the graph and sets n nodes; keeps the buffers' capacity.
  void reset(int n) {
    n_ = n;
    tail_.clear();
    to_.clear();
    cap_.clear();
    flow_.clear();
    built_ = false;
  }
  // Arc u->v with capacity c; returns its index (its reverse, of capacity 0, is index + 1).
  int add(int u, int v, double c) {
    tail_.push_back(u);
    to_.push_back(v);
    cap_.push_back(c);
    flow_.push_back(0);
    tail_.push_back(v);
    to_.push_back(u);
    cap_.push_back(0);
    flow_.push_back(0);
    return static_cast<int>(to_.size()) - 2;
  }
  // Dinic: augments until no s-t path of residual capacity > eps is left; returns the flow.
  double run(int s, int t, double eps) {
    build();
    eps_ = eps;
    double total = 0;
    level_.resize(n_);
    it_.resize(n_);
    while (bfs(s, t)) {
      std::copy(start_.begin(), start_.end() - 1, it_.begin());
      while (true) {
        const double f = dfs(s, t, std::numeric_limits<double>::infinity());
        if (f <= eps_) break;
        total += f;
      }
    }
    return total;
  }
  double residual(int a) const { return cap_[a] - flow_[a]; }
  double& flow(int a) { return flow_[a]; }
  int to(int a) const { return to_[a]; }
  int size() const { return n_; }
  int arcs() const { return static_cast<int>(to_.size()); }
  // The arcs leaving u, in the order they were added: out_begin(u) .. out_end(u) index arc_at().
  int out_begin(int u) { build(); return start_[u]; }
  int out_end(int u) { build(); return start_[u + 1]; }
  int arc_at(int i) const { return order_[i]; }

 private:
  // Counting sort of the arcs by tail, stable: each node lists its arcs by increasing index,
  // the order the per-node push_back of the old implementation produced.
  void build() {
    if (built_) return;
    start_.assign(n_ + 1, 0);
    for (int u : tail_) ++start_[u + 1];
    for (int u = 0; u < n_; ++u) start_[u + 1] += start_[u];
    order_.resize(tail_.size());
    fill_.assign(start_.begin(), start_.end() - 1);
    for (int a = 0; a < static_cast<int>(tail_.size()); ++a) order_[fill_[tail_[a]]++] = a;
    built_ = true;
  }
  bool bfs(int s, int t) {
    std::fill(level_.begin(), level_.end(), -1);
    queue_.resize(n_);
    int head = 0, tail = 0;
    level_[s] = 0;
    queue_[tail++] = s;
    while (head < tail) {
      const int u = queue_[head++];
      for (int i = start_[u]; i < start_[u + 1]; ++i) {
        const int a = order_[i], v = to_[a];
        if (level_[v] < 0 && residual(a) > eps_) {
          level_[v] = level_[u] + 1;
          // Every node of a smaller level is labelled by now; the rest cannot lie on a path of
          // the level graph to t, so the old full search found the same augmenting paths.
          if (v == t) return true;
          queue_[tail++] = v;
        }
      }
    }
    return false;
  }
  double dfs(int u, int t, double f) {
    if (u == t) return f;
    for (int& i = it_[u]; i < start_[u + 1]; ++i) {
      const int a = order_[i];
      const int v = to_[a];
      if (level_[v] != level_[u] + 1 || residual(a) <= eps_) continue;
      const double d = dfs(v, t, std::min(f, residual(a)));
      if (d > eps_) {
        flow_[a] += d;
        flow_[a ^ 1] -= d;
        return d;
      }
    }
    return 0;
  }
  int n_ = 0;
  bool built_ = false;
  std::vector<int> tail_, to_;
  std::vector<double> cap_, flow_;
  std::vector<int> start_, order_, fill_, level_, it_, queue_;
  double eps_ = 0;
};

}  // namespace afford::inference::detail
