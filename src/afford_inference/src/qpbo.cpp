// "qpbo": roof duality (Kolmogorov & Rother 2007; Boros & Hammer) for the relaxation used in
// training (SPEC §5): one binary variable per (node, class), no sum-to-one, minimise
//   E(x) = sum_v -theta_v x_v + sum_(v,w) -theta_vw x_v x_w.
// The doubled graph has a node v (x_v = 0 on the source side) and its mirror v' (x_v = 1 on the
// source side) per variable; every term becomes two mirrored arcs of half its cost. A max flow,
// made mirror-symmetric by averaging with its mirror image, gives the roof dual (= the
// half-integral LP optimum). Labels: strong persistencies from the source's residual
// reachability, then weak persistencies by a 2-SAT pass over the residual graph's strongly
// connected components (a component that holds both v and v', or reaches one that does, stays
// 1/2). The result is a min cut, hence an optimal half-integral LP solution; edges by the 0.5 rule.
#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <random>
#include <vector>

#include "engines.hpp"
#include "relaxed.hpp"

namespace afford::inference::detail {
namespace {

class MaxFlow {
 public:
  explicit MaxFlow(int n) : adj_(n) {}
  // arc u->v with capacity c; returns its index (its reverse is index+1)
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
  double run(int s, int t, double eps) {  // Dinic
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
  double residual(int a) const { return cap_[a] - flow_[a]; }
  double& flow(int a) { return flow_[a]; }
  int to(int a) const { return to_[a]; }
  const std::vector<int>& out(int u) const { return adj_[u]; }
  int size() const { return static_cast<int>(adj_.size()); }

 private:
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

// Tarjan's SCC (iterative); components come out in reverse topological order (sinks first).
std::vector<int> strongly_connected(const std::vector<std::vector<int>>& g, int& count) {
  const int n = static_cast<int>(g.size());
  std::vector<int> index(n, -1), low(n, 0), comp(n, -1), stack;
  std::vector<char> on(n, 0);
  std::vector<std::pair<int, std::size_t>> call;
  int next = 0;
  count = 0;
  for (int r = 0; r < n; ++r) {
    if (index[r] >= 0) continue;
    call.push_back({r, 0});
    index[r] = low[r] = next++;
    stack.push_back(r);
    on[r] = 1;
    while (!call.empty()) {
      auto& [u, i] = call.back();
      if (i < g[u].size()) {
        const int v = g[u][i++];
        if (index[v] < 0) {
          index[v] = low[v] = next++;
          stack.push_back(v);
          on[v] = 1;
          call.push_back({v, 0});
        } else if (on[v]) {
          low[u] = std::min(low[u], index[v]);
        }
      } else {
        const int done = u;
        call.pop_back();
        if (!call.empty()) low[call.back().first] = std::min(low[call.back().first], low[done]);
        if (low[done] == index[done]) {
          int w;
          do {
            w = stack.back();
            stack.pop_back();
            on[w] = 0;
            comp[w] = count;
          } while (w != done);
          ++count;
        }
      }
    }
  }
  return comp;
}

class Qpbo final : public Engine {
 public:
  explicit Qpbo(const EngineOptions& o) : o_(o) {}
  std::string name() const override { return "qpbo"; }

  Result solve(const mrf::Potentials& p) const override {
    Stopwatch clock;
    const auto& g = p.graph;
    // variables
    std::vector<int> first(g.nodes.size());
    int N = 0;
    for (std::size_t u = 0; u < g.nodes.size(); ++u) {
      first[u] = N;
      N += g.nodes[u].num_labels;
    }
    const int S = 2 * N, T = 2 * N + 1;
    auto mirror = [&](int v) { return v < N ? v + N : (v < 2 * N ? v - N : (v == S ? T : S)); };
    // energy coefficients (minimisation)
    std::vector<double> a(N, 0.0);
    for (std::size_t u = 0; u < g.nodes.size(); ++u)
      for (int k = 0; k < g.nodes[u].num_labels; ++k) a[first[u] + k] = -p.unary[u][k];
    MaxFlow mf(2 * N + 2);
    std::vector<std::pair<int, int>> pairs;   // mirrored arc pairs (for symmetrisation)
    double scale = 0;
    auto add_pair = [&](int u, int v, double c) {
      if (c <= 0) return;
      scale = std::max(scale, c);
      const int x = mf.add(u, v, c), y = mf.add(mirror(v), mirror(u), c);
      pairs.push_back({x, y});
    };
    for (std::size_t e = 0; e < g.edges.size(); ++e) {
      const int A = g.edges[e].a, B = g.edges[e].b;
      const int Kb = g.nodes[B].num_labels;
      for (int la = 0; la < g.nodes[A].num_labels; ++la)
        for (int lb = 0; lb < Kb; ++lb) {
          const double D = -p.pairwise[e][la * Kb + lb];   // E11
          const int v = first[A] + la, w = first[B] + lb;
          if (D < 0) {         // submodular: D x_w + (-D)(1 - x_v) x_w
            a[w] += D;
            add_pair(v, w, -0.5 * D);              // E01: v on source side, w on sink side
          } else if (D > 0) {  // E11 = D: v' and w' on the source side... v' -> w
            add_pair(mirror(v), w, 0.5 * D);
          }
        }
    }
    double constant = 0;   // E = constant + cut
    for (int v = 0; v < N; ++v) {
      if (a[v] > 0) {
        add_pair(S, v, 0.5 * a[v]);               // pays when x_v = 1
      } else if (a[v] < 0) {
        constant += a[v];
        add_pair(v, T, -0.5 * a[v]);              // pays when x_v = 0
      }
    }
    const double eps = 1e-13 * std::max(1.0, scale);
    mf.run(S, T, eps);
    // symmetrise the flow: the average of a max flow and its mirror is a max flow
    for (const auto& [x, y] : pairs) {
      const double f = 0.5 * (mf.flow(x) + mf.flow(y));
      mf.flow(x) = f;
      mf.flow(x ^ 1) = -f;
      mf.flow(y) = f;
      mf.flow(y ^ 1) = -f;
    }
    const double reps = 1e-9 * std::max(1.0, scale);
    std::vector<std::vector<int>> res(2 * N + 2);
    for (int u = 0; u < 2 * N + 2; ++u)
      for (int arc : mf.out(u))
        if (mf.residual(arc) > reps) res[u].push_back(mf.to(arc));
    // strong persistencies: residual reachability from the source
    std::vector<char> reach(2 * N + 2, 0);
    std::vector<int> q{S};
    reach[S] = 1;
    while (!q.empty()) {
      const int u = q.back();
      q.pop_back();
      for (int v : res[u])
        if (!reach[v]) {
          reach[v] = 1;
          q.push_back(v);
        }
    }
    std::vector<double> x(N, 0.5);
    std::vector<char> free_lit(2 * N, 0);
    for (int v = 0; v < N; ++v) {
      if (reach[v]) x[v] = 0.0;
      else if (reach[v + N]) x[v] = 1.0;
      else free_lit[v] = free_lit[v + N] = 1;
    }
    // weak persistencies: 2-SAT over the free literals' residual subgraph
    std::vector<std::vector<int>> sub(2 * N);
    for (int u = 0; u < 2 * N; ++u)
      if (free_lit[u])
        for (int v : res[u])
          if (v < 2 * N && free_lit[v]) sub[u].push_back(v);
    int ncomp = 0;
    const auto comp = strongly_connected(sub, ncomp);
    std::vector<char> self(ncomp, 0), tainted(ncomp, 0);
    for (int v = 0; v < N; ++v)
      if (free_lit[v] && comp[v] == comp[v + N]) self[comp[v]] = 1;
    std::vector<std::vector<int>> members(ncomp);
    for (int u = 0; u < 2 * N; ++u)
      if (free_lit[u]) members[comp[u]].push_back(u);
    for (int c = 0; c < ncomp; ++c) {   // successors have smaller numbers: already final
      tainted[c] = self[c];
      for (int u : members[c])
        for (int v : sub[u])
          if (tainted[comp[v]]) tainted[c] = 1;
    }
    for (int v = 0; v < N; ++v) {
      if (!free_lit[v]) continue;
      const int cv = comp[v], cm = comp[v + N];
      if (cv == cm) continue;
      if (!tainted[cv] && cv < cm) x[v] = 0.0;        // literal "v on the source side" true
      else if (!tainted[cm] && cm < cv) x[v] = 1.0;
    }
    (void)constant;
    std::vector<std::vector<double>> node(g.nodes.size());
    for (std::size_t u = 0; u < g.nodes.size(); ++u)
      node[u].assign(x.begin() + first[u], x.begin() + first[u] + g.nodes[u].num_labels);
    Result r;
    std::mt19937 rng(o_.seed);
    const bool integral = is_one_hot(node);
    r.labeling = mrf::labeling_from_nodes(g, decode_argmax(node, rng));
    r.relaxed = relaxed_from_nodes(p, std::move(node));
    r.score = mrf::score(p, *r.relaxed);
    r.bound = r.score;
    r.certified = integral;
    r.status = integral ? "optimal (integral relaxation)" : "half-integral relaxation";
    r.seconds = clock.seconds();
    return r;
  }

 private:
  EngineOptions o_;
};

}  // namespace

std::unique_ptr<Engine> make_qpbo(const EngineOptions& o) { return std::make_unique<Qpbo>(o); }

}  // namespace afford::inference::detail
