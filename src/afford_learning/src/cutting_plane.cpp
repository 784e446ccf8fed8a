#include "afford_learning/cutting_plane.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ostream>
#include <stdexcept>

#include "afford_learning/parallel.hpp"
#include "afford_learning/working_set_qp.hpp"

namespace afford::learning {
namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void print_line(std::ostream& os, const IterationRecord& r, double slack) {
  char line[200];
  std::snprintf(line, sizeof line,
                "  iter %4d%s planes %3d  primal %.6f  dual %.6f  gap %.2e  xi %.5f  viol %+.5f"
                "  %.1fs\n",
                r.iteration, r.from_cache ? "c" : " ", r.working_set, r.primal, r.dual,
                r.primal - r.dual, slack,
                r.violation, r.seconds);
  os << line << std::flush;
}

}  // namespace

CuttingPlaneResult train_cutting_plane(const StructuredProblem& problem,
                                       const CuttingPlaneOptions& opt) {
  const auto t0 = std::chrono::steady_clock::now();
  const int n = problem.num_examples();
  const int dim = problem.dimension();
  if (n <= 0) throw std::invalid_argument("train_cutting_plane: no training examples");
  if (!(opt.C > 0) || !(opt.epsilon > 0))
    throw std::invalid_argument("train_cutting_plane: C and epsilon must be > 0");

  ParallelFor pool(resolve_jobs(opt.jobs));
  std::vector<SparseVector> truth(n);
  pool.run(n, [&](int i) { truth[i] = problem.psi_truth(i); });
  // The truth part of every plane is the same: (1/n) sum_i Psi(x_i, y_i).
  std::vector<double> truth_mean(dim, 0.0);
  for (const auto& t : truth) add_scaled(truth_mean, t, 1.0 / n);
  truth.clear();
  truth.shrink_to_fit();

  CuttingPlaneResult res;
  res.w.assign(dim, 0.0);
  WorkingSetQP qp(opt.C);
  std::vector<SparseVector> planes;
  std::vector<int> idle;  // iterations since the plane last had alpha > 0
  std::vector<Separation> found(n);
  std::vector<std::vector<Separation>> cache(n);  // oldest first, at most cache_size each
  bool try_cache = false;
  std::vector<double> acc(dim);
  // The QP is solved far below eps so that the outer stopping test is about the cutting planes.
  const double qp_tol = opt.qp_tolerance * opt.epsilon * opt.C;

  for (int it = 1; it <= opt.max_iterations; ++it) {
    const std::vector<double>& w = res.w;
    double wnorm2 = 0.0;
    for (double x : w) wnorm2 += x * x;
    const double xi = qp.size() ? qp.slack() : 0.0;

    // First the cache: each example's cached labeling that is most violated under w.
    double b = 0.0, hinge = 0.0;
    SparseVector a;
    bool from_cache = false;
    if (try_cache) {
      acc = truth_mean;
      for (int i = 0; i < n; ++i) {
        const Separation* best = nullptr;
        double best_value = 0;
        for (const auto& c : cache[i]) {
          const double value = c.loss + dot(w, c.psi);
          if (!best || value > best_value) { best = &c; best_value = value; }
        }
        add_scaled(acc, best->psi, -1.0 / n);
        b += best->loss / n;
      }
      a = sparse_from_dense(acc);
      hinge = b - dot(w, a);
      from_cache = hinge > xi + opt.epsilon;
    }
    if (!from_cache) {
      pool.run(n, [&](int i) { found[i] = problem.separate(i, w); });
      res.oracle_calls += n;
      // a = (1/n) sum_i Psi(x_i, y_i) - Psi(x_i, y_hat_i), b = (1/n) sum_i Delta_i.
      acc = truth_mean;
      b = 0.0;
      for (int i = 0; i < n; ++i) {
        add_scaled(acc, found[i].psi, -1.0 / n);
        b += found[i].loss / n;
        if (opt.cache_size > 0) {
          auto& c = cache[i];
          const bool known = std::any_of(c.begin(), c.end(), [&](const Separation& s) {
            return s.loss == found[i].loss && s.psi.index == found[i].psi.index &&
                   s.psi.value == found[i].psi.value;
          });
          if (!known) {
            if (static_cast<int>(c.size()) == opt.cache_size) c.erase(c.begin());
            c.push_back(std::move(found[i]));
          }
        }
        found[i] = Separation{};  // free the memory early
      }
      a = sparse_from_dense(acc);
      hinge = b - dot(w, a);
    }
    try_cache = opt.cache_size > 0;

    IterationRecord rec;
    rec.iteration = it;
    rec.from_cache = from_cache;
    rec.working_set = qp.size();
    rec.primal = 0.5 * wnorm2 + opt.C * std::max(0.0, hinge);
    rec.dual = qp.size() ? qp.dual_objective() : 0.0;
    rec.violation = hinge - xi;
    rec.seconds = seconds_since(t0);
    res.history.push_back(rec);
    res.iterations = it;
    if (!from_cache) {
      res.primal = rec.primal;
      res.dual = rec.dual;
      res.slack = xi;
    }
    if (opt.progress) print_line(*opt.progress, rec, xi);
    if (!from_cache) {
      if (opt.on_iteration) opt.on_iteration(it, rec.primal, rec.dual);
      if (hinge <= xi + opt.epsilon) {
        res.converged = true;
        break;
      }
    }

    std::vector<double> row(planes.size() + 1);
    for (std::size_t j = 0; j < planes.size(); ++j) row[j] = dot(acc, planes[j]);
    row.back() = squared_norm(a);
    qp.add(b, std::move(row));
    planes.push_back(std::move(a));
    idle.push_back(0);
    qp.solve(qp_tol);

    // Forget planes that stayed inactive for a long time (SVMstruct does the same) so that the
    // working set and the Gram matrix stay small.
    for (int j = qp.size() - 1; j >= 0; --j) {
      idle[j] = qp.alpha()[j] > 0.0 ? 0 : idle[j] + 1;
      if (idle[j] > opt.drop_inactive_after) {
        qp.remove(j);
        planes.erase(planes.begin() + j);
        idle.erase(idle.begin() + j);
      }
    }
    std::fill(res.w.begin(), res.w.end(), 0.0);
    for (std::size_t j = 0; j < planes.size(); ++j)
      if (qp.alpha()[j] > 0.0) add_scaled(res.w, planes[j], qp.alpha()[j]);
  }
  res.seconds = seconds_since(t0);
  if (opt.progress)
    *opt.progress << "  " << (res.converged ? "converged" : "stopped at the iteration cap")
                  << " after " << res.iterations << " iterations, " << res.oracle_calls
                  << " oracle calls, " << res.seconds << " s\n";
  return res;
}

}  // namespace afford::learning
