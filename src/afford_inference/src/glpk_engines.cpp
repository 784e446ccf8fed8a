// "glpk": the paper's MIP (engine.hpp) and "lp": the half-integral relaxation of training, both with
// GLPK. One builder: node indicators x (binary with sum-to-one for the MIP, continuous without it
// for the LP) and one continuous z per edge and label pair with a non-zero coefficient (a zero
// coefficient z changes nothing), linearised by z <= x_a, z <= x_b, z >= x_a + x_b - 1.
#include <glpk.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "engines.hpp"
#include "relaxed.hpp"

namespace afford::inference::detail {
namespace {

struct ProbDeleter {
  void operator()(glp_prob* p) const { glp_delete_prob(p); }
};

// GLPK keeps an environment per thread (created by its first call there) that only
// glp_free_env() releases: each worker thread that ever solved left ~5 KB behind (LeakSanitizer,
// 16 environments in one afford_inference test process). Released when a thread that built a
// model ends; no glp_prob outlives its solve, so none is alive then.
struct GlpkEnvironmentOfThisThread {
  ~GlpkEnvironmentOfThisThread() { glp_free_env(); }
};
thread_local GlpkEnvironmentOfThisThread glpk_environment_of_this_thread;

glp_prob* create_prob() {
  (void)&glpk_environment_of_this_thread;  // constructed in this thread: released at its end
  return glp_create_prob();
}

struct Model {
  std::unique_ptr<glp_prob, ProbDeleter> prob{create_prob()};
  std::vector<std::vector<int>> x_col;   // [node][class] -> GLPK column (1-based)
};

// mip: binary x, sum-to-one, all three linearisation rows. lp: continuous x, no sum-to-one, and
// only the rows that can bind (z <= x for a positive coefficient, z >= x_a + x_b - 1 for a
// negative one): the same LP optimum with a third of the rows.
Model build(const mrf::Potentials& p, bool mip) {
  Model m;
  glp_prob* P = m.prob.get();
  glp_set_obj_dir(P, GLP_MAX);
  glp_set_obj_coef(P, 0, p.constant);
  const auto& g = p.graph;
  std::vector<int> ia{0}, ja{0};
  std::vector<double> ar{0.0};
  auto add_row = [&](int type, double lo, double hi) {
    const int r = glp_add_rows(P, 1);
    glp_set_row_bnds(P, r, type, lo, hi);
    return r;
  };
  auto put = [&](int r, int c, double v) {
    ia.push_back(r);
    ja.push_back(c);
    ar.push_back(v);
  };
  m.x_col.resize(g.nodes.size());
  for (std::size_t u = 0; u < g.nodes.size(); ++u) {
    const int K = g.nodes[u].num_labels;
    const int c0 = glp_add_cols(P, K);
    for (int k = 0; k < K; ++k) {
      const int c = c0 + k;
      m.x_col[u].push_back(c);
      glp_set_col_bnds(P, c, GLP_DB, 0.0, 1.0);
      if (mip) glp_set_col_kind(P, c, GLP_BV);
      glp_set_obj_coef(P, c, p.unary[u][k]);
    }
    if (mip) {
      const int r = add_row(GLP_FX, 1.0, 1.0);
      for (int k = 0; k < K; ++k) put(r, c0 + k, 1.0);
    }
  }
  for (std::size_t e = 0; e < g.edges.size(); ++e) {
    const int a = g.edges[e].a, b = g.edges[e].b;
    const int Ka = g.nodes[a].num_labels, Kb = g.nodes[b].num_labels;
    for (int la = 0; la < Ka; ++la)
      for (int lb = 0; lb < Kb; ++lb) {
        const double theta = p.pairwise[e][la * Kb + lb];
        if (theta == 0.0) continue;
        const int z = glp_add_cols(P, 1);
        glp_set_col_bnds(P, z, GLP_DB, 0.0, 1.0);
        glp_set_obj_coef(P, z, theta);
        const int xa = m.x_col[a][la], xb = m.x_col[b][lb];
        if (mip || theta > 0) {
          int r = add_row(GLP_UP, 0.0, 0.0);   // z - x_a <= 0
          put(r, z, 1.0);
          put(r, xa, -1.0);
          r = add_row(GLP_UP, 0.0, 0.0);       // z - x_b <= 0
          put(r, z, 1.0);
          put(r, xb, -1.0);
        }
        if (mip || theta < 0) {
          const int r = add_row(GLP_LO, -1.0, 0.0);   // z - x_a - x_b >= -1
          put(r, z, 1.0);
          put(r, xa, -1.0);
          put(r, xb, -1.0);
        }
      }
  }
  if (ia.size() > 1)
    glp_load_matrix(P, static_cast<int>(ia.size()) - 1, ia.data(), ja.data(), ar.data());
  return m;
}

int ms(double seconds) {
  const double v = std::max(1.0, seconds * 1000.0);
  return v > 2e9 ? 2000000000 : static_cast<int>(v);
}

std::vector<std::vector<double>> node_values(const Model& m, bool from_mip) {
  std::vector<std::vector<double>> x(m.x_col.size());
  for (std::size_t u = 0; u < m.x_col.size(); ++u)
    for (int c : m.x_col[u]) {
      double v = from_mip ? glp_mip_col_val(m.prob.get(), c) : glp_get_col_prim(m.prob.get(), c);
      // simplex vertices are half-integral here; snap the round-off
      const double r = std::round(v * 2.0) / 2.0;
      if (std::fabs(v - r) < 1e-7) v = r;
      x[u].push_back(v);
    }
  return x;
}

// The simplex, quiet (GLPK's terminal output is per thread), under a time limit.
int solve_lp(Model& m, double seconds) {
  glp_term_out(GLP_OFF);
  glp_smcp smcp;
  glp_init_smcp(&smcp);
  smcp.msg_lev = GLP_MSG_OFF;
  smcp.tm_lim = ms(seconds);
  return glp_simplex(m.prob.get(), &smcp);
}

// A result without a labeling (every node -1) when the LP itself did not finish.
Result no_labeling(const mrf::Potentials& p, std::string status, const Stopwatch& clock) {
  Result r;
  r.status = std::move(status);
  r.labeling = mrf::labeling_from_nodes(p.graph, std::vector<int>(p.graph.nodes.size(), -1));
  r.score = mrf::score(p, r.labeling);
  r.seconds = clock.seconds();
  return r;
}

std::string percent(double gap) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.3g%%", gap * 100.0);
  return buf;
}

class GlpkMip final : public Engine {
 public:
  explicit GlpkMip(const EngineOptions& o) : o_(o) {}
  std::string name() const override { return "glpk"; }

  Result solve(const mrf::Potentials& p) const override {
    Stopwatch clock;
    Model m = build(p, true);
    Result r;
    std::mt19937 rng(o_.seed);
    const int lp_ret = solve_lp(m, o_.time_limit_seconds);
    if (lp_ret != 0 || glp_get_status(m.prob.get()) != GLP_OPT)
      return no_labeling(p, lp_ret == GLP_ETMLIM
                                ? std::string("time limit before the LP relaxation finished: no labeling")
                                : "LP relaxation failed (glp_simplex " + std::to_string(lp_ret) + ")",
                         clock);
    const double lp_bound = glp_get_obj_val(m.prob.get());
    glp_iocp iocp;
    glp_init_iocp(&iocp);
    iocp.msg_lev = GLP_MSG_OFF;
    iocp.tm_lim = ms(o_.time_limit_seconds - clock.seconds());
    const int ret = glp_intopt(m.prob.get(), &iocp);
    const int st = glp_mip_status(m.prob.get());
    if (ret == 0 && st == GLP_OPT) {
      const auto labels = decode_argmax(node_values(m, true), rng);
      r.labeling = mrf::labeling_from_nodes(p.graph, labels);
      r.score = mrf::score(p, labels);
      r.bound = r.score;
      r.certified = true;
      r.status = "optimal";
    } else {
      // as the authors' code: at the time limit the LP values are kept (argmax of the relaxation)
      const auto labels = decode_argmax(node_values(m, false), rng);
      r.labeling = mrf::labeling_from_nodes(p.graph, labels);
      r.score = mrf::score(p, labels);
      r.bound = lp_bound;
      const double gap = (r.bound - r.score) / std::max(1e-12, std::fabs(r.bound));
      r.status = (ret == GLP_ETMLIM ? "time limit: LP fallback, gap " : "MIP failed (glp_intopt " +
                                                                           std::to_string(ret) +
                                                                           "): LP fallback, gap ") +
                 percent(gap);
    }
    r.seconds = clock.seconds();
    return r;
  }

 private:
  EngineOptions o_;
};

class GlpkLp final : public Engine {
 public:
  explicit GlpkLp(const EngineOptions& o) : o_(o) {}
  std::string name() const override { return "lp"; }

  Result solve(const mrf::Potentials& p) const override {
    Stopwatch clock;
    Model m = build(p, false);
    Result r;
    std::mt19937 rng(o_.seed);
    const int ret = solve_lp(m, o_.time_limit_seconds);
    if (ret != 0 || glp_get_status(m.prob.get()) != GLP_OPT)
      return no_labeling(p, "LP failed (glp_simplex " + std::to_string(ret) + ")", clock);
    auto x = node_values(m, false);
    const bool integral = is_one_hot(x);
    r.relaxed = relaxed_from_nodes(p, x);
    r.score = mrf::score(p, *r.relaxed);
    r.bound = r.score;
    const auto labels = decode_argmax(x, rng);
    r.labeling = mrf::labeling_from_nodes(p.graph, labels);
    r.certified = integral;
    r.status = integral ? "optimal (integral LP)" : "fractional LP optimum";
    r.seconds = clock.seconds();
    return r;
  }

 private:
  EngineOptions o_;
};

}  // namespace

std::unique_ptr<Engine> make_glpk_mip(const EngineOptions& o) { return std::make_unique<GlpkMip>(o); }
std::unique_ptr<Engine> make_glpk_lp(const EngineOptions& o) { return std::make_unique<GlpkLp>(o); }

}  // namespace afford::inference::detail
