// MAP inference on an mrf::Potentials: one interface, four engines.
//   "exact"  certified MAP (dual bound + exact search), the default
//   "glpk"   the paper's MIP (SPEC §5) with GLPK: binary nodes, continuous edges with the three
//            linearisation constraints, sum-to-one per node; time cap, LP fallback with the gap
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
  unsigned seed = 0;         // tie-breaking of argmax decodings (glpk: SPEC's random ties)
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
