#include "afford_learning/model/mrf_problem.hpp"

#include <stdexcept>

#include "afford_mrf/loss.hpp"
#include "afford_mrf/potentials.hpp"

namespace afford::learning {

MrfProblem::MrfProblem(std::vector<const dataset::Video*> videos,
                       const mrf::FeatureMap& feature_map,
                       std::shared_ptr<const inference::Engine> oracle)
    : videos_(std::move(videos)), feature_map_(feature_map), oracle_(std::move(oracle)) {
  if (!oracle_) throw std::invalid_argument("MrfProblem: no oracle engine");
  truth_.reserve(videos_.size());
  for (const auto* v : videos_) truth_.push_back(mrf::truth_of(*v, feature_map_.options()));
}

SparseVector MrfProblem::psi_truth(int i) const {
  return feature_map_.psi(*videos_[i], truth_[i]);
}

std::shared_ptr<const mrf::TransposedWeights> MrfProblem::weights_for(
    const std::vector<double>& w) const {
  std::lock_guard<std::mutex> lock(weights_mutex_);
  if (!weights_ || weights_->weights() != w)
    weights_ = std::make_shared<const mrf::TransposedWeights>(feature_map_, w);
  return weights_;
}

Separation MrfProblem::separate(int i, const std::vector<double>& w) const {
  const auto& video = *videos_[i];
  auto potentials = mrf::build_potentials(video, *weights_for(w));
  mrf::add_loss_augmentation(potentials, video, truth_[i]);
  const auto result = oracle_->solve(potentials);
  Separation s;
  if (result.relaxed) {
    s.psi = feature_map_.psi(video, *result.relaxed);
    s.loss = mrf::loss(video, truth_[i], *result.relaxed);
  } else {
    s.psi = feature_map_.psi(video, result.labeling);
    s.loss = mrf::loss(video, truth_[i], result.labeling);
  }
  return s;
}

mrf::Labeling predict(const dataset::Video& video, const mrf::FeatureMap& feature_map,
                      const std::vector<double>& w, const inference::Engine& engine) {
  const auto potentials = mrf::build_potentials(video, feature_map, w);
  return engine.solve(potentials).labeling;
}

}  // namespace afford::learning
