// Block-coordinate Frank-Wolfe on the n-slack structural SVM dual (Lacoste-Julien, Jaggi, Schmidt,
// Pletscher, "Block-Coordinate Frank-Wolfe Optimization for Structural SVMs", ICML 2013,
// Algorithm 3 with line search). The same problem and objective as the 1-slack cutting plane
// (cutting_plane.hpp): 1/2 |w|^2 + C/n sum_i H_i(w), H_i the loss-augmented hinge of example i,
// which is the paper's lambda/2 |w|^2 + 1/n sum_i H_i(w) with lambda = 1/C, times C. Each step
// calls one example's oracle and moves only that example's block of the dual (w_i, l_i), with the
// closed-form line search, so the dual never decreases; no QP is ever solved.
//
// Oracles of `batch` examples are called at the same w (in parallel), then their blocks are
// updated one after the other, each line search at the current w: batch 1 is the paper's
// algorithm; a larger batch trades a little progress per oracle for threads (the corner of a
// block is then that of a w a few steps old, still a vertex of its block, so every step stays
// feasible and monotone). The order of blocks is a seeded shuffle per pass, so a run is the same
// whatever the number of threads.
//
// The duality gap is what the stopping test uses: at the end of each pass the sum of the blocks'
// last gaps estimates it; when the estimate is below the target (and every `exact_gap_every`
// passes), a round of all n oracles at the last iterate and one at the weighted average of the
// iterates (the paper's BCFW-wavg, whose primal usually converges much faster) give their exact
// primals; the run stops when the best primal so far minus the current dual is at most C * epsilon
// (a certificate: every primal bounds the optimum from above, every dual from below) and returns
// the w of that primal. C * epsilon is the bound the cutting plane guarantees at its own
// convergence (its primal - dual <= C * epsilon), so the two are compared at the same gap.
#pragma once

#include <functional>
#include <iosfwd>
#include <vector>

#include "afford_learning/ssvm/structured_problem.hpp"

namespace afford::learning {

struct BcfwOptions {
  double C = 0.1;                  // as CuttingPlaneOptions::C: the same objective
  double epsilon = 0.01;           // stop at an exact duality gap <= C * epsilon
  int max_passes = 500;            // a cap, reported as "not converged" when hit
  int batch = 1;                   // oracles called at the same w (in parallel); 1 = the paper's
  int jobs = 0;                    // oracle threads; 0 = all cores
  int exact_gap_every = 10;        // passes between exact gaps even while the estimate is high
  // Each block's last `cache_size` corners (0 = none): a visit steps towards the best of them
  // without an oracle call while its gap is at least `cache_fraction` of the gap the block's last
  // oracle call found (Osokin et al., ICML 2016).
  int cache_size = 0;
  double cache_fraction = 0.5;
  unsigned seed = 1;               // the order of blocks
  std::ostream* progress = nullptr;  // one line per pass when set
  // Called after each exact gap with (pass, primal, dual) in the cutting plane's scale.
  std::function<void(int, double, double)> on_exact_gap;
};

struct BcfwPass {
  int pass = 0;
  double estimated_gap = 0;   // the blocks' last gaps summed (cutting plane scale)
  bool exact = false;         // primal and gap below are exact (one oracle round at the same w)
  double primal = 0, dual = 0, gap = 0;  // the best primal so far, the dual, their difference
  long oracle_calls = 0;      // since the start
  double seconds = 0;         // since the start
};

struct BcfwResult {
  std::vector<double> w;
  bool converged = false;
  int passes = 0;
  double primal = 0, dual = 0;  // the best primal (of w) and the dual at the last exact gap, cutting plane scale
  long oracle_calls = 0;
  long cached_steps = 0;        // steps towards a cached corner, no oracle call
  double seconds = 0;
  std::vector<BcfwPass> history;
};

BcfwResult train_bcfw(const StructuredProblem& problem, const BcfwOptions& options = {});

}  // namespace afford::learning
