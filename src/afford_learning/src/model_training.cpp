#include "afford_learning/model/model_training.hpp"

#include <algorithm>
#include <memory>
#include <optional>
#include <ostream>
#include <stdexcept>

#include "afford_inference/engine.hpp"
#include "afford_learning/ssvm/block_coordinate_fw.hpp"
#include "afford_learning/ssvm/cutting_plane.hpp"
#include "afford_learning/model/mrf_problem.hpp"
#include "afford_learning/ssvm/parallel.hpp"
#include "afford_mrf/feature_map.hpp"

namespace afford::learning {

mrf::Labeling complete_labeling(const dataset::Video& v, mrf::Labeling y) {
  y.sub_activity.resize(v.segments.size(), dataset::kUnlabeled);
  y.affordance.resize(v.segments.size());
  for (auto& seg : y.affordance) seg.resize(v.num_objects, dataset::kUnlabeled);
  return y;
}

TrainingVideos training_videos(const dataset::Dataset& data, const dataset::Folds& folds,
                               const std::vector<int>& training_folds, bool include_cvfold,
                               std::ostream* log) {
  for (std::size_t i = 0; i < training_folds.size(); ++i) {
    const int k = training_folds[i];
    if (k < 0 || k > 3) throw std::invalid_argument("training fold index " + std::to_string(k) + " is not 0..3");
    if (std::find(training_folds.begin(), training_folds.begin() + i, k) != training_folds.begin() + i)
      throw std::invalid_argument("training fold " + std::to_string(k + 1) + " is listed twice");
  }
  const auto lookup = [&](const std::vector<std::string>& ids, const char* what,
                          std::vector<const dataset::Video*>& out) {
    for (const auto& id : ids) {
      if (const auto* v = data.find(id))
        out.push_back(v);
      else if (log)
        *log << "  " << what << " video " << id << " is not in " << data.source << ", skipped\n";
    }
  };
  TrainingVideos out;
  for (int k : training_folds) lookup(folds.folds[k].fold, "training", out.ssvm);
  for (int k : training_folds) lookup(folds.folds[k].cvfold, "held-out", out.held_out);
  if (include_cvfold) out.ssvm.insert(out.ssvm.end(), out.held_out.begin(), out.held_out.end());
  return out;
}

MrfModel train_ssvm(const dataset::Dataset& data, const std::vector<const dataset::Video*>& videos,
                    const mrf::ModelOptions& variant, const SsvmOptions& ssvm, int jobs,
                    std::ostream* progress, const std::string& segmentation) {
  MrfModel m;
  m.layout = data.layout;
  m.options = variant;
  m.segmentation = segmentation;
  m.features_source = data.source;
  for (const auto* v : videos) m.training_videos.push_back(v->id);
  m.C = ssvm.C;
  m.epsilon = ssvm.epsilon;
  m.oracle = ssvm.oracle;

  check_learner(ssvm.learner);
  const mrf::FeatureMap fm(data.layout, variant);
  MrfProblem problem(videos, fm, std::shared_ptr<const inference::Engine>(inference::make_engine(ssvm.oracle)));
  const auto keep = [&m](auto&& result, int iterations) {
    m.w = std::move(result.w);
    m.iterations = iterations;  // cutting planes, or BCFW's passes over the videos
    m.converged = result.converged;
    m.primal = result.primal;
    m.dual = result.dual;
  };
  if (ssvm.learner == "bcfw") {
    BcfwOptions bf;
    bf.C = ssvm.C;
    bf.epsilon = ssvm.epsilon;
    bf.jobs = jobs;
    bf.batch = ssvm.bcfw_batch;
    bf.max_passes = ssvm.bcfw_max_passes;
    bf.progress = progress;
    auto res = train_bcfw(problem, bf);
    keep(res, res.passes);
  } else {
    CuttingPlaneOptions cp;
    cp.C = ssvm.C;
    cp.epsilon = ssvm.epsilon;
    cp.jobs = jobs;
    cp.max_iterations = ssvm.max_iterations;
    cp.cache_size = ssvm.cache_size;
    cp.progress = progress;
    auto res = train_cutting_plane(problem, cp);
    keep(res, res.iterations);
  }
  return m;
}

MrfModel train_model(const dataset::Dataset& data, const dataset::Folds& folds,
                     const std::vector<int>& training_folds, const mrf::ModelOptions& variant,
                     const TrainOptions& options, const std::string& segmentation, InnerModels* inner) {
  const bool cvfold_rows = options.activity != ActivityTraining::CrossSubject;
  const bool cross_rows = uses_cross_subject_rows(options.activity);
  if (cross_rows && training_folds.size() < 2)
    throw std::invalid_argument("activity training " + to_string(options.activity) +
                                " needs at least 2 training subjects");
  const auto videos = training_videos(data, folds, training_folds, options.include_cvfold, options.log);
  if (videos.ssvm.empty())
    throw std::runtime_error(data.source + ": the training folds have no videos in this features folder");
  auto model = train_ssvm(data, videos.ssvm, variant, options.ssvm, options.jobs, options.progress,
                          segmentation);

  // The activity classifier trains on predictions for videos the SSVM did not see, grouped by
  // subject for the choice of its feature set and C (activity_classifier.hpp, cross_subject.hpp).
  std::vector<ActivityExample> cvfold, cross;
  if (cvfold_rows) cvfold = labelled_examples(model, videos.held_out, options.engine, options.jobs);
  if (cross_rows) {
    std::optional<InnerModels> own;
    if (inner)
      inner->check_shareable(data, variant, options);
    else
      inner = &own.emplace(data, folds, variant, options, segmentation);
    cross = cross_subject_examples(*inner, training_folds, options.engine, options.jobs);
  }
  std::vector<ActivityExample> truth;
  if (options.activity == ActivityTraining::TruthAndCvFold)
    truth = truth_examples(data, folds, training_folds, variant);
  if (!(cross_rows ? cross : cvfold).empty())
    model.activity = train_activity(options.activity, cross, cvfold, truth);
  return model;
}

std::vector<mrf::Labeling> label_videos(const MrfModel& model,
                                        const std::vector<const dataset::Video*>& videos,
                                        const std::string& engine_name, int jobs) {
  for (const auto* v : videos)
    if (v->num_objects > model.layout.max_objects)
      throw ModelError("model", "video " + v->id + " has " + std::to_string(v->num_objects) +
                                    " objects, the model was built for at most " +
                                    std::to_string(model.layout.max_objects));
  const mrf::FeatureMap fm(model.layout, model.options);
  const auto engine = inference::make_engine(engine_name);
  std::vector<mrf::Labeling> out(videos.size());
  ParallelFor pool(resolve_jobs(jobs));
  pool.run(static_cast<int>(videos.size()), [&](int i) {
    out[i] = complete_labeling(*videos[i], predict(*videos[i], fm, model.w, *engine));
  });
  return out;
}

int classify_activity(const MrfModel& model, const dataset::Video& video,
                      const mrf::Labeling& labels) {
  if (!model.activity) return dataset::kUnlabeled;
  return model.activity->classify(labels.sub_activity, labels.affordance, video.occlusion);
}

}  // namespace afford::learning
