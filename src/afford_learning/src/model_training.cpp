#include "afford_learning/model_training.hpp"

#include <memory>

#include "afford_inference/engine.hpp"
#include "afford_learning/cutting_plane.hpp"
#include "afford_learning/mrf_problem.hpp"
#include "afford_learning/parallel.hpp"
#include "afford_mrf/feature_map.hpp"

namespace afford::learning {
mrf::Labeling complete_labeling(const dataset::Video& v, mrf::Labeling y) {
  y.sub_activity.resize(v.segments.size(), dataset::kUnlabeled);
  y.affordance.resize(v.segments.size());
  for (auto& seg : y.affordance) seg.resize(v.num_objects, dataset::kUnlabeled);
  return y;
}

MrfModel train_model(const dataset::Dataset& data, const std::vector<const dataset::Video*>& train,
                     const std::vector<const dataset::Video*>& held_out,
                     const mrf::ModelOptions& options, const TrainOptions& to,
                     const std::string& segmentation) {
  MrfModel m;
  m.layout = data.layout;
  m.options = options;
  m.segmentation = segmentation;
  m.features_source = data.source;
  for (const auto* v : train) m.training_videos.push_back(v->id);
  m.C = to.C;
  m.epsilon = to.epsilon;
  m.oracle = to.oracle;

  const mrf::FeatureMap fm(data.layout, options);
  MrfProblem problem(train, fm, std::shared_ptr<const inference::Engine>(inference::make_engine(to.oracle)));
  CuttingPlaneOptions cp;
  cp.C = to.C;
  cp.epsilon = to.epsilon;
  cp.jobs = to.jobs;
  cp.max_iterations = to.max_iterations;
  cp.cache_size = to.cache_size;
  cp.progress = to.progress;
  auto res = train_cutting_plane(problem, cp);
  m.w = std::move(res.w);
  m.iterations = res.iterations;
  m.converged = res.converged;
  m.primal = res.primal;
  m.dual = res.dual;

  // The activity classifier trains on predictions for videos the SSVM did not see, grouped by
  // subject for the choice of its feature set and C (activity_classifier.hpp).
  std::vector<const dataset::Video*> with_activity;
  for (const auto* v : held_out)
    if (v->activity >= 0) with_activity.push_back(v);
  if (!with_activity.empty()) {
    const auto labels = label_videos(m, with_activity, to.engine, to.jobs);
    std::vector<ActivityExample> examples;
    for (std::size_t i = 0; i < with_activity.size(); ++i)
      examples.push_back({labels[i].sub_activity, labels[i].affordance, with_activity[i]->occlusion,
                          with_activity[i]->activity, with_activity[i]->subject});
    m.activity = train_activity_classifier(examples, examples);
  }
  return m;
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
