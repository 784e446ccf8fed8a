// The CAD-120 MRF as a StructuredProblem (paper, Section "Inference and Learning Algorithm"; Psi and Delta are
// stated in afford_mrf/feature_map.hpp and loss.hpp): one example per video, Psi and Delta from
// afford_mrf, the loss-augmented oracle = any afford_inference engine on the loss-augmented
// potentials. With a relaxation engine ("qpbo", the paper's choice, or "lp") the plane is built
// from the relaxed labeling's Psi and loss, as SVM^python's QPBO oracle does.
#pragma once

#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "afford_dataset/video.hpp"
#include "afford_inference/engine.hpp"
#include "afford_learning/ssvm/cutting_plane.hpp"
#include "afford_learning/ssvm/structured_problem.hpp"
#include "afford_mrf/feature_map.hpp"
#include "afford_mrf/labeling.hpp"
#include "afford_mrf/potentials.hpp"

namespace afford::learning {

class MrfProblem : public StructuredProblem {
 public:
  // The videos must outlive the problem.
  MrfProblem(std::vector<const dataset::Video*> videos, const mrf::FeatureMap& feature_map,
             std::shared_ptr<const inference::Engine> oracle);

  int dimension() const override { return feature_map_.dimension(); }
  int num_examples() const override { return static_cast<int>(videos_.size()); }
  SparseVector psi_truth(int i) const override;
  Separation separate(int i, const std::vector<double>& w) const override;

 private:
  std::vector<const dataset::Video*> videos_;
  std::vector<mrf::Labeling> truth_;  // restricted to the node kinds the model has
  const mrf::FeatureMap& feature_map_;
  std::shared_ptr<const inference::Engine> oracle_;
  // The learner asks for all videos under one w, then moves on: the feature-major copy of the
  // last w is kept (and rebuilt when a call brings another w).
  std::shared_ptr<const mrf::TransposedWeights> weights_for(const std::vector<double>& w) const;
  mutable std::mutex weights_mutex_;
  mutable std::shared_ptr<const mrf::TransposedWeights> weights_;
};

// MAP labels of one video under w (engine "exact" by default); nodes the model lacks are -1.
mrf::Labeling predict(const dataset::Video& video, const mrf::FeatureMap& feature_map,
                      const std::vector<double>& w, const inference::Engine& engine);

}  // namespace afford::learning
