// The 1-slack cutting-plane learner on multiclass problems written as structured prediction.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <sstream>

#include "afford_learning/ssvm/cutting_plane.hpp"
#include "afford_learning/ssvm/multiclass.hpp"
#include "synthetic_multiclass.hpp"

using namespace afford::learning;
using afford::learning::testing::make_separable;


TEST(CuttingPlane, SeparableMulticlassReachesZeroTrainingLoss) {
  auto data = make_separable(120, 4, 4, 7);
  CuttingPlaneOptions opt;
  opt.C = 1000.0;
  opt.epsilon = 1e-3;
  opt.jobs = 2;
  MulticlassProblem problem(data.x, data.y, 4);
  auto res = train_cutting_plane(problem, opt);
  ASSERT_TRUE(res.converged);
  LinearMulticlass clf(res.w, 4, 4, true);
  int errors = 0;
  for (std::size_t i = 0; i < data.x.size(); ++i) errors += clf.predict(data.x[i]) != data.y[i];
  EXPECT_EQ(errors, 0);
  // Zero training loss with margin: the final hinge (slack) is within eps of 0.
  EXPECT_LE(res.slack, 1e-3 + 1e-9);
}

TEST(CuttingPlane, DualNeverExceedsPrimalAndGapCloses) {
  // Not separable: labels flipped at random, so the slack stays positive and C matters.
  auto data = make_separable(200, 3, 5, 11);
  std::mt19937 rng(3);
  for (auto& y : data.y) if (rng() % 5 == 0) y = static_cast<int>(rng() % 5);
  MulticlassProblem problem(data.x, data.y, 5);
  CuttingPlaneOptions opt;
  opt.C = 0.1;
  opt.epsilon = 0.01;
  int checked = 0;
  double best_primal = 1e300;
  opt.on_iteration = [&](int, double primal, double dual) {
    best_primal = std::min(best_primal, primal);
    EXPECT_LE(dual, primal + 1e-12);
    EXPECT_LE(dual, best_primal + 1e-12);
    ++checked;
  };
  std::ostringstream progress;
  opt.progress = &progress;
  auto res = train_cutting_plane(problem, opt);
  EXPECT_TRUE(res.converged);
  EXPECT_GT(checked, 2);
  EXPECT_EQ(checked, res.iterations);
  // At convergence the gap is at most C * eps (the violation test) plus QP tolerance.
  EXPECT_LE(res.primal - res.dual, opt.C * opt.epsilon + 1e-9);
  EXPECT_NE(progress.str().find("primal"), std::string::npos);
  EXPECT_NE(progress.str().find("converged"), std::string::npos);
}

TEST(CuttingPlane, DeterministicAcrossRunsAndThreadCounts) {
  auto data = make_separable(150, 5, 3, 5);
  std::mt19937 rng(9);
  for (auto& y : data.y) if (rng() % 4 == 0) y = static_cast<int>(rng() % 3);
  MulticlassProblem problem(data.x, data.y, 3);
  CuttingPlaneOptions opt;
  opt.jobs = 1;
  auto a = train_cutting_plane(problem, opt);
  opt.jobs = 4;
  auto b = train_cutting_plane(problem, opt);
  auto c = train_cutting_plane(problem, opt);
  EXPECT_EQ(a.iterations, b.iterations);
  EXPECT_EQ(a.w, b.w);  // bit for bit: planes are summed in example order
  EXPECT_EQ(b.w, c.w);
}

// The known optimum of a one-dimensional problem: two classes, x = +1 labelled 0 and x = -1
// labelled 1, no bias. Both examples' Psi(truth) - Psi(wrong) is (1, -1), so the joint plane is
// a = (1, -1), b = 1: dual max alpha - alpha^2 on [0, C] gives alpha = C (C < 1/2), w = (C, -C).
TEST(CuttingPlane, MatchesHandSolvedOptimum) {
  MulticlassProblem problem({{1.0}, {-1.0}}, {0, 1}, 2, 1.0, false);
  CuttingPlaneOptions opt;
  opt.C = 0.1;
  opt.epsilon = 1e-6;
  auto res = train_cutting_plane(problem, opt);
  ASSERT_TRUE(res.converged);
  // Primal: min_u u^2 + C max(0, 1 - 2u) -> u = C: objective C^2 + C(1 - 2C) = 0.09.
  EXPECT_NEAR(res.w[0], 0.1, 1e-9);
  EXPECT_NEAR(res.w[1], -0.1, 1e-9);
  EXPECT_NEAR(res.primal, 0.09, 1e-9);
  EXPECT_NEAR(res.dual, 0.09, 1e-9);
}

TEST(CuttingPlane, RejectsBadInput) {
  EXPECT_THROW(MulticlassProblem({{1.0}, {1.0, 2.0}}, {0, 0}, 2), std::invalid_argument);
  EXPECT_THROW(MulticlassProblem({{1.0}}, {3}, 2), std::invalid_argument);
  MulticlassProblem empty({}, {}, 2);
  EXPECT_THROW(train_cutting_plane(empty), std::invalid_argument);
}

// The constraint cache changes the path, not the problem: both runs end within their own gaps of
// the same optimum (each one's dual is a lower bound on the other's primal).
TEST(CuttingPlane, ConstraintCacheReachesTheSameOptimum) {
  auto data = make_separable(200, 4, 5, 23);
  std::mt19937 rng(8);
  for (auto& y : data.y) if (rng() % 4 == 0) y = static_cast<int>(rng() % 5);
  MulticlassProblem problem(data.x, data.y, 5);
  CuttingPlaneOptions opt;
  opt.C = 1.0;
  opt.epsilon = 0.001;
  const auto plain = train_cutting_plane(problem, opt);
  opt.cache_size = 5;
  int oracle_rounds = 0;
  opt.on_iteration = [&](int, double primal, double dual) {
    EXPECT_LE(dual, primal + 1e-12);
    ++oracle_rounds;
  };
  const auto cached = train_cutting_plane(problem, opt);
  ASSERT_TRUE(plain.converged);
  ASSERT_TRUE(cached.converged);
  EXPECT_LE(plain.dual, cached.primal + 1e-9);
  EXPECT_LE(cached.dual, plain.primal + 1e-9);
  EXPECT_EQ(cached.oracle_calls, oracle_rounds * 200L);
  EXPECT_LT(oracle_rounds, cached.iterations);  // some planes came from the cache
  const auto again = train_cutting_plane(problem, opt);
  EXPECT_EQ(again.w, cached.w);
}
