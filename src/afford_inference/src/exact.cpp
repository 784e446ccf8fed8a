// "exact": certified MAP for the per-video MRF (chains of segments, each a clique of at most
// 5 object nodes and 1 sub-activity node; temporal edges join a node to the same node of the next
// segment).
//
// 1. MPLP (Globerson & Jaakkola 2007) block-coordinate descent on the pairwise LP dual gives a
//    reparametrisation: score(y) = sum_u b_u(y_u) + sum_e t_e(y_a, y_b) with every t_e <= 0 and
//    max t_e = 0, so U = sum_u max b_u bounds the MAP. Argmax decodings polished by ICM give the
//    incumbent L. U - L <= tolerance proves the incumbent optimal (typical for trained weights).
// 2. Otherwise a segment-level bound and exact search: with C_s(x) = the reparametrised score of
//    segment s's joint state x (its node beliefs and intra-segment edges, maximised exactly by
//    branch and bound over the <= 6 nodes), U' = sum_s max C_s is a tighter bound, and only the
//    joint states with C_s(x) >= max C_s - (U' - L) can belong to a labeling that beats L. Those
//    are enumerated (branch and bound again) and a Viterbi pass over them with the temporal
//    terms finds the best labeling among them: the MAP, proven. If the candidate lists would
//    exceed a memory cap the engine returns the incumbent with the bound U', certified = false.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <optional>
#include <string>
#include <vector>

#include "engines.hpp"
#include "relaxed.hpp"

namespace afford::inference::detail {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr int kMaxLabels = 12;
constexpr std::size_t kMaxCandidates = 8'000'000;   // joint states kept over the whole video

struct Problem {
  const mrf::Potentials& p;
  int num_nodes;
  std::vector<int> K;                                   // labels per node
  std::vector<std::array<double, kMaxLabels>> belief;   // b_u
  std::vector<std::array<double, kMaxLabels>> msg_a, msg_b;   // edge -> end a / end b
  std::vector<std::vector<std::pair<int, int>>> incident;     // node -> (edge, side)

  explicit Problem(const mrf::Potentials& pp) : p(pp) {
    const auto& g = p.graph;
    num_nodes = static_cast<int>(g.nodes.size());
    K.resize(num_nodes);
    belief.resize(num_nodes);
    incident.resize(num_nodes);
    for (int u = 0; u < num_nodes; ++u) {
      K[u] = g.nodes[u].num_labels;
      belief[u].fill(-kInf);
      for (int k = 0; k < K[u]; ++k) belief[u][k] = p.unary[u][k];
    }
    msg_a.assign(g.edges.size(), {});
    msg_b.assign(g.edges.size(), {});
    for (std::size_t e = 0; e < g.edges.size(); ++e) {
      incident[g.edges[e].a].push_back({static_cast<int>(e), 0});
      incident[g.edges[e].b].push_back({static_cast<int>(e), 1});
    }
  }
  int a(int e) const { return p.graph.edges[e].a; }
  int b(int e) const { return p.graph.edges[e].b; }
  // reparametrised edge term t_e(ka, kb) <= 0
  double t(int e, int ka, int kb) const {
    return p.pairwise[e][ka * K[b(e)] + kb] - msg_a[e][ka] - msg_b[e][kb];
  }

  void update(int e) {
    const int A = a(e), B = b(e), Ka = K[A], Kb = K[B];
    std::array<double, kMaxLabels> la, lb, ma, mb;
    for (int k = 0; k < Ka; ++k) la[k] = belief[A][k] - msg_a[e][k];
    for (int k = 0; k < Kb; ++k) lb[k] = belief[B][k] - msg_b[e][k];
    ma.fill(-kInf);
    mb.fill(-kInf);
    const double* th = p.pairwise[e].data();
    for (int i = 0; i < Ka; ++i)
      for (int j = 0; j < Kb; ++j) {
        const double v = th[i * Kb + j];
        ma[i] = std::max(ma[i], lb[j] + v);
        mb[j] = std::max(mb[j], la[i] + v);
      }
    for (int i = 0; i < Ka; ++i) {
      msg_a[e][i] = 0.5 * (ma[i] - la[i]);
      belief[A][i] = la[i] + msg_a[e][i];
    }
    for (int j = 0; j < Kb; ++j) {
      msg_b[e][j] = 0.5 * (mb[j] - lb[j]);
      belief[B][j] = lb[j] + msg_b[e][j];
    }
  }

  double bound() const {
    double s = p.constant;
    for (int u = 0; u < num_nodes; ++u)
      s += *std::max_element(belief[u].begin(), belief[u].begin() + K[u]);
    return s;
  }
  std::vector<int> decode() const {
    std::vector<int> x(num_nodes);
    for (int u = 0; u < num_nodes; ++u)
      x[u] = static_cast<int>(std::max_element(belief[u].begin(), belief[u].begin() + K[u]) -
                              belief[u].begin());
    return x;
  }
  // Iterated conditional modes on the original potentials.
  void polish(std::vector<int>& x) const {
    for (int pass = 0; pass < 10; ++pass) {
      bool changed = false;
      for (int u = 0; u < num_nodes; ++u) {
        std::array<double, kMaxLabels> s;
        for (int k = 0; k < K[u]; ++k) s[k] = p.unary[u][k];
        for (const auto& [e, side] : incident[u]) {
          const int Kb = K[b(e)];
          for (int k = 0; k < K[u]; ++k)
            s[k] += side == 0 ? p.pairwise[e][k * Kb + x[b(e)]] : p.pairwise[e][x[a(e)] * Kb + k];
        }
        const int best = static_cast<int>(std::max_element(s.begin(), s.begin() + K[u]) - s.begin());
        if (s[best] > s[x[u]]) {
          x[u] = best;
          changed = true;
        }
      }
      if (!changed) break;
    }
  }
};

// One segment's clique: its nodes and the intra-segment edges between them (local indices).
struct Clique {
  std::vector<int> nodes;                       // graph node ids
  struct LocalEdge { int e, i, j; };            // graph edge e, local i = its end a, j = end b
  std::vector<LocalEdge> edges;
  // [later end] -> (index in edges, the earlier end); search assigns nodes in local order
  std::vector<std::vector<std::pair<int, int>>> back;
};

struct Candidate {
  std::uint32_t code;   // mixed radix over the clique's nodes
  double value;         // C_s(x)
};

class CliqueSearch {
 public:
  // t_e with the earlier node's label `early` and the later node's label `late`
  double term(int le, int early, int late) const {
    const auto& E = c_.edges[le];
    return E.i < E.j ? P_.t(E.e, early, late) : P_.t(E.e, late, early);
  }
  CliqueSearch(const Problem& P, const Clique& c) : P_(P), c_(c) {
    const int m = static_cast<int>(c.nodes.size());
    order_.resize(m);
    for (int i = 0; i < m; ++i) {
      auto& o = order_[i];
      const int u = c.nodes[i];
      o.resize(P.K[u]);
      std::iota(o.begin(), o.end(), 0);
      std::sort(o.begin(), o.end(), [&](int x, int y) { return P.belief[u][x] > P.belief[u][y]; });
    }
    x_.assign(m, 0);
  }
  double maximum() {
    best_ = -kInf;
    collect_ = nullptr;
    threshold_ = -kInf;
    dfs(0, 0.0);
    return best_;
  }
  // All states with C_s(x) >= threshold; false if more than `cap`.
  bool enumerate(double threshold, std::size_t cap, std::vector<Candidate>& out) {
    collect_ = &out;
    threshold_ = threshold;
    cap_ = cap;
    overflow_ = false;
    best_ = kInf;   // unused in this mode
    dfs(0, 0.0);
    return !overflow_;
  }
  std::uint32_t encode(const std::vector<int>& x) const {
    std::uint32_t code = 0;
    for (int i = static_cast<int>(x.size()) - 1; i >= 0; --i)
      code = code * static_cast<std::uint32_t>(P_.K[c_.nodes[i]]) + static_cast<std::uint32_t>(x[i]);
    return code;
  }

 private:
  // upper bound of the unassigned nodes given the assigned ones (edges between unassigned
  // nodes are <= 0 and dropped)
  double rest(int depth) const {
    double r = 0;
    const int m = static_cast<int>(c_.nodes.size());
    for (int j = depth; j < m; ++j) {
      const int u = c_.nodes[j];
      double best = -kInf;
      for (int k = 0; k < P_.K[u]; ++k) {
        double v = P_.belief[u][k];
        for (const auto& [le, i] : c_.back[j])
          if (i < depth) v += term(le, x_[i], k);
        best = std::max(best, v);
      }
      r += best;
    }
    return r;
  }
  void dfs(int depth, double partial) {
    if (overflow_) return;
    const int m = static_cast<int>(c_.nodes.size());
    if (depth == m) {
      if (collect_) {
        if (partial >= threshold_) {
          if (collect_->size() >= cap_) {
            overflow_ = true;
            return;
          }
          collect_->push_back({encode(x_), partial});
        }
      } else if (partial > best_) {
        best_ = partial;
      }
      return;
    }
    const double need = collect_ ? threshold_ : best_;
    const int u = c_.nodes[depth];
    for (int k : order_[depth]) {
      double v = partial + P_.belief[u][k];
      for (const auto& [le, i] : c_.back[depth]) v += term(le, x_[i], k);
      x_[depth] = k;
      if (v + rest(depth + 1) < (collect_ ? need : best_)) continue;
      dfs(depth + 1, v);
    }
  }

  const Problem& P_;
  const Clique& c_;
  std::vector<std::vector<int>> order_;
  std::vector<int> x_;
  double best_ = -kInf, threshold_ = -kInf;
  std::vector<Candidate>* collect_ = nullptr;
  std::size_t cap_ = 0;
  bool overflow_ = false;
};

class Exact final : public Engine {
 public:
  explicit Exact(const EngineOptions& o) : o_(o) {}
  std::string name() const override { return "exact"; }

  Result solve(const mrf::Potentials& p) const override {
    Stopwatch clock;
    Problem P(p);
    const auto& g = p.graph;
    const int E = static_cast<int>(g.edges.size());
    const double tol = certificate_tolerance(p);
    Result r;

    std::vector<int> best_x(P.num_nodes, 0);
    for (int u = 0; u < P.num_nodes; ++u)
      best_x[u] = static_cast<int>(std::max_element(p.unary[u].begin(), p.unary[u].end()) -
                                   p.unary[u].begin());
    P.polish(best_x);
    double lb = mrf::score(p, best_x);
    double ub = kInf;
    auto try_decode = [&] {
      auto x = P.decode();
      P.polish(x);
      const double s = mrf::score(p, x);
      if (s > lb) {
        lb = s;
        best_x = std::move(x);
      }
    };
    // 2. segment cliques
    const int S = g.num_segments;
    std::vector<Clique> cl(S);
    std::vector<int> local(P.num_nodes, -1);
    for (int u = 0; u < P.num_nodes; ++u) {
      auto& c = cl[g.nodes[u].segment];
      local[u] = static_cast<int>(c.nodes.size());
      c.nodes.push_back(u);
    }
    for (auto& c : cl) c.back.assign(c.nodes.size(), {});
    struct Temporal { int e, i, j; };     // local i in s-1, local j in s
    std::vector<std::vector<Temporal>> temporal(S);
    for (int e = 0; e < E; ++e) {
      const int A = g.edges[e].a, B = g.edges[e].b;
      const int sa = g.nodes[A].segment, sb = g.nodes[B].segment;
      if (sa == sb) {
        auto& c = cl[sa];
        const int i = local[A], j = local[B];
        c.edges.push_back({e, i, j});
        // dfs assigns nodes in local order; register the edge at its later end
        if (i < j) c.back[j].push_back({static_cast<int>(c.edges.size()) - 1, i});
        else c.back[i].push_back({static_cast<int>(c.edges.size()) - 1, j});
      } else {
        temporal[sb].push_back({e, local[A], local[B]});
      }
    }
    // 1. MPLP sweeps, alternating direction
    int sweeps = 0;
    auto run_sweeps = [&](int target) {
      double prev = kInf;
      for (; sweeps < target && E > 0; ++sweeps) {
        if (sweeps % 2 == 0)
          for (int e = 0; e < E; ++e) P.update(e);
        else
          for (int e = E - 1; e >= 0; --e) P.update(e);
        ub = P.bound();
        try_decode();
        if (ub - lb <= tol) return;
        if (prev - ub < 1e-9 * std::max(1.0, std::fabs(ub)) && sweeps >= 4) return;   // converged
        prev = ub;
        if (clock.seconds() > o_.time_limit_seconds) return;
      }
      if (E == 0) ub = P.bound();
    };
    // 2. the segment-level bound and search with the current reparametrisation; nullopt when
    // the candidate states would exceed `cap`
    auto segment_stage = [&](std::size_t cap) -> std::optional<Result> {
      const std::string mplp = std::to_string(sweeps) + " MPLP sweeps";
      std::vector<double> cmax(S);
      double useg = p.constant;
      for (int s = 0; s < S; ++s) {
        CliqueSearch cs(P, cl[s]);
        cmax[s] = cs.maximum();
        useg += cmax[s];
      }
      ub = std::min(ub, useg);
      if (ub - lb <= tol) return finish(p, best_x, lb, lb, true, "optimal (segment certificate, " + mplp + ")", clock);

      const double slack = ub - lb + tol;
      std::vector<std::vector<Candidate>> cand(S);
      std::size_t total = 0;
      for (int s = 0; s < S; ++s) {
        CliqueSearch cs(P, cl[s]);
        if (!cs.enumerate(cmax[s] - slack, cap - total, cand[s]))
          return std::nullopt;
        total += cand[s].size();
      }
      // 3. Viterbi over the candidates; suffix[s] bounds the segments after s
      std::vector<double> suffix(S + 1, 0.0);
      for (int s = S - 1; s >= 0; --s) suffix[s] = suffix[s + 1] + cmax[s];
      std::vector<std::vector<double>> V(S);
      std::vector<std::vector<int>> from(S);
      auto decode_code = [&](int s, std::uint32_t code, std::vector<int>& x) {
        x.resize(cl[s].nodes.size());
        for (std::size_t i = 0; i < x.size(); ++i) {
          const auto k = static_cast<std::uint32_t>(P.K[cl[s].nodes[i]]);
          x[i] = static_cast<int>(code % k);
          code /= k;
        }
      };
      const double need = lb - p.constant - tol;   // a labeling must reach this to matter
      std::vector<int> xs, xp;
      for (int s = 0; s < S; ++s) {
        auto& cs = cand[s];
        V[s].assign(cs.size(), -kInf);
        from[s].assign(cs.size(), -1);
        if (s == 0) {
          for (std::size_t k = 0; k < cs.size(); ++k) V[0][k] = cs[k].value;
        } else {
          // previous states sorted by value, so the scan stops once nothing can beat the best
          std::vector<int> prev_order;
          for (std::size_t k = 0; k < cand[s - 1].size(); ++k)
            if (V[s - 1][k] > -kInf) prev_order.push_back(static_cast<int>(k));
          std::sort(prev_order.begin(), prev_order.end(),
                    [&](int x, int y) { return V[s - 1][x] > V[s - 1][y]; });
          std::vector<std::vector<int>> prev_x(prev_order.size());
          for (std::size_t q = 0; q < prev_order.size(); ++q)
            decode_code(s - 1, cand[s - 1][prev_order[q]].code, prev_x[q]);
          for (std::size_t k = 0; k < cs.size(); ++k) {
            decode_code(s, cs[k].code, xs);
            double best = -kInf;
            int arg = -1;
            for (std::size_t q = 0; q < prev_order.size(); ++q) {
              const double vp = V[s - 1][prev_order[q]];
              if (vp <= best) break;   // temporal terms are <= 0
              double v = vp;
              for (const auto& t : temporal[s]) v += P.t(t.e, prev_x[q][t.i], xs[t.j]);
              if (v > best) {
                best = v;
                arg = prev_order[q];
              }
            }
            if (arg < 0) continue;
            const double total_v = best + cs[k].value;
            if (total_v + suffix[s + 1] < need) continue;   // cannot beat the incumbent
            V[s][k] = total_v;
            from[s][k] = arg;
          }
        }
        if (s == 0)
          for (std::size_t k = 0; k < cs.size(); ++k)
            if (V[0][k] + suffix[1] < need) V[0][k] = -kInf;
      }
      int arg = -1;
      double best = -kInf;
      if (S > 0)
        for (std::size_t k = 0; k < cand[S - 1].size(); ++k)
          if (V[S - 1][k] > best) {
            best = V[S - 1][k];
            arg = static_cast<int>(k);
          }
      if (arg >= 0) {
        std::vector<int> x(P.num_nodes);
        for (int s = S - 1; s >= 0; --s) {
          decode_code(s, cand[s][arg].code, xs);
          for (std::size_t i = 0; i < xs.size(); ++i) x[cl[s].nodes[i]] = xs[i];
          arg = from[s][arg];
        }
        const double sc = mrf::score(p, x);
        if (sc > lb) {
          lb = sc;
          best_x = std::move(x);
        }
      }
      return finish(p, best_x, lb, lb, true,
                    "optimal (segment search, " + mplp + ", " + std::to_string(total) +
                        " candidate states)",
                    clock);
    };

    // More sweeps tighten the reparametrisation; the segment stage usually needs only a few.
    const int schedule[] = {3, 10, 30, 100, 300};
    const std::size_t caps[] = {20'000, 200'000, 1'000'000, 4'000'000, kMaxCandidates};
    for (int i = 0; i < 5; ++i) {
      run_sweeps(schedule[i]);
      if (ub - lb <= tol)
        return finish(p, best_x, lb, lb, true,
                      "optimal (LP certificate, " + std::to_string(sweeps) + " MPLP sweeps)", clock);
      if (auto r = segment_stage(caps[i])) return *r;
      if (clock.seconds() > o_.time_limit_seconds) break;
    }
    return finish(p, best_x, lb, ub, false,
                  "not certified: too many candidate states (gap " + std::to_string(ub - lb) + ")",
                  clock);
  }

 private:
  Result finish(const mrf::Potentials& p, const std::vector<int>& x, double score, double bound,
                bool certified, std::string status, const Stopwatch& clock) const {
    Result r;
    r.labeling = mrf::labeling_from_nodes(p.graph, x);
    r.score = score;
    r.bound = bound;
    r.certified = certified;
    r.status = std::move(status);
    r.seconds = clock.seconds();
    return r;
  }
  EngineOptions o_;
};

}  // namespace

std::unique_ptr<Engine> make_exact(const EngineOptions& o) { return std::make_unique<Exact>(o); }

}  // namespace afford::inference::detail
