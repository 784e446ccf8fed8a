// MAP inference on an mrf::Potentials: one interface, four engines.
//   "exact"  certified MAP (dual bound + exact search), the default
//   "glpk"   the paper's MIP (Section "Inference and Learning Algorithm", "Inference") with GLPK:
//            binary nodes, continuous edges with the three linearisation constraints, sum-to-one
//            per node; simplex, then branch and bound under a time cap (300 s, the authors'
//            tm_lim=300000 in svmstruct_mrf_act.py), and at the cap the LP values are kept (LP
//            fallback, reported with the gap), as the authors' code does. Decoding: argmax per
//            node, random among ties, no prediction for a node whose maximum is 0. This header
//            owns these facts.
//   "lp"     the half-integral LP relaxation of training (no sum-to-one), with GLPK
//   "qpbo"   the same relaxation by roof duality (QPBO max-flow, weak persistencies, 0.5 rule)
// Loss-augmented inference = any engine on Potentials after mrf::add_loss_augmentation.
#pragma once

#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "afford_mrf/labeling.hpp"
#include "afford_mrf/potentials.hpp"

namespace afford::inference {

struct Result {
  mrf::Labeling labeling;                          // integral decoding (argmax per node)
  std::optional<mrf::FractionalLabeling> relaxed;  // set by "lp" and "qpbo"
  double score = 0;          // score of `labeling` (of `relaxed` for lp/qpbo)
  double bound = std::numeric_limits<double>::infinity();  // upper bound on the MAP score
  bool certified = false;    // labeling proven optimal (MAP over integral labelings)
  double seconds = 0;
  std::string status;        // "optimal", "time limit: LP fallback, gap 3.1%", ...
};

struct EngineOptions {
  double time_limit_seconds = 300;
  unsigned seed = 0;         // tie-breaking of argmax decodings (glpk: the authors' random ties)
};

class Engine {
 public:
  virtual ~Engine() = default;
  virtual std::string name() const = 0;
  // Thread-safe: engines are const and keep no shared mutable state.
  virtual Result solve(const mrf::Potentials&) const = 0;
};

std::unique_ptr<Engine> make_engine(const std::string& name, const EngineOptions& = {});
std::vector<std::string> engine_names();   // exact, glpk, lp, qpbo

}  // namespace afford::inference
