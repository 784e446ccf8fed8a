// Block-coordinate Frank-Wolfe against the 1-slack cutting plane on the same problems: the same
// objective, so both must end within their gaps of the same optimum.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "afford_learning/ssvm/block_coordinate_fw.hpp"
#include "afford_learning/ssvm/cutting_plane.hpp"
#include "afford_learning/ssvm/multiclass.hpp"
#include "synthetic_multiclass.hpp"

using namespace afford::learning;
using afford::learning::testing::make_noisy;

// The one-dimensional problem of CuttingPlane.MatchesHandSolvedOptimum: w = (C, -C), objective
// C^2 + C (1 - 2C) = 0.09 at C = 0.1.
TEST(Bcfw, MatchesHandSolvedOptimum) {
  MulticlassProblem problem({{1.0}, {-1.0}}, {0, 1}, 2, 1.0, false);
  BcfwOptions opt;
  opt.C = 0.1;
  opt.epsilon = 1e-7;
  const auto res = train_bcfw(problem, opt);
  ASSERT_TRUE(res.converged);
  EXPECT_NEAR(res.w[0], 0.1, 1e-4);
  EXPECT_NEAR(res.w[1], -0.1, 1e-4);
  EXPECT_NEAR(res.primal, 0.09, 1e-6);
  EXPECT_LE(res.primal - res.dual, opt.C * opt.epsilon + 1e-12);
}

// The 1-slack learner's objective, reached: each run's dual is a lower bound on the optimum, so
// each must lie below the other's primal, and the two primals within the sum of their gaps.
TEST(Bcfw, ReachesTheCuttingPlaneObjectiveOnSmallProblems) {
  for (const auto& [seed, C] : std::vector<std::pair<unsigned, double>>{{3, 0.1}, {5, 1.0}, {8, 10.0}}) {
    auto data = make_noisy(150, 4, 5, seed);
    MulticlassProblem problem(data.x, data.y, 5);
    CuttingPlaneOptions cp;
    cp.C = C;
    cp.epsilon = 1e-3;
    cp.jobs = 2;
    const auto a = train_cutting_plane(problem, cp);
    BcfwOptions bf;
    bf.C = C;
    bf.epsilon = 1e-3;
    bf.jobs = 2;
    bf.max_passes = 5000;
    const auto b = train_bcfw(problem, bf);
    ASSERT_TRUE(a.converged) << "seed " << seed;
    ASSERT_TRUE(b.converged) << "seed " << seed;
    const double tol = 1e-9 * std::max(1.0, a.primal);
    EXPECT_LE(b.dual, a.primal + tol) << "seed " << seed;
    EXPECT_LE(a.dual, b.primal + tol) << "seed " << seed;
    EXPECT_LE(b.primal - b.dual, C * bf.epsilon + tol);
    EXPECT_NEAR(a.primal, b.primal, (a.primal - a.dual) + (b.primal - b.dual) + tol) << "seed " << seed;
    // The same w: the objective is 1-strongly convex, so |w - w*|^2 <= 2 (P(w) - P*) <= 2 gap.
    double d2 = 0;
    for (std::size_t k = 0; k < a.w.size(); ++k) d2 += (a.w[k] - b.w[k]) * (a.w[k] - b.w[k]);
    EXPECT_LE(std::sqrt(d2), std::sqrt(2 * (a.primal - a.dual)) + std::sqrt(2 * (b.primal - b.dual)) + 1e-9)
        << "seed " << seed;
  }
}

// The line search never lowers the dual; every exact gap is non-negative.
TEST(Bcfw, DualNeverDecreasesAndGapsAreNonNegative) {
  auto data = make_noisy(200, 3, 4, 11);
  MulticlassProblem problem(data.x, data.y, 4);
  BcfwOptions opt;
  opt.C = 1.0;
  opt.epsilon = 1e-4;
  opt.exact_gap_every = 1;  // an exact gap every pass
  opt.max_passes = 3000;
  double last_dual = -1e300;
  int checked = 0;
  opt.on_exact_gap = [&](int, double primal, double dual) {
    EXPECT_GE(dual, last_dual - 1e-12);
    EXPECT_LE(dual, primal + 1e-12);
    last_dual = dual;
    ++checked;
  };
  std::ostringstream progress;
  opt.progress = &progress;
  const auto res = train_bcfw(problem, opt);
  EXPECT_TRUE(res.converged);
  EXPECT_GT(checked, 2);
  EXPECT_NE(progress.str().find("exact gap"), std::string::npos);
  EXPECT_NE(progress.str().find("converged"), std::string::npos);
}

// Batches of oracles run in parallel, in a seeded order: the threads change nothing.
TEST(Bcfw, DeterministicAcrossThreadCounts) {
  auto data = make_noisy(120, 5, 3, 5);
  MulticlassProblem problem(data.x, data.y, 3);
  BcfwOptions opt;
  opt.batch = 4;
  opt.jobs = 1;
  const auto a = train_bcfw(problem, opt);
  opt.jobs = 3;
  const auto b = train_bcfw(problem, opt);
  EXPECT_EQ(a.passes, b.passes);
  EXPECT_EQ(a.w, b.w);
  EXPECT_TRUE(a.converged);
}

// The corner cache changes the path, not the optimum, and saves oracle calls.
TEST(Bcfw, CornerCacheReachesTheSameOptimumWithFewerOracleCalls) {
  auto data = make_noisy(200, 4, 5, 21);
  MulticlassProblem problem(data.x, data.y, 5);
  BcfwOptions opt;
  opt.C = 1.0;
  opt.epsilon = 1e-3;
  opt.max_passes = 5000;
  const auto plain = train_bcfw(problem, opt);
  opt.cache_size = 5;
  const auto cached = train_bcfw(problem, opt);
  ASSERT_TRUE(plain.converged && cached.converged);
  EXPECT_EQ(plain.cached_steps, 0);
  EXPECT_GT(cached.cached_steps, 0);
  EXPECT_LT(cached.oracle_calls, plain.oracle_calls);
  EXPECT_LE(cached.dual, plain.primal + 1e-9);
  EXPECT_LE(plain.dual, cached.primal + 1e-9);
}

TEST(Bcfw, RejectsBadInput) {
  MulticlassProblem empty({}, {}, 2);
  EXPECT_THROW(train_bcfw(empty), std::invalid_argument);
  MulticlassProblem one({{1.0}}, {0}, 2);
  BcfwOptions opt;
  opt.C = 0;
  EXPECT_THROW(train_bcfw(one, opt), std::invalid_argument);
  opt.C = 1;
  opt.batch = 0;
  EXPECT_THROW(train_bcfw(one, opt), std::invalid_argument);
}
