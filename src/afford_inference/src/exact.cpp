// "exact": certified MAP for the per-video MRF (chains of segments, each a clique of at most
// 5 object nodes and 1 sub-activity node; temporal edges join a node to the same node of the next
// segment).
//
// 1. MPLP (Globerson & Jaakkola 2007) block-coordinate descent on the pairwise LP dual gives a
//    reparametrisation: score(y) = const + sum_u b_u(y_u) + sum_e t_e(y_a, y_b) with every
//    t_e <= 0, so U = const + sum_u max b_u bounds the MAP. Argmax decodings polished by ICM give
//    the incumbent L. U - L <= tolerance proves the incumbent optimal.
// 2. Otherwise the segment bound: C_s(x) = the reparametrised score of segment s's joint state x
//    (node beliefs + intra-segment edges; the temporal terms are <= 0 and left out), maximised
//    exactly by branch and bound over the <= 6 nodes: U' = const + sum_s max C_s <= U, because
//    the clique is solved exactly where the LP relaxes its cycles.
// 3. Exact search: a labeling y scores at most U' - sum_s (max C_s - C_s(y_s)), so if every
//    segment's state lies within `slack` of its maximum, the best such labeling (a Viterbi pass
//    over those candidate states with the temporal terms) is compared with U' - slack: any
//    labeling with a state outside the lists scores below it. The slack grows from (U'-L)/16
//    (a cheap Viterbi that usually finds the optimum, improving L) up to U' - L (complete); the
//    first slack with L >= U' - slack proves L optimal. States that cannot reach L given the
//    best Viterbi value of the previous segment are never enumerated, and each state's best
//    predecessor is found by branch and bound over a trie of the previous states.
//    Candidate lists over a per-stage cap send the engine back to more MPLP sweeps (a tighter
//    reparametrisation, shorter lists); past the last cap or the time limit it returns the
//    incumbent with the bound, certified = false.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>
#include <vector>

#include "engines.hpp"
#include "relaxed.hpp"

namespace afford::inference::detail {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr int kMaxLabels = 12;
constexpr int kMaxClique = 8;                        // nodes per segment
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
};

struct Candidate {
  std::uint32_t code;   // mixed radix over the clique's nodes
  double value;         // C_s(x)
};

// Branch and bound over one clique's joint states. Nodes are assigned in local order; acc_[d][j]
// holds, for every node j >= d, its belief plus the terms of its edges to the nodes already
// assigned, so sum_j max acc_[d][j] bounds the unassigned part (edges among unassigned nodes are
// <= 0 and dropped). Labels are tried best first, so the loop stops at the first that cannot
// reach the target.
class CliqueSearch {
 public:
  CliqueSearch(const Problem& P, const Clique& c) : m_(static_cast<int>(c.nodes.size())) {
    for (int i = 0; i < m_; ++i) {
      const int u = c.nodes[i];
      K_[i] = P.K[u];
      for (int k = 0; k < K_[i]; ++k) acc_[0][i][k] = P.belief[u][k];
    }
    for (const auto& E : c.edges) {
      const int lo = std::min(E.i, E.j), hi = std::max(E.i, E.j);
      auto& tab = table_[lo][hi];
      tab.assign(static_cast<std::size_t>(K_[lo]) * K_[hi], 0.0);
      for (int x = 0; x < K_[lo]; ++x)
        for (int y = 0; y < K_[hi]; ++y)
          tab[x * K_[hi] + y] = E.i < E.j ? P.t(E.e, x, y) : P.t(E.e, y, x);
    }
  }
  // max over joint states of C_s; `floor`: a value known to be reached (prunes from the start)
  double maximum(double floor = -kInf) {
    collect_ = nullptr;
    best_ = floor;
    dfs(0, 0.0);
    return best_;
  }
  // All states with C_s(x) >= threshold; false if more than `cap`.
  bool enumerate(double threshold, std::size_t cap, std::vector<Candidate>& out) {
    collect_ = &out;
    best_ = threshold;
    cap_ = cap;
    overflow_ = false;
    dfs(0, 0.0);
    return !overflow_;
  }
  // C_s of a given joint state (local order)
  double value(const int* x) const {
    double v = 0;
    for (int i = 0; i < m_; ++i) {
      v += acc_[0][i][x[i]];
      for (int j = i + 1; j < m_; ++j)
        if (!table_[i][j].empty()) v += table_[i][j][x[i] * K_[j] + x[j]];
    }
    return v;
  }

 private:
  using Row = std::array<double, kMaxLabels>;
  static double row_max(const Row& r, int K) { return *std::max_element(r.begin(), r.begin() + K); }

  void dfs(int d, double partial) {
    if (overflow_) return;
    if (d == m_) {
      if (collect_) {
        if (collect_->size() >= cap_) {
          overflow_ = true;
          return;
        }
        std::uint32_t code = 0;
        for (int i = m_ - 1; i >= 0; --i)
          code = code * static_cast<std::uint32_t>(K_[i]) + static_cast<std::uint32_t>(x_[i]);
        collect_->push_back({code, partial});
      } else if (partial > best_) {
        best_ = partial;
      }
      return;
    }
    const Row& own = acc_[d][d];
    std::array<int, kMaxLabels> order;
    std::iota(order.begin(), order.begin() + K_[d], 0);
    std::sort(order.begin(), order.begin() + K_[d], [&](int x, int y) { return own[x] > own[y]; });
    double loose = 0;   // bound of the later nodes ignoring the label chosen here
    for (int j = d + 1; j < m_; ++j) loose += row_max(acc_[d][j], K_[j]);
    for (int q = 0; q < K_[d]; ++q) {
      const int k = order[q];
      const double v = partial + own[k];
      // collecting keeps states >= threshold; maximising needs states > the best so far
      if (collect_ ? v + loose < best_ : v + loose <= best_) break;
      double rest = 0;
      for (int j = d + 1; j < m_; ++j) {
        Row& nxt = acc_[d + 1][j];
        const Row& cur = acc_[d][j];
        const auto& tab = table_[d][j];
        if (tab.empty()) {
          nxt = cur;
        } else {
          const double* t = tab.data() + k * K_[j];
          for (int l = 0; l < K_[j]; ++l) nxt[l] = cur[l] + t[l];
        }
        rest += row_max(nxt, K_[j]);
      }
      if (collect_ ? v + rest < best_ : v + rest <= best_) continue;
      x_[d] = k;
      dfs(d + 1, v);
    }
  }

  int m_;
  std::array<int, kMaxClique> K_{}, x_{};
  std::array<std::array<Row, kMaxClique>, kMaxClique + 1> acc_{};
  std::array<std::array<std::vector<double>, kMaxClique>, kMaxClique> table_;
  double best_ = -kInf;
  std::vector<Candidate>* collect_ = nullptr;
  std::size_t cap_ = 0;
  bool overflow_ = false;
};

// The previous segment's surviving states as a trie over their labels (local order), each trie
// node holding the best Viterbi value below it. The best predecessor of a state is found by
// branch and bound down the trie: the temporal terms of the labels fixed so far are exact, those
// of the nodes below are bounded by their maxima, so a subtree is skipped when even that bound
// cannot beat the best predecessor found.
class Predecessors {
 public:
  using Labels = std::array<int, kMaxClique>;
  using Terms = std::array<std::array<double, kMaxLabels>, kMaxClique>;

  void build(int m, const std::vector<Labels>& x, const std::vector<double>& v) {
    m_ = m;
    x_ = &x;
    v_ = &v;
    nodes_.clear();
    child_.clear();
    order_.resize(x.size());
    std::iota(order_.begin(), order_.end(), 0);
    std::sort(order_.begin(), order_.end(), [&](int a, int b) {
      return std::lexicographical_compare(x[a].begin(), x[a].begin() + m, x[b].begin(), x[b].begin() + m);
    });
    root_ = make(0, static_cast<int>(order_.size()), 0, -1);
  }
  double top() const { return nodes_[root_].best; }
  // max over the states q of V(q) + sum_i tau[i][q_i] (and which q); rest[d] = sum over
  // i >= d of max_l tau[i][l]
  std::pair<double, int> best(const Terms& tau, const std::array<double, kMaxClique + 1>& rest) const {
    double best = -kInf;
    int arg = -1;
    search(root_, 0, 0.0, tau, rest, best, arg);
    return {best, arg};
  }

 private:
  struct Node { double best; int label, first, count, state; };

  int make(int lo, int hi, int d, int label) {
    if (d == m_) {   // candidate states are distinct: one state per leaf
      nodes_.push_back({(*v_)[order_[lo]], label, 0, 0, order_[lo]});
      return static_cast<int>(nodes_.size()) - 1;
    }
    std::vector<int> kids;
    for (int a = lo; a < hi;) {
      const int l = (*x_)[order_[a]][d];
      int b = a;
      while (b < hi && (*x_)[order_[b]][d] == l) ++b;
      kids.push_back(make(a, b, d + 1, l));
      a = b;
    }
    std::sort(kids.begin(), kids.end(), [&](int a, int b) { return nodes_[a].best > nodes_[b].best; });
    nodes_.push_back({nodes_[kids[0]].best, label, static_cast<int>(child_.size()),
                      static_cast<int>(kids.size()), -1});
    child_.insert(child_.end(), kids.begin(), kids.end());
    return static_cast<int>(nodes_.size()) - 1;
  }
  void search(int node, int d, double acc, const Terms& tau,
              const std::array<double, kMaxClique + 1>& rest, double& best, int& arg) const {
    const Node& n = nodes_[node];
    if (d == m_) {
      if (n.best + acc > best) {
        best = n.best + acc;
        arg = n.state;
      }
      return;
    }
    for (int c = n.first; c < n.first + n.count; ++c) {
      const Node& ch = nodes_[child_[c]];
      if (ch.best + acc + rest[d] <= best) break;   // children sorted by best; tau <= rest
      const double a2 = acc + tau[d][ch.label];
      if (ch.best + a2 + rest[d + 1] <= best) continue;
      search(child_[c], d + 1, a2, tau, rest, best, arg);
    }
  }

  int m_ = 0, root_ = 0;
  const std::vector<Labels>* x_ = nullptr;
  const std::vector<double>* v_ = nullptr;
  std::vector<int> order_;
  std::vector<Node> nodes_;
  std::vector<int> child_;
};

// Each segment's clique and the temporal edges into it.
struct Temporal { int e, i, j; };     // graph edge e, local i in segment s-1, local j in s
struct Segments {
  std::vector<Clique> cliques;
  std::vector<std::vector<Temporal>> temporal;   // [s]: the edges from segment s-1 into s
};

Segments split_into_segments(const mrf::Graph& g) {
  const int S = g.num_segments;
  Segments out;
  out.cliques.resize(S);
  out.temporal.resize(S);
  std::vector<int> local(g.nodes.size(), -1);
  for (std::size_t u = 0; u < g.nodes.size(); ++u) {
    auto& c = out.cliques[g.nodes[u].segment];
    local[u] = static_cast<int>(c.nodes.size());
    c.nodes.push_back(static_cast<int>(u));
    if (static_cast<int>(c.nodes.size()) > kMaxClique)
      throw std::invalid_argument("exact: segment " + std::to_string(g.nodes[u].segment) +
                                  " has more than " + std::to_string(kMaxClique) + " nodes");
  }
  for (int e = 0; e < static_cast<int>(g.edges.size()); ++e) {
    const int A = g.edges[e].a, B = g.edges[e].b;
    const int sa = g.nodes[A].segment, sb = g.nodes[B].segment;
    if (sa == sb) out.cliques[sa].edges.push_back({e, local[A], local[B]});
    else out.temporal[sb].push_back({e, local[A], local[B]});
  }
  return out;
}

// The candidate states of every segment in one Viterbi pass, with each state's best value V
// (over the labelings of the segments up to it) and the predecessor state it comes from.
struct Lattice {
  explicit Lattice(int S) : cand(S), V(S), from(S) {}
  std::vector<std::vector<Candidate>> cand;
  std::vector<std::vector<double>> V;
  std::vector<std::vector<int>> from;
};

// One solve: the incumbent (L), the bound (U), the reparametrisation and the three steps of the
// file comment, as run() schedules them.
class Search {
 public:
  Search(const mrf::Potentials& p, const EngineOptions& o)
      : p_(p), o_(o), P_(p), E_(static_cast<int>(p.graph.edges.size())), S_(p.graph.num_segments),
        tol_(certificate_tolerance(p)), segments_(split_into_segments(p.graph)), cmax_(S_),
        suffix_(S_ + 1, 0.0) {
    start_from_unaries();
  }

  // More sweeps tighten the reparametrisation and so shrink the candidate lists; the cap
  // grows with the sweeps so that an overflowing enumeration costs about what the next
  // sweeps cost. Within a stage the slack grows from a fraction of the gap: the Viterbi over
  // the few best states of every segment usually finds the optimum (a better incumbent), and
  // every labeling outside the lists scores below U' - slack, so incumbent >= U' - slack
  // proves it optimal.
  Result run() {
    const int schedule[] = {3, 10, 30, 100, 300, 1000, 3000};
    const std::size_t caps[] = {2'000, 5'000, 20'000, 50'000, 200'000, 1'000'000, kMaxCandidates};
    for (int stage = 0; stage < 7; ++stage) {
      run_sweeps(schedule[stage]);
      const std::string mplp = std::to_string(sweeps_) + " MPLP sweeps";
      if (ub_ - lb_ <= tol_) return certified("optimal (LP certificate, " + mplp + ")");
      const double useg = segment_bound();
      ub_ = std::min(ub_, useg);
      if (ub_ - lb_ <= tol_) return certified("optimal (segment certificate, " + mplp + ")");
      std::size_t total = 0;
      if (search_segments(useg, caps[stage], total))
        return certified("optimal (segment search, " + mplp + ", " + std::to_string(total) +
                         " candidate states)");
      if (late()) break;
    }
    const bool out_of_time = late();
    return finish(ub_, false,
                  std::string("not certified: ") +
                      (out_of_time ? "time limit" : "too many candidate states") + " (gap " +
                      std::to_string(ub_ - lb_) + ")");
  }

 private:
  bool late() const { return clock_.seconds() > o_.time_limit_seconds; }

  // The first incumbent: every node's best unary label, polished.
  void start_from_unaries() {
    best_x_.assign(P_.num_nodes, 0);
    for (int u = 0; u < P_.num_nodes; ++u)
      best_x_[u] = static_cast<int>(std::max_element(p_.unary[u].begin(), p_.unary[u].end()) -
                                    p_.unary[u].begin());
    P_.polish(best_x_);
    lb_ = mrf::score(p_, best_x_);
  }

  // A labeling, polished, replaces the incumbent if it scores higher.
  void offer(std::vector<int> x) {
    P_.polish(x);
    const double s = mrf::score(p_, x);
    if (s > lb_) {
      lb_ = s;
      best_x_ = std::move(x);
    }
  }

  // 1. MPLP sweeps up to `target` in all, alternating direction.
  void run_sweeps(int target) {
    double prev = kInf;
    for (; sweeps_ < target && E_ > 0; ++sweeps_) {
      if (sweeps_ % 2 == 0)
        for (int e = 0; e < E_; ++e) P_.update(e);
      else
        for (int e = E_ - 1; e >= 0; --e) P_.update(e);
      ub_ = P_.bound();
      if (sweeps_ < 4 || sweeps_ % 4 == 3) offer(P_.decode());   // ICM costs about a sweep
      if (ub_ - lb_ <= tol_) return;
      if (prev - ub_ < 1e-9 * std::max(1.0, std::fabs(ub_)) && sweeps_ >= 4) return;   // converged
      prev = ub_;
      if (late()) return;
    }
    if (E_ == 0) ub_ = P_.bound();
  }

  // 2. The segment bound U': cmax_[s] = max C_s with the current reparametrisation.
  double segment_bound() {
    double useg = p_.constant;
    std::array<int, kMaxClique> xl{};
    for (int s = 0; s < S_; ++s) {
      const Clique& c = segments_.cliques[s];
      CliqueSearch cs(P_, c);
      for (std::size_t i = 0; i < c.nodes.size(); ++i) xl[i] = best_x_[c.nodes[i]];
      cmax_[s] = cs.maximum(cs.value(xl.data()));   // the incumbent's state is reached
      useg += cmax_[s];
    }
    for (int s = S_ - 1; s >= 0; --s) suffix_[s] = suffix_[s + 1] + cmax_[s];
    return useg;
  }

  // 3. Viterbi passes with a growing slack until the incumbent is proven optimal (true), the
  // candidate states overflow `cap` or time runs out (false).
  bool search_segments(double useg, std::size_t cap, std::size_t& total) {
    double slack = (useg - lb_) / 16;
    while (true) {
      slack = std::min(slack, useg - lb_ + tol_);
      if (!viterbi(slack, cap, total)) return false;
      if (lb_ >= useg - slack - tol_) return true;
      slack *= 4;
      if (late()) return false;
    }
  }

  // Viterbi over the candidate states of every segment, those within `slack` of its maximum,
  // with the temporal terms: the best labeling made of them is offered as incumbent. A state is
  // enumerated only if it can still lead to the incumbent's score: its value plus the best
  // Viterbi value of the previous segment plus the segment maxima after it. false when the
  // states would exceed `cap` in all; `total`: how many there were.
  bool viterbi(double slack, std::size_t cap, std::size_t& total) {
    Lattice L(S_);
    total = 0;
    double top = 0;   // best Viterbi value so far
    const double need = lb_ - p_.constant - tol_;   // a labeling must reach this to matter
    for (int s = 0; s < S_; ++s) {
      {
        CliqueSearch search(P_, segments_.cliques[s]);
        const double threshold = std::max(cmax_[s] - slack, need - top - suffix_[s + 1]);
        if (!search.enumerate(threshold, cap - total, L.cand[s])) return false;
        total += L.cand[s].size();
      }
      top = s == 0 ? start_lattice(need, L) : link_segment(s, need, top, L);
      if (top == -kInf) return true;   // nothing in the lists reaches the incumbent
    }
    offer_best_path(L);
    return true;
  }

  // The first segment's values are its states' own; returns the best of them.
  double start_lattice(double need, Lattice& L) const {
    const auto& cs = L.cand[0];
    L.V[0].assign(cs.size(), -kInf);
    L.from[0].assign(cs.size(), -1);
    for (std::size_t k = 0; k < cs.size(); ++k)
      if (cs[k].value + suffix_[1] >= need) L.V[0][k] = cs[k].value;
    return cs.empty() ? -kInf : std::max_element(L.V[0].begin(), L.V[0].end())[0];
  }

  // Every state of segment s gets its best predecessor among the surviving states of s-1 (a
  // branch and bound over their trie); returns the best value in segment s.
  double link_segment(int s, double need, double top, Lattice& L) const {
    const auto& cs = L.cand[s];
    L.V[s].assign(cs.size(), -kInf);
    L.from[s].assign(cs.size(), -1);
    std::vector<std::array<int, kMaxClique>> prev_x;
    std::vector<double> prev_v;
    std::vector<int> prev_id;
    for (std::size_t k = 0; k < L.cand[s - 1].size(); ++k)
      if (L.V[s - 1][k] > -kInf) {
        prev_x.emplace_back();
        decode_code(s - 1, L.cand[s - 1][k].code, prev_x.back());
        prev_v.push_back(L.V[s - 1][k]);
        prev_id.push_back(static_cast<int>(k));
      }
    const int mp = static_cast<int>(segments_.cliques[s - 1].nodes.size());
    Predecessors pred;
    pred.build(mp, prev_x, prev_v);
    std::array<int, kMaxClique> xs{};
    Predecessors::Terms tau{};
    std::array<double, kMaxClique + 1> rest{};
    for (std::size_t k = 0; k < cs.size(); ++k) {
      if (top + cs[k].value + suffix_[s + 1] < need) continue;
      decode_code(s, cs[k].code, xs);
      temporal_terms(s, xs, tau, rest);
      if (top + rest[0] + cs[k].value + suffix_[s + 1] < need) continue;
      const auto [best, arg] = pred.best(tau, rest);
      const double total_v = best + cs[k].value;
      if (arg < 0 || total_v + suffix_[s + 1] < need) continue;   // cannot beat the incumbent
      L.V[s][k] = total_v;
      L.from[s][k] = prev_id[arg];
    }
    return L.V[s].empty() ? -kInf : *std::max_element(L.V[s].begin(), L.V[s].end());
  }

  // tau[i][l]: the temporal term between label l of segment s-1's node i and the state xs of
  // segment s; rest[d] bounds the terms of nodes >= d.
  void temporal_terms(int s, const std::array<int, kMaxClique>& xs, Predecessors::Terms& tau,
                      std::array<double, kMaxClique + 1>& rest) const {
    const auto& prev = segments_.cliques[s - 1].nodes;
    const int mp = static_cast<int>(prev.size());
    for (int i = 0; i < mp; ++i) std::fill(tau[i].begin(), tau[i].begin() + P_.K[prev[i]], 0.0);
    for (const auto& t : segments_.temporal[s])
      for (int l = 0; l < P_.K[prev[t.i]]; ++l) tau[t.i][l] = P_.t(t.e, l, xs[t.j]);
    rest[mp] = 0;
    for (int i = mp - 1; i >= 0; --i)
      rest[i] = rest[i + 1] + *std::max_element(tau[i].begin(), tau[i].begin() + P_.K[prev[i]]);
  }

  // The best labeling in the lattice, traced back from the last segment, is offered.
  void offer_best_path(const Lattice& L) {
    int arg = -1;
    double best = -kInf;
    if (S_ > 0)
      for (std::size_t k = 0; k < L.cand[S_ - 1].size(); ++k)
        if (L.V[S_ - 1][k] > best) {
          best = L.V[S_ - 1][k];
          arg = static_cast<int>(k);
        }
    if (arg < 0) return;
    std::vector<int> x(P_.num_nodes);
    std::array<int, kMaxClique> xs{};
    for (int s = S_ - 1; s >= 0; --s) {
      decode_code(s, L.cand[s][arg].code, xs);
      const auto& nodes = segments_.cliques[s].nodes;
      for (std::size_t i = 0; i < nodes.size(); ++i) x[nodes[i]] = xs[i];
      arg = L.from[s][arg];
    }
    offer(std::move(x));
  }

  // A candidate's mixed-radix code -> its labels (local order).
  void decode_code(int s, std::uint32_t code, std::array<int, kMaxClique>& x) const {
    const auto& nodes = segments_.cliques[s].nodes;
    for (std::size_t i = 0; i < nodes.size(); ++i) {
      const auto k = static_cast<std::uint32_t>(P_.K[nodes[i]]);
      x[i] = static_cast<int>(code % k);
      code /= k;
    }
  }

  Result certified(std::string status) const { return finish(lb_, true, std::move(status)); }

  Result finish(double bound, bool is_certified, std::string status) const {
    Result r;
    r.labeling = mrf::labeling_from_nodes(p_.graph, best_x_);
    r.score = lb_;
    r.bound = bound;
    r.certified = is_certified;
    r.status = std::move(status);
    r.seconds = clock_.seconds();
    return r;
  }

  const mrf::Potentials& p_;
  const EngineOptions& o_;
  Stopwatch clock_;
  Problem P_;
  const int E_, S_;
  const double tol_;
  const Segments segments_;
  std::vector<int> best_x_;
  double lb_ = -kInf, ub_ = kInf;
  int sweeps_ = 0;
  std::vector<double> cmax_, suffix_;   // max C_s per segment; suffix_[s] = sum of cmax_ over >= s
};

class Exact final : public Engine {
 public:
  explicit Exact(const EngineOptions& o) : o_(o) {}
  std::string name() const override { return "exact"; }
  Result solve(const mrf::Potentials& p) const override { return Search(p, o_).run(); }

 private:
  EngineOptions o_;
};

}  // namespace

std::unique_ptr<Engine> make_exact(const EngineOptions& o) { return std::make_unique<Exact>(o); }

}  // namespace afford::inference::detail
