// The qpbo engine's max flow (src/max_flow.hpp, Boykov-Kolmogorov) against the adjacency-list
// Dinic qpbo used before, kept here as the reference: on random graphs, with many ties (small
// integer capacities) and without, both must give the same flow value, and the flow must be a
// maximum one on its own terms (capacities, conservation, no augmenting path, flow = the cut of
// the nodes reachable from the source). Per-arc flows may differ: max flows are not unique.
#include <gtest/gtest.h>

#include <limits>
#include <queue>
#include <random>
#include <vector>

#include "../src/max_flow.hpp"

namespace afford::inference {
namespace {

// The implementation of qpbo.cpp before the flat-array rewrite.
class ReferenceDinic {
 public:
  explicit ReferenceDinic(int n) : adj_(n) {}
  int add(int u, int v, double c) {
    adj_[u].push_back(static_cast<int>(to_.size()));
    to_.push_back(v);
    cap_.push_back(c);
    flow_.push_back(0);
    adj_[v].push_back(static_cast<int>(to_.size()));
    to_.push_back(u);
    cap_.push_back(0);
    flow_.push_back(0);
    return static_cast<int>(to_.size()) - 2;
  }
  double run(int s, int t, double eps) {
    eps_ = eps;
    double total = 0;
    level_.resize(adj_.size());
    it_.resize(adj_.size());
    while (bfs(s, t)) {
      std::fill(it_.begin(), it_.end(), 0);
      while (true) {
        const double f = dfs(s, t, std::numeric_limits<double>::infinity());
        if (f <= eps_) break;
        total += f;
      }
    }
    return total;
  }

 private:
  double residual(int a) const { return cap_[a] - flow_[a]; }
  bool bfs(int s, int t) {
    std::fill(level_.begin(), level_.end(), -1);
    std::queue<int> q;
    level_[s] = 0;
    q.push(s);
    while (!q.empty()) {
      const int u = q.front();
      q.pop();
      for (int a : adj_[u])
        if (level_[to_[a]] < 0 && residual(a) > eps_) {
          level_[to_[a]] = level_[u] + 1;
          q.push(to_[a]);
        }
    }
    return level_[t] >= 0;
  }
  double dfs(int u, int t, double f) {
    if (u == t) return f;
    for (int& i = it_[u]; i < static_cast<int>(adj_[u].size()); ++i) {
      const int a = adj_[u][i];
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
  std::vector<std::vector<int>> adj_;
  std::vector<int> to_;
  std::vector<double> cap_, flow_;
  std::vector<int> level_, it_;
  double eps_ = 0;
};

struct Arc { int u, v; double c; };
struct Graph { int n; std::vector<Arc> arcs; };

// ties: capacities 1..3 (many equal-length, equal-capacity paths), else continuous in (0, 2)
Graph random_graph(std::mt19937& rng, bool ties) {
  std::uniform_int_distribution<int> size(2, 60), small(1, 3);
  std::uniform_real_distribution<double> cont(0.0, 2.0);
  Graph g{size(rng), {}};
  std::uniform_int_distribution<int> node(0, g.n - 1), degree(1, 6);
  const int m = g.n * degree(rng);
  for (int i = 0; i < m; ++i) {
    const int u = node(rng), v = node(rng);
    if (u == v) continue;
    g.arcs.push_back({u, v, ties ? small(rng) : cont(rng)});
  }
  return g;
}

void check_max_flow(const Graph& g, detail::MaxFlow& mf, double total, const std::string& what) {
  const int s = 0, t = g.n - 1;
  std::vector<double> excess(g.n, 0.0);
  for (int a = 0; a < mf.arcs(); ++a) {
    EXPECT_GE(mf.residual(a), -1e-12) << what << ": arc " << a << " over capacity";
    excess[mf.to(a)] += mf.flow(a);
  }
  for (int u = 0; u < g.n; ++u) {
    if (u == s || u == t) continue;
    EXPECT_NEAR(excess[u], 0.0, 1e-9) << what << ": node " << u;
  }
  EXPECT_NEAR(excess[t], total, 1e-9) << what;
  // no augmenting path left: the residual-reachable set from s is a cut of capacity = flow
  std::vector<char> reach(g.n, 0);
  std::vector<int> stack{s};
  reach[s] = 1;
  while (!stack.empty()) {
    const int u = stack.back();
    stack.pop_back();
    for (int i = mf.out_begin(u); i < mf.out_end(u); ++i) {
      const int a = mf.arc_at(i);
      if (mf.residual(a) > 1e-12 && !reach[mf.to(a)]) {
        reach[mf.to(a)] = 1;
        stack.push_back(mf.to(a));
      }
    }
  }
  EXPECT_FALSE(reach[t]) << what << ": augmenting path left";
  double cut = 0;
  for (const auto& arc : g.arcs)
    if (reach[arc.u] && !reach[arc.v]) cut += arc.c;
  EXPECT_NEAR(cut, total, 1e-9 * (1 + total)) << what;
}

TEST(MaxFlow, SameValueAsTheReferenceDinicOnRandomGraphs) {
  std::mt19937 rng(2024);
  detail::MaxFlow mf;   // reused across graphs, as the qpbo engine's thread_local one is
  int positive = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const bool ties = trial % 2 == 0;
    const Graph g = random_graph(rng, ties);
    const std::string what = "trial " + std::to_string(trial) + " n=" + std::to_string(g.n) +
                             " m=" + std::to_string(g.arcs.size());
    ReferenceDinic ref(g.n);
    mf.reset(g.n);
    for (const auto& a : g.arcs) {
      const int i = ref.add(a.u, a.v, a.c), j = mf.add(a.u, a.v, a.c);
      ASSERT_EQ(i, j) << what;
    }
    const double eps = 1e-13 * 3.0;
    const double f_ref = ref.run(0, g.n - 1, eps), f_new = mf.run(0, g.n - 1, eps);
    EXPECT_NEAR(f_new, f_ref, 1e-9 * (1 + f_ref)) << what;
    check_max_flow(g, mf, f_new, what);
    positive += f_new > 0;
  }
  EXPECT_GT(positive, 300);   // the graphs are not trivially disconnected
}

TEST(MaxFlow, ArcsAreListedPerNodeInInsertionOrder) {
  detail::MaxFlow mf;
  mf.reset(3);
  const int a = mf.add(0, 1, 1.0), b = mf.add(2, 0, 1.0), c = mf.add(0, 2, 1.0);
  std::vector<int> out0;
  for (int i = mf.out_begin(0); i < mf.out_end(0); ++i) out0.push_back(mf.arc_at(i));
  EXPECT_EQ(out0, (std::vector<int>{a, b + 1, c}));
  EXPECT_EQ(mf.run(0, 2, 1e-13), 1.0);
}

}  // namespace
}  // namespace afford::inference
