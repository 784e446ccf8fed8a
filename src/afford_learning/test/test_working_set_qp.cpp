// The working-set dual QP against solutions worked out by hand.
#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>

#include "afford_learning/parallel.hpp"
#include "afford_learning/sparse_vector.hpp"
#include "afford_learning/working_set_qp.hpp"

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

TEST(SparseVector, CanonicalSortsAndMerges) {
  auto v = canonical({5, 1, 5, 3, 3}, {1.0, 2.0, 0.5, 1.0, -1.0});
  ASSERT_EQ(v.index, (std::vector<int>{1, 5}));
  EXPECT_EQ(v.value, (std::vector<double>{2.0, 1.5}));
  std::vector<double> w(6, 1.0);
  EXPECT_DOUBLE_EQ(dot(w, v), 3.5);
  add_scaled(w, v, 2.0);
  EXPECT_DOUBLE_EQ(w[5], 4.0);
  EXPECT_EQ(sparse_from_dense({0.0, 3.0, 0.0}).index, std::vector<int>{1});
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
