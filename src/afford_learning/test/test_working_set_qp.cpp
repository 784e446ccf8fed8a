// The working-set dual QP against solutions worked out by hand.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <numeric>
#include <random>
#include <stdexcept>

#include "afford_learning/ssvm/parallel.hpp"
#include "afford_learning/ssvm/working_set_qp.hpp"

using namespace afford::learning;

// One plane: max alpha b - alpha^2 |a|^2 / 2 on [0, C]: alpha = min(C, b / |a|^2).
TEST(WorkingSetQP, OnePlaneInteriorAndClipped) {
  WorkingSetQP loose(1.0);
  loose.add(1.0, {4.0});
  loose.solve(1e-14);
  EXPECT_NEAR(loose.alpha()[0], 0.25, 1e-12);
  EXPECT_NEAR(loose.dual_objective(), 0.125, 1e-12);
  EXPECT_NEAR(loose.slack(), 0.0, 1e-12);  // b - w.a = 1 - 0.25*4

  WorkingSetQP tight(0.1);
  tight.add(1.0, {4.0});
  tight.solve(1e-14);
  EXPECT_NEAR(tight.alpha()[0], 0.1, 1e-12);
  EXPECT_NEAR(tight.dual_objective(), 0.1 - 0.5 * 0.01 * 4.0, 1e-12);
  EXPECT_NEAR(tight.slack(), 1.0 - 0.4, 1e-12);
}

// Two orthogonal unit planes with b = 1 each and C = 1: the unconstrained optimum (1, 1) breaks
// sum <= C, so the optimum is (0.5, 0.5) with dual 1 - 1/4 = 0.75.
TEST(WorkingSetQP, SimplexConstraintBinds) {
  WorkingSetQP qp(1.0);
  qp.add(1.0, {1.0});
  qp.add(1.0, {0.0, 1.0});
  qp.solve(1e-14);
  EXPECT_NEAR(qp.alpha()[0], 0.5, 1e-9);
  EXPECT_NEAR(qp.alpha()[1], 0.5, 1e-9);
  EXPECT_NEAR(qp.dual_objective(), 0.75, 1e-9);
}

// A dominated plane (same direction, smaller offset) gets no weight and can be removed.
TEST(WorkingSetQP, DominatedPlaneInactiveAndRemovable) {
  WorkingSetQP qp(10.0);
  qp.add(1.0, {1.0});
  qp.add(0.2, {1.0, 1.0});
  qp.solve(1e-14);
  EXPECT_NEAR(qp.alpha()[0], 1.0, 1e-9);
  EXPECT_EQ(qp.alpha()[1], 0.0);
  qp.remove(1);
  EXPECT_EQ(qp.size(), 1);
  EXPECT_NEAR(qp.dual_objective(), 0.5, 1e-9);
  EXPECT_THROW(qp.remove(0), std::logic_error);
}

namespace {

// Euclidean projection onto {alpha >= 0, sum alpha <= C} (sort-based simplex projection).
std::vector<double> project(std::vector<double> v, double C) {
  std::vector<double> pos(v.size());
  for (std::size_t j = 0; j < v.size(); ++j) pos[j] = std::max(0.0, v[j]);
  if (std::accumulate(pos.begin(), pos.end(), 0.0) <= C) return pos;
  std::vector<double> u(v);
  std::sort(u.rbegin(), u.rend());
  double cum = 0.0, theta = 0.0;
  for (std::size_t j = 0; j < u.size(); ++j) {
    cum += u[j];
    const double t = (cum - C) / static_cast<double>(j + 1);
    if (u[j] - t > 0) theta = t;
  }
  for (auto& x : v) x = std::max(0.0, x - theta);
  return v;
}

// The same dual solved independently: projected gradient ascent, step 1/L, many iterations.
double reference_dual(const std::vector<std::vector<double>>& G, const std::vector<double>& b,
                      double C) {
  const std::size_t k = b.size();
  double L = 0.0;
  for (const auto& row : G) {
    double s = 0.0;
    for (double x : row) s += std::abs(x);
    L = std::max(L, s);
  }
  std::vector<double> alpha(k, 0.0), grad(k);
  for (int step = 0; step < 200000; ++step) {
    for (std::size_t j = 0; j < k; ++j) {
      grad[j] = b[j];
      for (std::size_t l = 0; l < k; ++l) grad[j] -= G[j][l] * alpha[l];
    }
    for (std::size_t j = 0; j < k; ++j) alpha[j] += grad[j] / L;
    alpha = project(alpha, C);
  }
  double d = 0.0;
  for (std::size_t j = 0; j < k; ++j) {
    d += alpha[j] * b[j];
    for (std::size_t l = 0; l < k; ++l) d -= 0.5 * alpha[j] * G[j][l] * alpha[l];
  }
  return d;
}

}  // namespace

// Random working sets (planes of random vectors, some with b < 0): the warm-started SMO, fed one
// plane at a time as the learner does, with a removal of an inactive plane in between, reaches
// the optimum found by an independent solver, and the primal at its w is never below its dual.
TEST(WorkingSetQP, MatchesIndependentSolverOnRandomProblems) {
  std::mt19937 rng(5);
  std::normal_distribution<double> gauss;
  for (int trial = 0; trial < 20; ++trial) {
    const int k = 2 + trial % 7, d = 1 + trial % 4;
    const double C = trial % 3 == 0 ? 10.0 : 0.1 * (1 + trial % 5);
    std::vector<std::vector<double>> a(k, std::vector<double>(d));
    std::vector<double> b(k);
    for (int j = 0; j < k; ++j) {
      for (auto& x : a[j]) x = gauss(rng);
      b[j] = gauss(rng) + 0.5;
    }
    WorkingSetQP qp(C);
    std::vector<int> alive;  // which original plane each working-set slot holds
    for (int j = 0; j < k; ++j) {
      std::vector<double> row;
      for (int l : alive) row.push_back(std::inner_product(a[j].begin(), a[j].end(), a[l].begin(), 0.0));
      row.push_back(std::inner_product(a[j].begin(), a[j].end(), a[j].begin(), 0.0));
      qp.add(b[j], row);
      alive.push_back(j);
      qp.solve(1e-13);
      for (int s = qp.size() - 1; s >= 0 && j == k / 2; --s)
        if (qp.alpha()[s] == 0.0) {  // drop the inactive ones once, midway
          qp.remove(s);
          alive.erase(alive.begin() + s);
        }
    }
    qp.solve(1e-13);
    std::vector<std::vector<double>> G;
    std::vector<double> bb;
    for (int j : alive) {
      bb.push_back(b[j]);
      G.emplace_back();
      for (int l : alive)
        G.back().push_back(std::inner_product(a[j].begin(), a[j].end(), a[l].begin(), 0.0));
    }
    EXPECT_NEAR(qp.dual_objective(), reference_dual(G, bb, C), 1e-7) << "trial " << trial;
    double mass = 0.0;
    for (double x : qp.alpha()) {
      EXPECT_GE(x, 0.0);
      mass += x;
    }
    EXPECT_LE(mass, C * (1 + 1e-12));
    // Primal at w = sum alpha_j a_j: 1/2|w|^2 + C xi with xi the largest violation of any plane.
    std::vector<double> w(d, 0.0);
    for (std::size_t s = 0; s < alive.size(); ++s)
      for (int f = 0; f < d; ++f) w[f] += qp.alpha()[s] * a[alive[s]][f];
    double xi = 0.0;
    for (int j : alive)
      xi = std::max(xi, b[j] - std::inner_product(w.begin(), w.end(), a[j].begin(), 0.0));
    const double primal = 0.5 * std::inner_product(w.begin(), w.end(), w.begin(), 0.0) + C * xi;
    EXPECT_LE(qp.dual_objective(), primal + 1e-12);
    EXPECT_NEAR(qp.slack(), xi, 1e-9);
    EXPECT_NEAR(2.0 * (qp.linear_term() - qp.dual_objective()),
                std::inner_product(w.begin(), w.end(), w.begin(), 0.0), 1e-9);
  }
}

TEST(ParallelFor, RunsEveryIndexOnceAndRethrows) {
  ParallelFor pool(3);
  for (int round = 0; round < 50; ++round) {
    std::vector<std::atomic<int>> hits(97);
    pool.run(97, [&](int i) { hits[i]++; });
    for (auto& h : hits) ASSERT_EQ(h.load(), 1);
  }
  EXPECT_THROW(pool.run(10, [](int i) { if (i == 7) throw std::runtime_error("seven"); }),
               std::runtime_error);
  int after = 0;
  pool.run(1, [&](int) { after = 1; });  // still usable after an exception
  EXPECT_EQ(after, 1);
}
