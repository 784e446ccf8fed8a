// "qpbo": roof duality (Kolmogorov & Rother 2007; Boros & Hammer) for the relaxation used in
// training (the authors' QPBO oracle in svmstruct_mrf_act.py): one binary variable per
// (node, class), no sum-to-one, minimise
//   E(x) = sum_v -theta_v x_v + sum_(v,w) -theta_vw x_v x_w.
// The doubled graph has a node v (x_v = 0 on the source side) and its mirror v' (x_v = 1 on the
// source side) per variable; every term becomes two mirrored arcs of half its cost. A max flow,
// made mirror-symmetric by averaging with its mirror image, gives the roof dual (= the
// half-integral LP optimum). Labels: strong persistencies from the source's residual
// reachability, then weak persistencies by a 2-SAT pass over the residual graph's strongly
// connected components (a component that holds both v and v', or reaches one that does, stays
// 1/2). The result is a min cut, hence an optimal half-integral LP solution; edges by the 0.5 rule.
// The strong persistencies are the same for every max flow, the weak ones are not: where the
// residual graph leaves a literal and its mirror incomparable, Tarjan's numbering (hence the
// residual arcs and their order) picks the side. The max flow is Boykov-Kolmogorov
// (max_flow.hpp), as in Kolmogorov's QPBO that the authors used; until 2026-12 it was Dinic,
// whose choice among such ties may differ (on the ground truth, fold 1's SSVM came out
// byte-identical with either).
#include <algorithm>
#include <cmath>
#include <memory>
#include <random>
#include <vector>

#include "engines.hpp"
#include "max_flow.hpp"
#include "relaxed.hpp"

namespace afford::inference::detail {
namespace {

// Buffers of one solve, kept per thread (solve() is const and may run on several threads), so
// that the many small solves of SSVM training allocate nothing after the first few.
struct Workspace {
  MaxFlow mf;
  std::vector<int> first, stack, sub_start, sub_to, comp, index, low, popped;
  std::vector<double> a, x;
  std::vector<std::pair<int, int>> pairs;
  std::vector<char> ok, reach, free_lit, on, self, tainted;
  std::vector<std::pair<int, int>> call;
};

// Tarjan's SCC (iterative) on the CSR graph (start, to); components come out in reverse
// topological order (sinks first), numbered in ws.comp; ws.popped lists the nodes grouped by
// component, in increasing component number. Returns the number of components.
int strongly_connected(Workspace& ws, int n) {
  const auto& start = ws.sub_start;
  const auto& to = ws.sub_to;
  ws.index.assign(n, -1);
  ws.low.assign(n, 0);
  ws.comp.assign(n, -1);
  ws.on.assign(n, 0);
  ws.stack.clear();
  ws.call.clear();
  ws.popped.clear();
  int next = 0, count = 0;
  for (int r = 0; r < n; ++r) {
    if (ws.index[r] >= 0) continue;
    ws.call.push_back({r, start[r]});
    ws.index[r] = ws.low[r] = next++;
    ws.stack.push_back(r);
    ws.on[r] = 1;
    while (!ws.call.empty()) {
      auto& [u, i] = ws.call.back();
      if (i < start[u + 1]) {
        const int v = to[i++];
        if (ws.index[v] < 0) {
          ws.index[v] = ws.low[v] = next++;
          ws.stack.push_back(v);
          ws.on[v] = 1;
          ws.call.push_back({v, start[v]});   // may reallocate: u, i are not used after this
        } else if (ws.on[v]) {
          ws.low[u] = std::min(ws.low[u], ws.index[v]);
        }
      } else {
        const int done = u;
        ws.call.pop_back();
        if (!ws.call.empty()) {
          const int p = ws.call.back().first;
          ws.low[p] = std::min(ws.low[p], ws.low[done]);
        }
        if (ws.low[done] == ws.index[done]) {
          int w;
          do {
            w = ws.stack.back();
            ws.stack.pop_back();
            ws.on[w] = 0;
            ws.comp[w] = count;
            ws.popped.push_back(w);
          } while (w != done);
          ++count;
        }
      }
    }
  }
  return count;
}

class Qpbo final : public Engine {
 public:
  explicit Qpbo(const EngineOptions& o) : o_(o) {}
  std::string name() const override { return "qpbo"; }

  Result solve(const mrf::Potentials& p) const override {
    Stopwatch clock;
    const auto& g = p.graph;
    // variables
    // On the heap, reached through one thread_local lookup: with the object itself thread_local
    // the optimiser folded its address into MaxFlow's loops, a __tls_get_addr call per access in
    // this position-independent library (7 % of SSVM training).
    thread_local std::unique_ptr<Workspace> tls;
    if (!tls) tls = std::make_unique<Workspace>();
    Workspace& ws = *tls;
    auto& first = ws.first;
    first.resize(g.nodes.size());
    int N = 0;
    for (std::size_t u = 0; u < g.nodes.size(); ++u) {
      first[u] = N;
      N += g.nodes[u].num_labels;
    }
    const int S = 2 * N, T = 2 * N + 1;
    auto mirror = [&](int v) { return v < N ? v + N : (v < 2 * N ? v - N : (v == S ? T : S)); };
    // energy coefficients (minimisation)
    auto& a = ws.a;
    a.assign(N, 0.0);
    for (std::size_t u = 0; u < g.nodes.size(); ++u)
      for (int k = 0; k < g.nodes[u].num_labels; ++k) a[first[u] + k] = -p.unary[u][k];
    MaxFlow& mf = ws.mf;
    mf.reset(2 * N + 2);
    auto& pairs = ws.pairs;   // mirrored arc pairs (for symmetrisation)
    pairs.clear();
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
    const int num_arcs = mf.arcs();
    auto& ok = ws.ok;   // arcs of the residual graph
    ok.resize(num_arcs);
    for (int arc = 0; arc < num_arcs; ++arc) ok[arc] = mf.residual(arc) > reps;
    // strong persistencies: residual reachability from the source
    auto& reach = ws.reach;
    reach.assign(2 * N + 2, 0);
    auto& q = ws.stack;
    q.assign(1, S);
    reach[S] = 1;
    while (!q.empty()) {
      const int u = q.back();
      q.pop_back();
      for (int i = mf.out_begin(u); i < mf.out_end(u); ++i) {
        const int arc = mf.arc_at(i), v = mf.to(arc);
        if (ok[arc] && !reach[v]) {
          reach[v] = 1;
          q.push_back(v);
        }
      }
    }
    auto& x = ws.x;
    x.assign(N, 0.5);
    auto& free_lit = ws.free_lit;
    free_lit.assign(2 * N, 0);
    for (int v = 0; v < N; ++v) {
      if (reach[v]) x[v] = 0.0;
      else if (reach[v + N]) x[v] = 1.0;
      else free_lit[v] = free_lit[v + N] = 1;
    }
    // weak persistencies: 2-SAT over the free literals' residual subgraph (CSR, arcs in the
    // max-flow graph's order, which fixes Tarjan's component numbering)
    ws.sub_start.assign(2 * N + 1, 0);
    ws.sub_to.clear();
    for (int u = 0; u < 2 * N; ++u) {
      if (free_lit[u])
        for (int i = mf.out_begin(u); i < mf.out_end(u); ++i) {
          const int arc = mf.arc_at(i), v = mf.to(arc);
          if (ok[arc] && v < 2 * N && free_lit[v]) ws.sub_to.push_back(v);
        }
      ws.sub_start[u + 1] = static_cast<int>(ws.sub_to.size());
    }
    const int ncomp = strongly_connected(ws, 2 * N);
    const auto& comp = ws.comp;
    auto& self = ws.self;
    auto& tainted = ws.tainted;
    self.assign(ncomp, 0);
    for (int v = 0; v < N; ++v)
      if (free_lit[v] && comp[v] == comp[v + N]) self[comp[v]] = 1;
    // A component is tainted if it is self-contradictory or reaches one that is; successors
    // have smaller numbers, and popped visits the components in increasing number.
    tainted = self;
    for (int u : ws.popped)
      for (int i = ws.sub_start[u]; i < ws.sub_start[u + 1]; ++i)
        if (tainted[comp[ws.sub_to[i]]]) tainted[comp[u]] = 1;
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
