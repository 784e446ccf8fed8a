#include "afford_learning/ssvm/block_coordinate_fw.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numeric>
#include <ostream>
#include <random>
#include <stdexcept>

#include "afford_learning/ssvm/parallel.hpp"

namespace afford::learning {
namespace {

using Clock = std::chrono::steady_clock;

double dense_dot(const std::vector<double>& a, const std::vector<double>& b) {
  double s = 0;
  for (std::size_t k = 0; k < a.size(); ++k) s += a[k] * b[k];
  return s;
}

// psi_truth - psi_hat, as a sparse vector.
SparseVector difference(const SparseVector& truth, const SparseVector& hat) {
  std::vector<int> index(truth.index);
  std::vector<double> value(truth.value);
  index.insert(index.end(), hat.index.begin(), hat.index.end());
  for (double v : hat.value) value.push_back(-v);
  return canonical(std::move(index), std::move(value));
}

// The dual of the n-slack problem in Lacoste-Julien et al.'s scale (lambda = 1/C): each example's
// block w_i, l_i with w = sum_i w_i and l = sum_i l_i.
class Dual {
 public:
  Dual(int n, int dim, double lambda) : n_(n), lambda_(lambda), w_(dim, 0.0), wi_(n, std::vector<double>(dim, 0.0)),
                                        li_(n, 0.0), gap_(n, 0.0) {}

  const std::vector<double>& w() const { return w_; }
  // The weighted average of the iterates at the end of each pass (as Lacoste-Julien et al.'s
  // BCFW-wavg, pass k weighing k): its primal is usually far closer to the optimum than w's.
  const std::vector<double>& average() const { return average_; }
  double value() const { return -0.5 * lambda_ * dense_dot(w_, w_) + l_; }
  double estimated_gap() const { return std::accumulate(gap_.begin(), gap_.end(), 0.0); }

  // One block step towards the corner of example i (delta_psi = psi_truth - psi_hat, loss its
  // Delta): the closed-form line search of the paper's Algorithm 3 at the current w.
  // Returns the block's gap towards that corner (the Frank-Wolfe gap when the corner is the
  // oracle's at the current w; a lower bound on it for any other corner).
  double step(int i, const SparseVector& delta_psi, double loss) {
    const double scale = 1.0 / (lambda_ * n_);   // w_s = scale * delta_psi
    const double ls = loss / n_;
    std::vector<double>& wi = wi_[i];
    const double gap = block_gap(i, delta_psi, loss);
    const double wi_ws = scale * dot(wi, delta_psi);
    const double dist2 = dense_dot(wi, wi) - 2 * wi_ws + scale * scale * squared_norm(delta_psi);
    gap_[i] = std::max(gap, 0.0);
    double gamma = dist2 > 0 ? gap / (lambda_ * dist2) : (gap > 0 ? 1.0 : 0.0);
    gamma = std::clamp(gamma, 0.0, 1.0);
    if (gamma == 0.0) return gap;
    for (std::size_t k = 0; k < wi.size(); ++k) {
      const double before = wi[k];
      wi[k] = (1 - gamma) * before;
      w_[k] += wi[k] - before;
    }
    for (std::size_t k = 0; k < delta_psi.size(); ++k) {
      const double add = gamma * scale * delta_psi.value[k];
      wi[delta_psi.index[k]] += add;
      w_[delta_psi.index[k]] += add;
    }
    const double li = (1 - gamma) * li_[i] + gamma * ls;
    l_ += li - li_[i];
    li_[i] = li;
    return gap;
  }

  // lambda (w_i - w_s) . w - l_i + l_s for the corner (delta_psi, loss) of block i; `wi_w` is
  // w_i . w when the caller has it (several corners of one block), else it is computed.
  double block_gap(int i, const SparseVector& delta_psi, double loss, double wi_w = std::nan("")) const {
    const double scale = 1.0 / (lambda_ * n_);
    if (std::isnan(wi_w)) wi_w = dense_dot(wi_[i], w_);
    return lambda_ * (wi_w - scale * dot(w_, delta_psi)) - li_[i] + loss / n_;
  }
  double block_dot_w(int i) const { return dense_dot(wi_[i], w_); }

  // Folds the current iterate into the average, weighted by the number of passes so far
  // (BCFW-wavg weighs steps; any convex combination of feasible iterates is a primal point, and
  // once per pass costs one O(dim) update instead of one per step).
  void average_in() {
    ++averaged_;
    const double rho = 2.0 / (averaged_ + 1);
    for (std::size_t k = 0; k < w_.size(); ++k) average_[k] = (1 - rho) * average_[k] + rho * w_[k];
  }

  // w and l summed anew from the blocks: the steps' running sums drift by rounding.
  void resum() {
    std::fill(w_.begin(), w_.end(), 0.0);
    for (const auto& wi : wi_)
      for (std::size_t k = 0; k < wi.size(); ++k) w_[k] += wi[k];
    l_ = std::accumulate(li_.begin(), li_.end(), 0.0);
  }

 private:
  int n_;
  double lambda_;
  std::vector<double> w_;
  std::vector<std::vector<double>> wi_;
  std::vector<double> li_, gap_;
  double l_ = 0;
  std::vector<double> average_ = std::vector<double>(w_.size(), 0.0);
  long averaged_ = 0;
};

// Each block's last corners (Shah et al. 2015; Osokin et al., "Minding the gaps for block
// Frank-Wolfe optimization of structured SVMs", ICML 2016): a visit steps towards the best cached
// corner instead of calling the oracle while that corner's gap is at least `fraction` of the gap
// the block's last oracle call found, since an oracle call (loss-augmented MAP over a video)
// costs far more than scoring a few sparse vectors.
class CornerCache {
 public:
  CornerCache(int n, int size, double fraction) : size_(size), fraction_(fraction), corners_(n), oracle_gap_(n, 0.0) {}

  void add(int i, SparseVector delta_psi, double loss) {
    if (size_ == 0) return;
    auto& c = corners_[i];
    for (const auto& e : c)
      if (e.loss == loss && e.delta_psi.index == delta_psi.index && e.delta_psi.value == delta_psi.value) return;
    if (static_cast<int>(c.size()) == size_) c.erase(c.begin());
    c.push_back({std::move(delta_psi), loss});
  }
  void oracle_gap(int i, double gap) { oracle_gap_[i] = gap; }
  // Steps block i towards its best cached corner when that is good enough; false otherwise.
  bool try_step(int i, Dual& dual) const {
    const Corner* best = nullptr;
    double best_gap = 0;
    if (corners_[i].empty()) return false;
    const double wi_w = dual.block_dot_w(i);
    for (const auto& e : corners_[i]) {
      const double g = dual.block_gap(i, e.delta_psi, e.loss, wi_w);
      if (g > best_gap) best_gap = g, best = &e;
    }
    if (!best || best_gap < fraction_ * oracle_gap_[i]) return false;
    dual.step(i, best->delta_psi, best->loss);
    return true;
  }

 private:
  struct Corner {
    SparseVector delta_psi;
    double loss;
  };
  int size_;
  double fraction_;
  std::vector<std::vector<Corner>> corners_;
  std::vector<double> oracle_gap_;
};

}  // namespace

BcfwResult train_bcfw(const StructuredProblem& problem, const BcfwOptions& options) {
  const int n = problem.num_examples(), dim = problem.dimension();
  if (n <= 0) throw std::invalid_argument("train_bcfw: the problem has no examples");
  if (dim <= 0) throw std::invalid_argument("train_bcfw: the problem's dimension must be positive");
  if (!(options.C > 0)) throw std::invalid_argument("train_bcfw: C must be positive");
  if (!(options.epsilon > 0)) throw std::invalid_argument("train_bcfw: epsilon must be positive");
  if (options.batch < 1) throw std::invalid_argument("train_bcfw: batch must be at least 1");
  if (options.max_passes < 1) throw std::invalid_argument("train_bcfw: max_passes must be at least 1");
  if (options.cache_size < 0) throw std::invalid_argument("train_bcfw: cache_size must not be negative");

  const auto start = Clock::now();
  const double C = options.C, lambda = 1.0 / C, target = options.epsilon;  // target in BCFW scale
  std::vector<SparseVector> truth(n);
  for (int i = 0; i < n; ++i) truth[i] = problem.psi_truth(i);
  Dual dual(n, dim, lambda);
  ParallelFor pool(resolve_jobs(options.jobs));
  std::mt19937 rng(options.seed);
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::vector<Separation> found(n);
  CornerCache cache(n, options.cache_size, options.cache_fraction);
  BcfwResult result;
  // A step's starting estimate: every block's gap is unknown until its first oracle call, so the
  // first passes never look converged.
  bool estimate_known = false;
  int since_exact = 0;
  double best_primal = std::numeric_limits<double>::infinity();
  std::vector<double> best_w;

  for (int pass = 1; pass <= options.max_passes; ++pass) {
    std::shuffle(order.begin(), order.end(), rng);
    BcfwPass record;
    record.pass = pass;
    const bool exact = estimate_known && (dual.estimated_gap() <= target || since_exact + 1 >= options.exact_gap_every);
    if (exact) {
      // Every oracle at the last iterate w and at the weighted average of the iterates: their
      // exact primals, upper bounds on the optimum (the average's is usually the lower one; the
      // last iterate's wins on easy problems), against the dual of the current blocks, a lower
      // bound. The best primal so far minus that dual is the certificate the run stops on. The
      // corners found at w are the Frank-Wolfe vertices of this pass's steps.
      dual.resum();
      std::vector<Separation> at_average(n);
      for (const std::vector<double>* point : {&dual.average(), &dual.w()}) {
        const std::vector<double>& w = *point;
        auto& sep = point == &dual.w() ? found : at_average;
        pool.run(n, [&](int i) { sep[i] = problem.separate(i, w); });
        result.oracle_calls += n;
        double hinge = 0;
        for (int i = 0; i < n; ++i) hinge += sep[i].loss - (dot(w, truth[i]) - dot(w, sep[i].psi));
        const double primal = 0.5 * dense_dot(w, w) + C * std::max(0.0, hinge / n);
        if (primal < best_primal) {
          best_primal = primal;
          best_w = w;
        }
      }
      record.exact = true;
      record.primal = best_primal;
      record.dual = C * dual.value();
      record.gap = record.primal - record.dual;
      result.primal = record.primal;
      result.dual = record.dual;
      since_exact = 0;
      if (options.on_exact_gap) options.on_exact_gap(pass, record.primal, record.dual);
      if (record.gap <= C * target) {
        result.converged = true;
        result.w = best_w;
        result.passes = pass;
        record.estimated_gap = C * dual.estimated_gap();
        record.oracle_calls = result.oracle_calls;
        record.seconds = std::chrono::duration<double>(Clock::now() - start).count();
        result.history.push_back(record);
        if (options.progress)
          *options.progress << "bcfw pass " << pass << ": exact gap " << record.gap << " <= " << C * target
                            << ", primal " << record.primal << ", converged after " << result.oracle_calls
                            << " oracle calls, " << record.seconds << " s\n";
        break;
      }
      for (int i : order) {
        SparseVector d = difference(truth[i], found[i].psi);
        cache.oracle_gap(i, dual.step(i, d, found[i].loss));
        cache.add(i, std::move(d), found[i].loss);
      }
    } else {
      ++since_exact;
      std::vector<int> pending;  // blocks waiting for their oracle call, at most `batch`
      const auto call_oracles = [&] {
        const std::vector<double>& w = dual.w();
        pool.run(static_cast<int>(pending.size()), [&](int k) { found[k] = problem.separate(pending[k], w); });
        result.oracle_calls += static_cast<long>(pending.size());
        for (std::size_t k = 0; k < pending.size(); ++k) {
          const int i = pending[k];
          SparseVector d = difference(truth[i], found[k].psi);
          cache.oracle_gap(i, dual.step(i, d, found[k].loss));
          cache.add(i, std::move(d), found[k].loss);
        }
        pending.clear();
      };
      for (int i : order) {
        if (cache.try_step(i, dual)) {
          ++result.cached_steps;
          continue;
        }
        pending.push_back(i);
        if (static_cast<int>(pending.size()) == options.batch) call_oracles();
      }
      if (!pending.empty()) call_oracles();
    }
    estimate_known = true;
    dual.average_in();
    record.estimated_gap = C * dual.estimated_gap();
    record.oracle_calls = result.oracle_calls;
    record.seconds = std::chrono::duration<double>(Clock::now() - start).count();
    result.history.push_back(record);
    result.passes = pass;
    if (options.progress) {
      *options.progress << "bcfw pass " << pass << ": estimated gap " << record.estimated_gap;
      if (record.exact) *options.progress << ", exact gap " << record.gap << ", primal " << record.primal;
      *options.progress << ", " << result.oracle_calls << " oracle calls, " << result.cached_steps << " cached steps, "
                        << record.seconds << " s\n";
    }
  }
  if (!result.converged) {
    dual.resum();
    result.w = best_w.empty() ? dual.average() : best_w;
    if (options.progress) *options.progress << "bcfw: not converged after " << result.passes << " passes\n";
  }
  result.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return result;
}

}  // namespace afford::learning
