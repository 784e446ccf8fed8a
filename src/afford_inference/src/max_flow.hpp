// Max flow for the qpbo engine (internal header): Boykov-Kolmogorov on flat arrays.
//
// Two search trees over residual arcs, one grown from s and one from t, meet at an augmenting
// path; after the augmentation the nodes whose tree arc saturated are re-attached to their tree
// (adopted) or freed. The trees survive the augmentations, so unlike Dinic it does not rescan the
// whole graph once per phase: on qpbo's graphs, where every literal hangs off s or t, most paths
// are found a few arcs from the trees (Dinic's breadth-first scans were half of SSVM training).
// Adoption takes the first neighbour whose way up still reaches the root (checked with
// Kolmogorov's timestamps; his closest-parent choice cost more here). Any max flow gives qpbo the same cut value and strong persistencies; the weak
// ones follow the residual graph, so they may differ from another algorithm's on ties.
//
// Arcs are stored in pairs (an arc and its reverse of capacity 0, index ^ 1) and listed per node
// in insertion order (CSR); reset() keeps the buffers, so a thread_local instance makes
// repeated solves allocation-free.
#pragma once

#include <algorithm>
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
  // Augments until no s-t path of residual capacity > eps is left; returns the flow.
  double run(int s, int t, double eps) {
    build();
    eps_ = eps;
    tree_.assign(n_, kFree);
    parent_.assign(n_, kNone);
    stamp_.assign(n_, 0);
    dist_.assign(n_, 0);
    queued_.assign(n_, 0);
    scan_.assign(n_, 0);
    active_.assign(n_ + 1, 0);
    head_ = tail_of_queue_ = 0;
    time_ = 1;
    orphans_.clear();
    tree_[s] = kSource;
    tree_[t] = kSink;
    parent_[s] = parent_[t] = kRoot;
    stamp_[s] = stamp_[t] = time_;
    push_active(s);
    push_active(t);
    double total = 0;
    for (int middle = grow(); middle >= 0; middle = grow()) {
      total += augment(middle);
      ++time_;
      adopt();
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
  enum Tree : char { kFree = 0, kSource = 1, kSink = 2 };
  // parent_: the tree arc (into the node for the source tree, out of it for the sink tree), or:
  static constexpr int kNone = -1, kRoot = -2, kOrphan = -3;

  // Counting sort of the arcs by tail, stable: each node lists its arcs by increasing index.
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
  // The residual capacity that lets arc a (leaving u) join u's tree: a itself for the source
  // tree (flow goes u -> v), its reverse for the sink tree (flow goes v -> u).
  double tree_residual(char tree, int a) const { return tree == kSource ? residual(a) : residual(a ^ 1); }
  int parent_node(int v) const { return tree_[v] == kSource ? tail_[parent_[v]] : to_[parent_[v]]; }

  // Each node is in the active queue at most once (queued_), so n + 1 slots suffice. Activating
  // a node (again) makes it scan all its arcs (again).
  void push_active(int v) {
    scan_[v] = start_[v];
    if (queued_[v]) return;
    queued_[v] = 1;
    active_[tail_of_queue_] = v;
    tail_of_queue_ = tail_of_queue_ + 1 == static_cast<int>(active_.size()) ? 0 : tail_of_queue_ + 1;
  }
  void pop_active() {
    queued_[active_[head_]] = 0;
    head_ = head_ + 1 == static_cast<int>(active_.size()) ? 0 : head_ + 1;
  }

  // Grows the trees from the active nodes until they touch; returns the arc from the source
  // tree to the sink tree, or -1 when no active node is left (the flow is maximum). The node
  // that found the path stays active and resumes at that arc: it may find more there, and the
  // arcs before it can only become useful again through a neighbour freed by adoption, which
  // re-activates it (qpbo's literals have hundreds of arcs; rescanning them all after every
  // augmentation made the search quadratic).
  int grow() {
    while (head_ != tail_of_queue_) {
      const int p = active_[head_];
      const char tp = tree_[p];
      if (tp == kFree) { pop_active(); continue; }
      for (int& i = scan_[p]; i < start_[p + 1]; ++i) {
        const int a = order_[i];
        if (tree_residual(tp, a) <= eps_) continue;
        const int q = to_[a];
        const char tq = tree_[q];
        if (tq == kFree) {
          tree_[q] = tp;
          parent_[q] = tp == kSource ? a : a ^ 1;
          stamp_[q] = stamp_[p];
          dist_[q] = dist_[p] + 1;
          push_active(q);
        } else if (tq != tp) {
          return tp == kSource ? a : a ^ 1;
        } else if (stamp_[q] <= stamp_[p] && dist_[q] > dist_[p] && parent_[q] >= 0) {
          // q is reachable by a shorter path through p: keep the trees shallow.
          parent_[q] = tp == kSource ? a : a ^ 1;
          stamp_[q] = stamp_[p];
          dist_[q] = dist_[p] + 1;
        }
      }
      pop_active();
    }
    return -1;
  }

  // Pushes the bottleneck along root(s) ... tail(middle) -> to(middle) ... root(t); the nodes
  // whose tree arc saturates become orphans. Returns the amount pushed.
  double augment(int middle) {
    double d = residual(middle);
    for (int v = tail_[middle]; parent_[v] != kRoot; v = tail_[parent_[v]]) d = std::min(d, residual(parent_[v]));
    for (int v = to_[middle]; parent_[v] != kRoot; v = to_[parent_[v]]) d = std::min(d, residual(parent_[v]));
    push(middle, d);
    for (int v = tail_[middle]; parent_[v] != kRoot;) {
      const int a = parent_[v], up = tail_[a];
      push(a, d);
      if (residual(a) <= eps_) make_orphan(v);
      v = up;
    }
    for (int v = to_[middle]; parent_[v] != kRoot;) {
      const int a = parent_[v], up = to_[a];
      push(a, d);
      if (residual(a) <= eps_) make_orphan(v);
      v = up;
    }
    return d;
  }
  void push(int a, double d) {
    flow_[a] += d;
    flow_[a ^ 1] -= d;
  }
  void make_orphan(int v) {
    parent_[v] = kOrphan;
    orphans_.push_back(v);
  }

  // Re-attaches every orphan to a node of its tree that still leads to the root, or frees it
  // (its children become orphans, its tree neighbours active so that they may claim it later).
  void adopt() {
    for (std::size_t k = 0; k < orphans_.size(); ++k) {
      const int v = orphans_[k];
      if (attach(v)) continue;
      const char tv = tree_[v];
      for (int i = start_[v]; i < start_[v + 1]; ++i) {
        const int a = order_[i];
        const int u = to_[a];
        if (tree_[u] != tv) continue;
        if (tree_residual(tv, a ^ 1) > eps_) push_active(u);
        if (parent_[u] >= 0 && parent_node(u) == v) make_orphan(u);
      }
      tree_[v] = kFree;
      parent_[v] = kNone;
    }
    orphans_.clear();
  }
  // Gives orphan v the first parent in its tree that leads to the root; false if none does.
  bool attach(int v) {
    const char tv = tree_[v];
    for (int i = start_[v]; i < start_[v + 1]; ++i) {
      const int a = order_[i];  // v -> u; the tree arc would be u -> v (source) or v -> u (sink)
      const int u = to_[a];
      if (tree_[u] != tv || tree_residual(tv, a ^ 1) <= eps_) continue;
      const int d = root_distance(u);
      if (d < 0) continue;
      parent_[v] = tv == kSource ? a ^ 1 : a;
      stamp_[v] = time_;
      dist_[v] = d + 1;
      return true;
    }
    return false;
  }
  // Distance from u to its tree's root along parent arcs, or -1 if the way up meets an orphan.
  // Nodes found valid are stamped with this round's time and their distance, so later orphans
  // stop there.
  int root_distance(int u) {
    int d = 0, j = u;
    while (true) {
      if (stamp_[j] == time_) { d += dist_[j]; break; }
      if (parent_[j] == kRoot) { stamp_[j] = time_; dist_[j] = 0; break; }
      if (parent_[j] < 0) return -1;  // an orphan (or freed) on the way
      ++d;
      j = parent_node(j);
    }
    for (j = u; stamp_[j] != time_; j = parent_node(j)) {
      stamp_[j] = time_;
      dist_[j] = d--;
    }
    return dist_[u];
  }

  int n_ = 0;
  bool built_ = false;
  std::vector<int> tail_, to_;
  std::vector<double> cap_, flow_;
  std::vector<int> start_, order_, fill_;
  // search state
  std::vector<char> tree_, queued_;
  std::vector<int> parent_, stamp_, dist_, scan_, active_, orphans_;
  int head_ = 0, tail_of_queue_ = 0, time_ = 0;
  double eps_ = 0;
};

}  // namespace afford::inference::detail
