// The dual of the 1-slack QP over the working set W of cutting planes (a_j, b_j):
//
//   primal: min_w,xi  1/2 |w|^2 + C xi   s.t.  w . a_j >= b_j - xi  for all j,  xi >= 0
//   dual:   max_alpha  sum_j alpha_j b_j - 1/2 sum_jk alpha_j alpha_k a_j . a_k
//           s.t. alpha >= 0, sum_j alpha_j <= C;            w = sum_j alpha_j a_j
//
// An implicit zero plane (a = 0, b = 0) takes up the slack C - sum alpha, so the feasible set is
// a simplex scaled by C; it is solved by pairwise coordinate ascent (SMO on the simplex: move
// mass from the worst active plane to the best one, with the exact line search), warm-started
// from the previous solution. The Gram matrix of W is kept and grown by one row per new plane.
#pragma once

#include <vector>

namespace afford::learning {

class WorkingSetQP {
 public:
  explicit WorkingSetQP(double C) : C_(C) {}

  // Adds a plane; `gram_row[k]` = a_new . a_k for the planes already in W, then a_new . a_new.
  void add(double b, std::vector<double> gram_row);
  // Removes plane j (its alpha must be 0, e.g. for constraints that stayed inactive).
  void remove(int j);
  // Solves to a duality gap (KKT violation times C) below `tolerance`; returns the steps taken.
  long solve(double tolerance, long max_steps = 10'000'000);

  int size() const { return static_cast<int>(b_.size()); }
  const std::vector<double>& alpha() const { return alpha_; }
  double dual_objective() const;
  // sum_j alpha_j b_j (so |w|^2 = alpha' G alpha = 2 (linear_term - dual_objective)).
  double linear_term() const;
  // max(0, max_j b_j - w . a_j) at the current alpha: the slack xi of the working-set primal.
  double slack() const;
  double gram(int j, int k) const { return G_[j][k]; }

 private:
  double C_;
  std::vector<double> b_, alpha_;
  std::vector<std::vector<double>> G_;  // symmetric, full rows
  std::vector<double> grad_;            // b - G alpha = b_j - w . a_j
  void recompute_gradient();
};

}  // namespace afford::learning
