// The 1-slack cutting-plane structural SVM with margin rescaling (Joachims, Finley, Yu, "Cutting-
// plane training of structural SVMs", MLJ 2009, Algorithm 4 solved in the dual) as SVMstruct's
// `-w 3` runs it for the paper (the authors' svm_struct_learning/scripts/run_svm.sh:
// `svm_python_learn --m svmstruct_mrf_act -c 0.1 -e 0.01 -w 3`): objective 1/2 |w|^2 + C xi, one joint constraint per
// iteration averaged over the n examples, stop when the new plane is violated by at most eps
// beyond the current xi. No bias (a problem that wants one puts a constant feature in Psi).
#pragma once

#include <functional>
#include <iosfwd>
#include <vector>

#include "afford_learning/ssvm/structured_problem.hpp"

namespace afford::learning {

struct CuttingPlaneOptions {
  double C = 0.1;                   // the authors' run_svm.sh: svm_python_learn -c 0.1
  double epsilon = 0.01;            // -e 0.01
  int max_iterations = 2000;        // a cap, reported as "not converged" when hit
  int jobs = 0;                     // oracle threads; 0 = all cores
  int drop_inactive_after = 50;     // drop a plane whose alpha stayed 0 this many iterations
  // Joachims et al. 2009's constraint cache (SVMstruct -w 4): keep each example's last
  // `cache_size` separations and build the next plane from them while it is violated by more
  // than eps, calling the oracle only when the cache has nothing left. The stopping test always
  // uses the oracle, so the solution meets the same eps guarantee. 0 = plain -w 3.
  int cache_size = 0;
  double qp_tolerance = 1e-9;       // relative to the dual objective's scale
  std::ostream* progress = nullptr; // one line per iteration when set
  // Called after each oracle iteration with (iteration, primal, dual); tests check the bound.
  std::function<void(int, double, double)> on_iteration;
};

struct IterationRecord {
  int iteration = 0;
  int working_set = 0;
  bool from_cache = false;  // the plane came from the constraint cache (no oracle calls)
  double primal = 0;   // 1/2|w|^2 + C * max(0, b_new - w . a_new): the oracle's objective at w
                       // (for a cached plane only a lower estimate; not reported to on_iteration)
  double dual = 0;     // the working-set dual: a lower bound on the optimum
  double violation = 0;  // b_new - w . a_new - xi
  double seconds = 0;
};

struct CuttingPlaneResult {
  std::vector<double> w;
  bool converged = false;
  int iterations = 0;
  double primal = 0, dual = 0, slack = 0;
  long oracle_calls = 0;
  double seconds = 0;
  // Where the wall time went (seconds): oracle rounds (separations and their products with the
  // working set), cache scans, new planes (forming a, its products with the cached separations),
  // the working-set QP, and forming w for the oracle.
  struct Split {
    double oracle = 0, products = 0, cache = 0, plane = 0, qp = 0, w = 0;
  } split;
  std::vector<IterationRecord> history;
};

CuttingPlaneResult train_cutting_plane(const StructuredProblem& problem,
                                       const CuttingPlaneOptions& options = {});

}  // namespace afford::learning
