#include "afford_learning/model/cross_subject.hpp"

#include <ostream>
#include <stdexcept>
#include <utility>

#include "afford_learning/model/model_training.hpp"
#include "afford_mrf/labeling.hpp"

namespace afford::learning {
namespace {

unsigned mask_of(const std::vector<int>& fold_set) {
  unsigned m = 0;
  for (int k : fold_set) {
    if (k < 0 || k > 3) throw std::invalid_argument("fold index " + std::to_string(k) + " is not 0..3");
    m |= 1u << k;
  }
  return m;
}

}  // namespace

InnerModels::InnerModels(const dataset::Dataset& data, const dataset::Folds& folds,
                         mrf::ModelOptions variant, TrainOptions options, std::string segmentation)
    : data_(data), folds_(folds), variant_(std::move(variant)), options_(std::move(options)),
      segmentation_(std::move(segmentation)) {}

void InnerModels::check_shareable(const dataset::Dataset& data, const mrf::ModelOptions& variant,
                                  const TrainOptions& options) const {
  if (&data != &data_ || variant.name() != variant_.name() || options.ssvm != options_.ssvm ||
      options.include_cvfold != options_.include_cvfold)
    throw std::invalid_argument("inner SSVMs of " + variant_.name() + " on " + data_.source +
                                " cannot be shared with a " + variant.name() + " model on " +
                                data.source + " trained with other SSVM settings");
}

const MrfModel& InnerModels::model(const std::vector<int>& fold_set) {
  const unsigned m = mask_of(fold_set);
  if (!m) throw std::invalid_argument("inner SSVM: no fold to train on");
  if (const auto it = models_.find(m); it != models_.end()) return it->second;
  // Fold by fold, its fold file then (include_cvfold) its cvfold file: the order the results of
  // --train-set all were made with.
  std::vector<const dataset::Video*> train;
  std::string names;
  for (int k = 0; k < 4; ++k) {
    if (!(m & (1u << k))) continue;
    names += (names.empty() ? "" : ",") + std::to_string(k + 1);
    for (const auto* ids : {&folds_.folds[k].fold, &folds_.folds[k].cvfold}) {
      if (ids == &folds_.folds[k].cvfold && !options_.include_cvfold) continue;
      for (const auto& id : *ids)
        if (const auto* v = data_.find(id)) train.push_back(v);
    }
  }
  if (train.empty())
    throw std::runtime_error(data_.source + ": folds " + names + " have no videos to train an inner SSVM on");
  if (options_.log)
    *options_.log << "  inner SSVM on folds " << names << " (" << train.size() << " videos)\n"
                  << std::flush;
  return models_
      .emplace(m, train_ssvm(data_, train, variant_, options_.ssvm, options_.jobs,
                             options_.progress, segmentation_))
      .first->second;
}

std::vector<const dataset::Video*> subject_videos(const dataset::Dataset& data,
                                                  const dataset::Folds& folds, int k) {
  std::vector<const dataset::Video*> out;
  for (const auto* ids : {&folds.folds[k].fold, &folds.folds[k].cvfold})
    for (const auto& id : *ids)
      if (const auto* v = data.find(id); v && v->activity >= 0) out.push_back(v);
  return out;
}

std::vector<ActivityExample> labelled_examples(const MrfModel& model,
                                               const std::vector<const dataset::Video*>& videos,
                                               const std::string& engine, int jobs) {
  std::vector<const dataset::Video*> known;
  for (const auto* v : videos)
    if (v->activity >= 0) known.push_back(v);
  const auto labels = label_videos(model, known, engine, jobs);
  std::vector<ActivityExample> out;
  for (std::size_t i = 0; i < known.size(); ++i)
    out.push_back({labels[i].sub_activity, labels[i].affordance, known[i]->occlusion,
                   known[i]->activity, known[i]->subject});
  return out;
}

std::vector<ActivityExample> cross_subject_examples(InnerModels& inner,
                                                    const std::vector<int>& training_folds,
                                                    const std::string& engine, int jobs) {
  if (training_folds.size() < 2)
    throw std::invalid_argument("cross-subject activity training needs at least 2 training subjects");
  const unsigned all = mask_of(training_folds);
  std::vector<ActivityExample> out;
  for (int j : training_folds) {
    std::vector<int> others;
    for (int o = 0; o < 4; ++o)
      if ((all & (1u << o)) && o != j) others.push_back(o);
    auto rows = labelled_examples(inner.model(others), subject_videos(inner.data(), inner.folds(), j),
                                  engine, jobs);
    out.insert(out.end(), std::make_move_iterator(rows.begin()), std::make_move_iterator(rows.end()));
  }
  return out;
}

ActivityTrainingOptions cross_subject_activity_options() {
  ActivityTrainingOptions o;
  o.feature_candidates.clear();
  for (int chunks = 1; chunks <= 5; ++chunks) {
    ActivityFeatureOptions f;  // frac, occ=10
    f.chunks = chunks;
    o.feature_candidates.push_back(f);
  }
  return o;
}

std::vector<ActivityExample> truth_examples(const dataset::Dataset& data, const dataset::Folds& folds,
                                            const std::vector<int>& training_folds,
                                            const mrf::ModelOptions& variant) {
  std::vector<ActivityExample> out;
  for (int k : training_folds) {
    mask_of({k});  // range check
    for (const auto* v : subject_videos(data, folds, k)) {
      const auto y = mrf::truth_of(*v, variant);
      out.push_back({y.sub_activity, y.affordance, v->occlusion, v->activity, v->subject});
    }
  }
  return out;
}

ActivityClassifier train_activity(ActivityTraining training, const std::vector<ActivityExample>& cross,
                                  const std::vector<ActivityExample>& cvfold,
                                  const std::vector<ActivityExample>& truth) {
  if (training == ActivityTraining::CvFold) return train_activity_classifier(cvfold, cvfold);
  if (training == ActivityTraining::TruthAndCvFold) {
    auto rows = truth;
    rows.insert(rows.end(), cvfold.begin(), cvfold.end());
    return train_activity_classifier(rows, cvfold);
  }
  const auto options = cross_subject_activity_options();
  if (training == ActivityTraining::CrossSubject) return train_activity_classifier(cross, cross, options);
  auto both = cross;
  both.insert(both.end(), cvfold.begin(), cvfold.end());
  // Validated on the cross-subject rows: those carry the errors of a new subject.
  return train_activity_classifier(both, cross, options);
}

}  // namespace afford::learning
