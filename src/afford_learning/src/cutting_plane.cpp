#include "afford_learning/cutting_plane.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <ostream>
#include <stdexcept>

#include "afford_learning/parallel.hpp"
#include "afford_learning/working_set_qp.hpp"

namespace afford::learning {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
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

double dense_dot(const std::vector<double>& a, const std::vector<double>& b) {
  double s = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) s += a[k] * b[k];
  return s;
}

// A separation (from the oracle, possibly kept in the constraint cache) together with its inner
// products with the working-set planes, dots[j] = Psi . a_j. With them the score of a cached
// labeling, w . Psi = sum_j alpha_j dots[j], and the Gram row of a plane built from separations,
// a_new . a_j = (truth_mean . a_j) - (1/n) sum_i dots_i[j], cost O(planes) instead of
// O(dimension): the learner spent most of its serial time on those 107,020-long products.
struct Entry {
  Separation sep;
  std::vector<double> dots;
};

bool same_separation(const Separation& a, const Separation& b) {
  return a.loss == b.loss && a.psi.index == b.psi.index && a.psi.value == b.psi.value;
}

// The working set's planes, stored feature-major: row f holds a_j[f] for every slot j, so that
// the products of a new separation with all planes, A^T Psi = sum_f Psi_f row_f, run over
// contiguous rows (one per non-zero of Psi) instead of gathering from each 107,020-long plane
// in turn. A dropped plane frees its slot for the next one (no compaction); the store grows by
// a few slots when full.
class PlaneStore {
 public:
  explicit PlaneStore(int dim) : dim_(dim) {}
  int capacity() const { return capacity_; }
  int add(const std::vector<double>& a) {
    if (free_.empty()) grow(capacity_ < 64 ? 64 : capacity_ + 32);
    const int slot = free_.back();
    free_.pop_back();
    for (std::size_t f = 0; f < a.size(); ++f) m_[f * capacity_ + slot] = a[f];
    return slot;
  }
  void release(int slot) { free_.push_back(slot); }
  const double* row(std::size_t f) const { return m_.data() + f * capacity_; }
  // out[u * capacity + s] = Psi_u . (plane in slot s) for the separations entries[which[u]],
  // every slot (free ones give stale numbers). The separations of one oracle round share most
  // of their indices, so the products run feature by feature: each store row is read once for
  // all of them (memory traffic was the cost). Fixed feature slices, reduced in slice order:
  // the sums do not depend on the thread count.
  template <class EntryT>
  std::vector<double> products(const std::vector<EntryT>& entries, const std::vector<int>& which,
                               ParallelFor& pool) const {
    const std::size_t m = which.size(), cap = capacity_;
    std::vector<double> out(m * cap, 0.0);
    if (m == 0 || cap == 0) return out;
    // The separations' entries bucketed by feature (counting sort): (separation, value).
    std::vector<int> start(dim_ + 1, 0);
    for (int u : which)
      for (int f : entries[u].sep.psi.index) ++start[f + 1];
    for (int f = 0; f < dim_; ++f) start[f + 1] += start[f];
    std::vector<int> who(start.back());
    std::vector<double> val(start.back());
    std::vector<int> fill(start.begin(), start.end() - 1);
    for (std::size_t u = 0; u < m; ++u) {
      const auto& psi = entries[which[u]].sep.psi;
      for (std::size_t k = 0; k < psi.index.size(); ++k) {
        const int at = fill[psi.index[k]]++;
        who[at] = static_cast<int>(u);
        val[at] = psi.value[k];
      }
    }
    constexpr int kSlices = 16;
    std::vector<std::vector<double>> part(kSlices);
    pool.run(kSlices, [&](int sl) {
      auto& p = part[sl];
      p.assign(m * cap, 0.0);
      const int lo = static_cast<int>(static_cast<long>(dim_) * sl / kSlices);
      const int hi = static_cast<int>(static_cast<long>(dim_) * (sl + 1) / kSlices);
      for (int f = lo; f < hi; ++f) {
        const double* r = row(f);
        for (int at = start[f]; at < start[f + 1]; ++at) {
          double* o = p.data() + static_cast<std::size_t>(who[at]) * cap;
          const double v = val[at];
          for (std::size_t s = 0; s < cap; ++s) o[s] += v * r[s];
        }
      }
    });
    for (const auto& p : part)
      for (std::size_t x = 0; x < out.size(); ++x) out[x] += p[x];
    return out;
  }

 private:
  void grow(int capacity) {
    std::vector<double> m(static_cast<std::size_t>(dim_) * capacity, 0.0);
    for (std::size_t f = 0; f < static_cast<std::size_t>(dim_); ++f)
      std::copy(row(f), row(f) + capacity_, m.begin() + f * capacity);
    for (int s = capacity - 1; s >= capacity_; --s) free_.push_back(s);  // lowest slot first
    m_ = std::move(m);
    capacity_ = capacity;
  }
  int dim_, capacity_ = 0;
  std::vector<double> m_;
  std::vector<int> free_;
};

// Per working-set plane (in QP order): its slot, its product with the truth mean, and how long
// it stayed inactive.
struct Planes {
  std::vector<int> slot;
  std::vector<double> truth_dot;
  std::vector<int> idle;
};

}  // namespace

CuttingPlaneResult train_cutting_plane(const StructuredProblem& problem,
                                       const CuttingPlaneOptions& opt) {
  const auto t0 = Clock::now();
  const int n = problem.num_examples();
  const int dim = problem.dimension();
  if (n <= 0) throw std::invalid_argument("train_cutting_plane: no training examples");
  if (!(opt.C > 0) || !(opt.epsilon > 0))
    throw std::invalid_argument("train_cutting_plane: C and epsilon must be > 0");

  ParallelFor pool(resolve_jobs(opt.jobs));
  // Dense loops over the dimension run in this many slices on the pool.
  const int slices = dim >= 65536 ? 4 * pool.jobs() : 1;
  const auto sliced = [&](const std::function<void(std::size_t, std::size_t)>& f) {
    pool.run(slices, [&](int s) {
      f(static_cast<std::size_t>(dim) * s / slices, static_cast<std::size_t>(dim) * (s + 1) / slices);
    });
  };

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
  Planes planes;
  PlaneStore store(dim);
  std::vector<std::vector<Entry>> cache(n);  // oldest first, at most cache_size each
  std::vector<Entry> fresh(n);               // this round's oracle answers
  std::vector<const Entry*> chosen(n);
  std::vector<char> known_in_cache(n, 0);       // the separation each example adds to the plane
  // Oracle calls in decreasing order of their last duration, so that the longest videos start
  // first and the threads finish together (results are still stored and summed by index).
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::vector<double> oracle_seconds(n, 0.0), oracle_total(n, 0.0);  // per example, for the time split
  double products_seconds = 0.0;
  bool try_cache = false;
  // The QP is solved far below eps so that the outer stopping test is about the cutting planes.
  const double qp_tol = opt.qp_tolerance * opt.epsilon * opt.C;

  // w . Psi of an entry at the current alpha.
  const auto score = [&](const Entry& e) {
    double s = 0.0;
    for (int j = 0; j < qp.size(); ++j) s += qp.alpha()[j] * e.dots[j];
    return s;
  };
  // w = sum_j alpha_j a_j, summed in working-set order (deterministic), one store row at a time.
  const auto materialize_w = [&] {
    std::vector<std::pair<double, int>> active;  // (alpha_j, slot_j)
    for (int j = 0; j < qp.size(); ++j)
      if (qp.alpha()[j] > 0.0) active.emplace_back(qp.alpha()[j], planes.slot[j]);
    sliced([&](std::size_t lo, std::size_t hi) {
      for (std::size_t f = lo; f < hi; ++f) {
        const double* r = store.row(f);
        double x = 0.0;
        for (const auto& [alpha, slot] : active) x += alpha * r[slot];
        res.w[f] = x;
      }
    });
  };

  for (int it = 1; it <= opt.max_iterations; ++it) {
    const double xi = qp.size() ? qp.slack() : 0.0;
    const int k = qp.size();

    // First the cache: each example's cached labeling that is most violated under w.
    bool from_cache = false;
    const auto scan_start = Clock::now();
    if (try_cache) {
      for (int i = 0; i < n; ++i) {
        const Entry* best = nullptr;
        double best_value = 0;
        for (const auto& c : cache[i]) {
          const double value = c.sep.loss + score(c);
          if (!best || value > best_value) { best = &c; best_value = value; }
        }
        chosen[i] = best;
      }
    } else {
      auto tick = Clock::now();
      materialize_w();
      res.split.w += seconds_since(tick);
      tick = Clock::now();
      pool.run(n, [&](int r) {
        const int i = order[r];
        const auto start = Clock::now();
        fresh[i].sep = problem.separate(i, res.w);
        oracle_seconds[i] = seconds_since(start);
        oracle_total[i] += oracle_seconds[i];
        // A labeling the cache already holds (common late in training) has its products.
        const auto known = std::find_if(cache[i].begin(), cache[i].end(), [&](const Entry& e) {
          return same_separation(e.sep, fresh[i].sep);
        });
        known_in_cache[i] = known != cache[i].end();
        if (known_in_cache[i]) fresh[i].dots = known->dots;
      });
      {
        const auto t = Clock::now();
        std::vector<int> unknown;
        for (int i = 0; i < n; ++i)
          if (!known_in_cache[i]) unknown.push_back(i);
        const auto by_slot = store.products(fresh, unknown, pool);
        for (std::size_t u = 0; u < unknown.size(); ++u) {
          auto& dots = fresh[unknown[u]].dots;
          dots.resize(k);
          for (int j = 0; j < k; ++j) dots[j] = by_slot[u * store.capacity() + planes.slot[j]];
        }
        products_seconds += seconds_since(t);
      }
      res.oracle_calls += n;
      res.split.oracle += seconds_since(tick);
      std::stable_sort(order.begin(), order.end(),
                       [&](int x, int y) { return oracle_seconds[x] > oracle_seconds[y]; });
      for (int i = 0; i < n; ++i) chosen[i] = &fresh[i];
    }
    // The plane a = (1/n) sum_i Psi(x_i, y_i) - Psi(x_i, y_hat_i), b = (1/n) sum_i Delta_i, and
    // its Gram row against the working set from the entries' products.
    double b = 0.0;
    std::vector<double> row(k + 1);
    for (int j = 0; j < k; ++j) row[j] = planes.truth_dot[j];
    for (int i = 0; i < n; ++i) {
      b += chosen[i]->sep.loss / n;
      for (int j = 0; j < k; ++j) row[j] -= chosen[i]->dots[j] / n;
    }
    double wa = 0.0;  // w . a
    for (int j = 0; j < k; ++j) wa += qp.alpha()[j] * row[j];
    double hinge = b - wa;
    if (try_cache) res.split.cache += seconds_since(scan_start);
    if (try_cache) {
      from_cache = hinge > xi + opt.epsilon;
      if (!from_cache) {  // nothing useful in the cache: ask the oracle (next pass of the loop)
        try_cache = false;
        --it;
        continue;
      }
    }

    auto tick = Clock::now();
    std::vector<double> a(truth_mean);
    for (int i = 0; i < n; ++i) add_scaled(a, chosen[i]->sep.psi, -1.0 / n);
    double wnorm2;
    if (from_cache) {
      wnorm2 = 2.0 * (qp.size() ? qp.linear_term() - qp.dual_objective() : 0.0);
    } else {
      // The stopping test uses products with the w the oracle saw, not the Gram shortcut.
      hinge = b - dense_dot(res.w, a);
      wnorm2 = dense_dot(res.w, res.w);
    }
    try_cache = opt.cache_size > 0;

    IterationRecord rec;
    rec.iteration = it;
    rec.from_cache = from_cache;
    rec.working_set = k;
    rec.primal = 0.5 * wnorm2 + opt.C * std::max(0.0, hinge);
    rec.dual = k ? qp.dual_objective() : 0.0;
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
      // New oracle answers join the cache (their products with the old planes are known).
      if (opt.cache_size > 0)
        for (int i = 0; i < n; ++i) {
          auto& c = cache[i];
          const bool known = std::any_of(c.begin(), c.end(), [&](const Entry& e) {
            return same_separation(e.sep, fresh[i].sep);
          });
          if (!known) {
            if (static_cast<int>(c.size()) == opt.cache_size) c.erase(c.begin());
            c.push_back(std::move(fresh[i]));
          }
        }
      for (auto& f : fresh) f = Entry{};  // free the memory early
    }

    row.back() = dense_dot(a, a);
    qp.add(b, std::move(row));
    planes.truth_dot.push_back(dense_dot(truth_mean, a));
    planes.idle.push_back(0);
    // Every cached separation learns its product with the new plane.
    pool.run(n, [&](int i) {
      for (auto& e : cache[i]) e.dots.push_back(dot(a, e.sep.psi));
    });
    planes.slot.push_back(store.add(a));
    res.split.plane += seconds_since(tick);
    tick = Clock::now();
    qp.solve(qp_tol);
    res.split.qp += seconds_since(tick);

    // Forget planes that stayed inactive for a long time (SVMstruct does the same) so that the
    // working set and the Gram matrix stay small.
    for (int j = qp.size() - 1; j >= 0; --j) {
      planes.idle[j] = qp.alpha()[j] > 0.0 ? 0 : planes.idle[j] + 1;
      if (planes.idle[j] > opt.drop_inactive_after) {
        qp.remove(j);
        store.release(planes.slot[j]);
        planes.slot.erase(planes.slot.begin() + j);
        planes.truth_dot.erase(planes.truth_dot.begin() + j);
        planes.idle.erase(planes.idle.begin() + j);
        for (auto& c : cache)
          for (auto& e : c) e.dots.erase(e.dots.begin() + j);
      }
    }
  }
  if (!res.converged) materialize_w();  // the last QP's w (converged: the one the oracle saw)
  res.seconds = seconds_since(t0);
  if (opt.progress)
    *opt.progress << "  " << (res.converged ? "converged" : "stopped at the iteration cap")
                  << " after " << res.iterations << " iterations, " << res.oracle_calls
                  << " oracle calls, " << res.seconds << " s\n";
  if (opt.progress) {
    const double calls = std::accumulate(oracle_total.begin(), oracle_total.end(), 0.0);
    char line[300];
    std::snprintf(line, sizeof line,
                  "  time split (s): oracle rounds %.1f (separate %.1f thread-s; products %.1f), cache "
                  "scans %.1f, new planes %.1f, QP %.1f, forming w %.1f\n",
                  res.split.oracle, calls, products_seconds, res.split.cache, res.split.plane, res.split.qp,
                  res.split.w);
    *opt.progress << line;
  }
  return res;
}

}  // namespace afford::learning
