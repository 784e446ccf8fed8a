#include "afford_learning/ssvm/cutting_plane.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <ostream>
#include <stdexcept>

#include "afford_learning/ssvm/parallel.hpp"
#include "afford_learning/ssvm/working_set_qp.hpp"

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

// A candidate plane a . w >= b - xi from the chosen separations: b, its Gram row against the
// working set (last entry left for a . a) and its hinge b - w . a at the current alpha.
struct Candidate {
  double b = 0.0;
  std::vector<double> row;
  double hinge = 0.0;
};

// One training run: the state the iterations share, and the steps of an iteration in the order
// run() calls them.
class Trainer {
 public:
  Trainer(const StructuredProblem& problem, const CuttingPlaneOptions& opt)
      : problem_(problem), opt_(opt), n_(problem.num_examples()), dim_(problem.dimension()),
        pool_(resolve_jobs(opt.jobs)), qp_(opt.C), store_(dim_), cache_(n_), fresh_(n_), chosen_(n_),
        known_in_cache_(n_, 0), order_(n_), oracle_seconds_(n_, 0.0), oracle_total_(n_, 0.0),
        // The QP is solved far below eps so that the outer stopping test is about the cutting planes.
        qp_tol_(opt.qp_tolerance * opt.epsilon * opt.C) {
    // Dense loops over the dimension run in this many slices on the pool.
    slices_ = dim_ >= 65536 ? 4 * pool_.jobs() : 1;
    // Oracle calls in decreasing order of their last duration, so that the longest videos start
    // first and the threads finish together (results are still stored and summed by index).
    std::iota(order_.begin(), order_.end(), 0);
    res_.w.assign(dim_, 0.0);
  }

  CuttingPlaneResult run() {
    truth_mean();
    bool try_cache = false;
    for (int it = 1; it <= opt_.max_iterations; ++it) {
      const double xi = qp_.size() ? qp_.slack() : 0.0;
      const int k = qp_.size();

      // First the cache: each example's cached labeling that is most violated under w.
      const auto scan_start = Clock::now();
      if (try_cache)
        scan_cache();
      else
        oracle_round(k);
      auto c = candidate(k);
      if (try_cache) res_.split.cache += seconds_since(scan_start);
      const bool from_cache = try_cache;
      if (try_cache && !(c.hinge > xi + opt_.epsilon)) {
        // Nothing useful in the cache: ask the oracle (next pass of the loop).
        try_cache = false;
        --it;
        continue;
      }

      auto tick = Clock::now();
      std::vector<double> a(truth_mean_);
      for (int i = 0; i < n_; ++i) add_scaled(a, chosen_[i]->sep.psi, -1.0 / n_);
      double wnorm2;
      if (from_cache) {
        wnorm2 = 2.0 * (qp_.size() ? qp_.linear_term() - qp_.dual_objective() : 0.0);
      } else {
        // The stopping test uses products with the w the oracle saw, not the Gram shortcut.
        c.hinge = c.b - dense_dot(res_.w, a);
        wnorm2 = dense_dot(res_.w, res_.w);
      }
      try_cache = opt_.cache_size > 0;

      record(it, from_cache, k, wnorm2, c.hinge, xi);
      if (!from_cache) {
        if (opt_.on_iteration) opt_.on_iteration(it, res_.history.back().primal, res_.history.back().dual);
        if (c.hinge <= xi + opt_.epsilon) {
          res_.converged = true;
          break;
        }
        remember_separations();
      }
      add_plane(std::move(c), std::move(a), tick);
      drop_inactive();
    }
    if (!res_.converged) materialize_w();  // the last QP's w (converged: the one the oracle saw)
    res_.seconds = seconds_since(t0_);
    if (opt_.progress) print_summary(*opt_.progress);
    return std::move(res_);
  }

 private:
  // The truth part of every plane is the same: (1/n) sum_i Psi(x_i, y_i).
  void truth_mean() {
    std::vector<SparseVector> truth(n_);
    pool_.run(n_, [&](int i) { truth[i] = problem_.psi_truth(i); });
    truth_mean_.assign(dim_, 0.0);
    for (const auto& t : truth) add_scaled(truth_mean_, t, 1.0 / n_);
  }

  void sliced(const std::function<void(std::size_t, std::size_t)>& f) {
    pool_.run(slices_, [&](int s) {
      f(static_cast<std::size_t>(dim_) * s / slices_, static_cast<std::size_t>(dim_) * (s + 1) / slices_);
    });
  }

  // w . Psi of an entry at the current alpha.
  double score(const Entry& e) const {
    double s = 0.0;
    for (int j = 0; j < qp_.size(); ++j) s += qp_.alpha()[j] * e.dots[j];
    return s;
  }

  // w = sum_j alpha_j a_j, summed in working-set order (deterministic), one store row at a time.
  void materialize_w() {
    std::vector<std::pair<double, int>> active;  // (alpha_j, slot_j)
    for (int j = 0; j < qp_.size(); ++j)
      if (qp_.alpha()[j] > 0.0) active.emplace_back(qp_.alpha()[j], planes_.slot[j]);
    sliced([&](std::size_t lo, std::size_t hi) {
      for (std::size_t f = lo; f < hi; ++f) {
        const double* r = store_.row(f);
        double x = 0.0;
        for (const auto& [alpha, slot] : active) x += alpha * r[slot];
        res_.w[f] = x;
      }
    });
  }

  // Each example's cached labeling that is most violated under w.
  void scan_cache() {
    for (int i = 0; i < n_; ++i) {
      const Entry* best = nullptr;
      double best_value = 0;
      for (const auto& c : cache_[i]) {
        const double value = c.sep.loss + score(c);
        if (!best || value > best_value) { best = &c; best_value = value; }
      }
      chosen_[i] = best;
    }
  }

  // The oracle's separations at w for every example, with their products with the k planes.
  void oracle_round(int k) {
    auto tick = Clock::now();
    materialize_w();
    res_.split.w += seconds_since(tick);
    tick = Clock::now();
    pool_.run(n_, [&](int r) {
      const int i = order_[r];
      const auto start = Clock::now();
      fresh_[i].sep = problem_.separate(i, res_.w);
      oracle_seconds_[i] = seconds_since(start);
      oracle_total_[i] += oracle_seconds_[i];
      // A labeling the cache already holds (common late in training) has its products.
      const auto known = std::find_if(cache_[i].begin(), cache_[i].end(), [&](const Entry& e) {
        return same_separation(e.sep, fresh_[i].sep);
      });
      known_in_cache_[i] = known != cache_[i].end();
      if (known_in_cache_[i]) fresh_[i].dots = known->dots;
    });
    {
      const auto t = Clock::now();
      std::vector<int> unknown;
      for (int i = 0; i < n_; ++i)
        if (!known_in_cache_[i]) unknown.push_back(i);
      const auto by_slot = store_.products(fresh_, unknown, pool_);
      for (std::size_t u = 0; u < unknown.size(); ++u) {
        auto& dots = fresh_[unknown[u]].dots;
        dots.resize(k);
        for (int j = 0; j < k; ++j) dots[j] = by_slot[u * store_.capacity() + planes_.slot[j]];
      }
      products_seconds_ += seconds_since(t);
    }
    res_.oracle_calls += n_;
    res_.split.oracle += seconds_since(tick);
    std::stable_sort(order_.begin(), order_.end(),
                     [&](int x, int y) { return oracle_seconds_[x] > oracle_seconds_[y]; });
    for (int i = 0; i < n_; ++i) chosen_[i] = &fresh_[i];
  }

  // The plane a = (1/n) sum_i Psi(x_i, y_i) - Psi(x_i, y_hat_i), b = (1/n) sum_i Delta_i, and
  // its Gram row against the working set from the entries' products.
  Candidate candidate(int k) const {
    Candidate c;
    c.row.resize(k + 1);
    for (int j = 0; j < k; ++j) c.row[j] = planes_.truth_dot[j];
    for (int i = 0; i < n_; ++i) {
      c.b += chosen_[i]->sep.loss / n_;
      for (int j = 0; j < k; ++j) c.row[j] -= chosen_[i]->dots[j] / n_;
    }
    double wa = 0.0;  // w . a
    for (int j = 0; j < k; ++j) wa += qp_.alpha()[j] * c.row[j];
    c.hinge = c.b - wa;
    return c;
  }

  void record(int it, bool from_cache, int k, double wnorm2, double hinge, double xi) {
    IterationRecord rec;
    rec.iteration = it;
    rec.from_cache = from_cache;
    rec.working_set = k;
    rec.primal = 0.5 * wnorm2 + opt_.C * std::max(0.0, hinge);
    rec.dual = k ? qp_.dual_objective() : 0.0;
    rec.violation = hinge - xi;
    rec.seconds = seconds_since(t0_);
    res_.history.push_back(rec);
    res_.iterations = it;
    if (!from_cache) {
      res_.primal = rec.primal;
      res_.dual = rec.dual;
      res_.slack = xi;
    }
    if (opt_.progress) print_line(*opt_.progress, rec, xi);
  }

  // New oracle answers join the cache (their products with the old planes are known).
  void remember_separations() {
    if (opt_.cache_size > 0)
      for (int i = 0; i < n_; ++i) {
        auto& c = cache_[i];
        const bool known = std::any_of(c.begin(), c.end(), [&](const Entry& e) {
          return same_separation(e.sep, fresh_[i].sep);
        });
        if (!known) {
          if (static_cast<int>(c.size()) == opt_.cache_size) c.erase(c.begin());
          c.push_back(std::move(fresh_[i]));
        }
      }
    for (auto& f : fresh_) f = Entry{};  // free the memory early
  }

  // The plane joins the working set (QP, truth products, the cached separations' products, the
  // store) and the QP is solved again.
  void add_plane(Candidate c, std::vector<double> a, Clock::time_point tick) {
    c.row.back() = dense_dot(a, a);
    qp_.add(c.b, std::move(c.row));
    planes_.truth_dot.push_back(dense_dot(truth_mean_, a));
    planes_.idle.push_back(0);
    // Every cached separation learns its product with the new plane.
    pool_.run(n_, [&](int i) {
      for (auto& e : cache_[i]) e.dots.push_back(dot(a, e.sep.psi));
    });
    planes_.slot.push_back(store_.add(a));
    res_.split.plane += seconds_since(tick);
    tick = Clock::now();
    qp_.solve(qp_tol_);
    res_.split.qp += seconds_since(tick);
  }

  // Forget planes that stayed inactive for a long time (SVMstruct does the same) so that the
  // working set and the Gram matrix stay small.
  void drop_inactive() {
    for (int j = qp_.size() - 1; j >= 0; --j) {
      planes_.idle[j] = qp_.alpha()[j] > 0.0 ? 0 : planes_.idle[j] + 1;
      if (planes_.idle[j] > opt_.drop_inactive_after) {
        qp_.remove(j);
        store_.release(planes_.slot[j]);
        planes_.slot.erase(planes_.slot.begin() + j);
        planes_.truth_dot.erase(planes_.truth_dot.begin() + j);
        planes_.idle.erase(planes_.idle.begin() + j);
        for (auto& c : cache_)
          for (auto& e : c) e.dots.erase(e.dots.begin() + j);
      }
    }
  }

  void print_summary(std::ostream& os) const {
    os << "  " << (res_.converged ? "converged" : "stopped at the iteration cap") << " after "
       << res_.iterations << " iterations, " << res_.oracle_calls << " oracle calls, " << res_.seconds
       << " s\n";
    const double calls = std::accumulate(oracle_total_.begin(), oracle_total_.end(), 0.0);
    char line[300];
    std::snprintf(line, sizeof line,
                  "  time split (s): oracle rounds %.1f (separate %.1f thread-s; products %.1f), cache "
                  "scans %.1f, new planes %.1f, QP %.1f, forming w %.1f\n",
                  res_.split.oracle, calls, products_seconds_, res_.split.cache, res_.split.plane,
                  res_.split.qp, res_.split.w);
    os << line;
  }

  const StructuredProblem& problem_;
  const CuttingPlaneOptions& opt_;
  const Clock::time_point t0_ = Clock::now();
  const int n_, dim_;
  ParallelFor pool_;
  int slices_ = 1;
  std::vector<double> truth_mean_;
  CuttingPlaneResult res_;
  WorkingSetQP qp_;
  Planes planes_;
  PlaneStore store_;
  std::vector<std::vector<Entry>> cache_;  // oldest first, at most cache_size each
  std::vector<Entry> fresh_;               // this round's oracle answers
  std::vector<const Entry*> chosen_;       // the separation each example adds to the plane
  std::vector<char> known_in_cache_;
  std::vector<int> order_;
  std::vector<double> oracle_seconds_, oracle_total_;  // per example, for the time split
  double products_seconds_ = 0.0;
  double qp_tol_;
};

}  // namespace

CuttingPlaneResult train_cutting_plane(const StructuredProblem& problem,
                                       const CuttingPlaneOptions& opt) {
  if (problem.num_examples() <= 0) throw std::invalid_argument("train_cutting_plane: no training examples");
  if (!(opt.C > 0) || !(opt.epsilon > 0))
    throw std::invalid_argument("train_cutting_plane: C and epsilon must be > 0");
  return Trainer(problem, opt).run();
}

}  // namespace afford::learning
