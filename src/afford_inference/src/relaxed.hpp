// Internal helpers shared by the engines: decoding relaxed node values into a labeling (argmax
// per node, seeded random ties, no prediction when the max is 0: engine.hpp), the 0.5 rule for
// edge values (afford_mrf/labeling.hpp), and result bookkeeping.
#pragma once

#include <chrono>
#include <random>
#include <vector>

#include "afford_inference/engine.hpp"

namespace afford::inference::detail {

// Node values -> FractionalLabeling with edges z = product, except 0.5*0.5 -> 0.5 when the
// pairwise coefficient is > 0, else 0 (the LP-optimal z for half-integral node values).
mrf::FractionalLabeling relaxed_from_nodes(const mrf::Potentials&,
                                           std::vector<std::vector<double>> node);

// argmax per node; ties broken at random (seeded); -1 where the maximum is 0.
std::vector<int> decode_argmax(const std::vector<std::vector<double>>& node, std::mt19937& rng);

// True when every node has exactly one value 1 and the rest 0.
bool is_one_hot(const std::vector<std::vector<double>>& node);

class Stopwatch {
 public:
  double seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

 private:
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

// 1e-9 relative (to the scale of the potentials) for "bound == score".
double certificate_tolerance(const mrf::Potentials&);

}  // namespace afford::inference::detail
