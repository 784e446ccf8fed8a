#include "afford_evaluation/protocol.hpp"

#include <algorithm>
#include <chrono>
#include <map>
#include <memory>
#include <ostream>
#include <stdexcept>

#include "afford_dataset/labels.hpp"
#include "afford_learning/model/activity_classifier.hpp"
#include "afford_learning/model/cross_subject.hpp"
#include "afford_learning/model/model_file.hpp"
#include "afford_learning/model/model_training.hpp"
#include "afford_learning/model/node_classifier.hpp"
#include "afford_mrf/labeling.hpp"

namespace afford::evaluation {
namespace {

using dataset::Video;

using learning::ActivityTraining;

// One outer fold's videos: the test subject's and what its models train on.
struct FoldVideos {
  int k = 0;                        // 0..3, the test subject's fold
  std::vector<int> training_folds;  // the other three, ascending
  learning::TrainingVideos training;
  std::vector<const Video*> test;
};

FoldVideos fold_videos(const dataset::Dataset& data, const dataset::Folds& folds, int k,
                       const ProtocolOptions& opt, bool log_training) {
  FoldVideos f;
  f.k = k;
  for (int o = 0; o < 4; ++o)
    if (o != k) f.training_folds.push_back(o);
  f.training = learning::training_videos(data, folds, f.training_folds, opt.train.include_cvfold,
                                         log_training ? opt.train.log : nullptr);
  for (const auto& id : folds.folds[k].test()) {
    if (const auto* v = data.find(id))
      f.test.push_back(v);
    else if (opt.train.log)
      *opt.train.log << "  fold " << k + 1 << ": test video " << id << " is not in " << data.source
                     << ", skipped\n";
  }
  if (f.training.ssvm.empty() || f.test.empty())
    throw std::runtime_error(data.source + ": fold " + std::to_string(k + 1) +
                             " has no training or no test videos in this features folder");
  return f;
}

// A row's output for the test videos of one fold.
struct Predictions {
  std::vector<mrf::Labeling> labels;
  std::vector<int> activity;
};

int most_frequent(const std::vector<long>& counts) {
  return static_cast<int>(std::max_element(counts.begin(), counts.end()) - counts.begin());
}

// The high-level accuracy on `test` of an activity SVM trained on the predictions for the training
// and held-out videos together (the SSVM's own training videos are labelled almost cleanly).
double activity_trained_on_all(const learning::MrfModel& model, const std::vector<const Video*>& train,
                               const std::vector<const Video*>& held_out,
                               const std::vector<const Video*>& test,
                               const std::vector<mrf::Labeling>& test_labels,
                               const ProtocolOptions& opt) {
  std::vector<const Video*> all = train;
  all.insert(all.end(), held_out.begin(), held_out.end());
  const auto labels = learning::label_videos(model, all, opt.train.engine, opt.train.jobs);
  std::vector<learning::ActivityExample> examples;
  for (std::size_t i = 0; i < all.size(); ++i)
    if (all[i]->activity >= 0)
      examples.push_back({labels[i].sub_activity, labels[i].affordance, all[i]->occlusion,
                          all[i]->activity, all[i]->subject});
  if (examples.empty()) return -1;
  const auto clf = learning::train_activity_classifier(examples, examples);
  int right = 0, total = 0;
  for (std::size_t j = 0; j < test.size(); ++j)
    if (test[j]->activity >= 0) {
      ++total;
      right += clf.classify(test_labels[j].sub_activity, test_labels[j].affordance,
                            test[j]->occlusion) == test[j]->activity;
    }
  return total ? static_cast<double>(right) / total : -1;
}

// FoldResult::high_level_truth_reference: the activity rows of options.activity with true labels
// (the training subjects' videos for the cross-subject and truth rows, their cvfold videos for the
// cvfold rows), scored on the test subject's true labels. Labels are those of the row's node kinds.
double truth_reference(const dataset::Dataset& data, const dataset::Folds& folds, const FoldVideos& f,
                       const mrf::ModelOptions& variant, ActivityTraining training) {
  const auto example = [&](const Video& v) {
    const auto y = mrf::truth_of(v, variant);
    return learning::ActivityExample{y.sub_activity, y.affordance, v.occlusion, v.activity, v.subject};
  };
  const auto truth = learning::truth_examples(data, folds, f.training_folds, variant);
  std::vector<learning::ActivityExample> held_out;
  for (const auto* v : f.training.held_out)
    if (v->activity >= 0) held_out.push_back(example(*v));
  if (truth.empty() || (training != ActivityTraining::CrossSubject && held_out.empty())) return -1;
  const auto clf = learning::train_activity(training, truth, held_out, truth);
  int right = 0, total = 0;
  for (const auto* v : f.test)
    if (v->activity >= 0) {
      const auto e = example(*v);
      ++total;
      right += clf.classify(e.sub_activity, e.affordance, e.occlusion) == v->activity;
    }
  return total ? static_cast<double>(right) / total : -1;
}

// The tuned per-node SVMs of the nodes_only_tuned row, keyed by their training set (a bit per
// fold), trained on first use and shared by the outer folds, as InnerModels does for SSVMs (the
// cross-subject ones train on the fold files of their two subjects). No model files are written
// for this row: `afford label` reads structured-SVM models only.
class NodeClassifierCache {
 public:
  NodeClassifierCache(const dataset::Dataset& data, const dataset::Folds& folds, int jobs)
      : data_(data), folds_(folds) {
    options_.jobs = jobs;
  }
  const learning::NodeClassifiers& get(const std::vector<const Video*>& train, unsigned key) {
    auto it = trained_.find(key);
    if (it == trained_.end())
      it = trained_.emplace(key, learning::train_node_classifiers(train, data_.layout, options_)).first;
    return it->second;
  }
  // Fold j's activity examples labelled by the classifiers of the other folds of `training`.
  std::vector<learning::ActivityExample> cross_subject(const std::vector<int>& training) {
    std::vector<learning::ActivityExample> out;
    for (int j : training) {
      std::vector<const Video*> train;
      unsigned key = 0;
      for (int o : training)
        if (o != j) {
          key |= 1u << o;
          for (const auto& id : folds_.folds[o].fold)
            if (const auto* v = data_.find(id)) train.push_back(v);
        }
      const auto& clf = get(train, key);
      for (const auto* v : learning::subject_videos(data_, folds_, j))
        out.push_back(example(clf, *v));
    }
    return out;
  }
  const dataset::Dataset& data() const { return data_; }
  const dataset::Folds& folds() const { return folds_; }
  learning::ActivityExample example(const learning::NodeClassifiers& clf, const Video& v) const {
    const auto y = learning::label_with_node_classifiers(clf, v, data_.layout);
    return {y.sub_activity, y.affordance, v.occlusion, v.activity, v.subject};
  }

 private:
  const dataset::Dataset& data_;
  const dataset::Folds& folds_;
  learning::NodeClassifierOptions options_;
  std::map<unsigned, learning::NodeClassifiers> trained_;
};

Predictions predict_max_class(const FoldVideos& f) {
  std::vector<long> aff(dataset::kNumAffordances, 0), sub(dataset::kNumSubActivities, 0),
      act(dataset::kNumActivities, 0);
  for (const auto* v : f.training.ssvm) {
    for (const auto& s : v->segments) {
      if (s.sub_activity >= 0) ++sub[s.sub_activity];
      for (int o = 0; o < v->num_objects; ++o)
        if (s.affordances[o] >= 0) ++aff[s.affordances[o]];
    }
  }
  // The high-level baseline counts all training-subject videos (fold and cvfold files): the
  // high-level classifier of the other rows is trained on the cvfold ones.
  for (const auto* list : {&f.training.ssvm, &f.training.held_out})
    for (const auto* v : *list)
      if (v->activity >= 0) ++act[v->activity];
  const int a = most_frequent(aff), s = most_frequent(sub);
  Predictions p;
  for (const auto* v : f.test) {
    auto y = learning::complete_labeling(*v, {});
    std::fill(y.sub_activity.begin(), y.sub_activity.end(), s);
    for (auto& seg : y.affordance) std::fill(seg.begin(), seg.end(), a);
    p.labels.push_back(std::move(y));
    p.activity.push_back(most_frequent(act));
  }
  return p;
}

Predictions predict_node_classifiers(const FoldVideos& f, NodeClassifierCache& cache,
                                     const dataset::FeatureLayout& layout, const ProtocolOptions& opt,
                                     FoldResult& fr) {
  unsigned key = 0;
  for (int o : f.training_folds) key |= 1u << o;
  // The cache is keyed by the training folds' fold files; --train-set all adds the cvfold ones.
  if (opt.train.include_cvfold) key |= 1u << 8;
  const auto& clf = cache.get(f.training.ssvm, key);
  fr.node_C = {clf.sub_activity_C, clf.affordance_C};
  fr.converged = clf.converged;
  Predictions p;
  for (const auto* v : f.test)
    p.labels.push_back(learning::complete_labeling(*v, learning::label_with_node_classifiers(clf, *v, layout)));
  std::vector<learning::ActivityExample> cvfold, cross;
  if (opt.train.activity != ActivityTraining::CrossSubject)
    for (const auto* v : f.training.held_out)
      if (v->activity >= 0) cvfold.push_back(cache.example(clf, *v));
  if (learning::uses_cross_subject_rows(opt.train.activity)) cross = cache.cross_subject(f.training_folds);
  std::vector<learning::ActivityExample> truth;
  if (opt.train.activity == ActivityTraining::TruthAndCvFold)
    truth = learning::truth_examples(cache.data(), cache.folds(), f.training_folds, mrf::ModelOptions::nodes_only());
  const auto activity = learning::train_activity(opt.train.activity, cross, cvfold, truth);
  fr.activity_C = activity.C;
  fr.activity_features = activity.features.describe();
  for (std::size_t i = 0; i < f.test.size(); ++i)
    p.activity.push_back(activity.classify(p.labels[i].sub_activity, p.labels[i].affordance, f.test[i]->occlusion));
  return p;
}

Predictions predict_structured(const dataset::Dataset& data, const dataset::Folds& folds,
                               const RowSpec& row, const FoldVideos& f, learning::InnerModels& inner,
                               const ProtocolOptions& opt, FoldResult& fr) {
  const auto model = learning::train_model(data, folds, f.training_folds, row.options, opt.train,
                                           opt.segmentation, &inner);
  fr.iterations = model.iterations;
  fr.converged = model.converged;
  if (model.activity) {
    fr.activity_C = model.activity->C;
    fr.activity_features = model.activity->features.describe();
  }
  Predictions p;
  p.labels = learning::label_videos(model, f.test, opt.train.engine, opt.train.jobs);
  for (std::size_t i = 0; i < f.test.size(); ++i)
    p.activity.push_back(learning::classify_activity(model, *f.test[i], p.labels[i]));
  if (opt.compare_activity_training)
    fr.high_level_all_training =
        activity_trained_on_all(model, f.training.ssvm, f.training.held_out, f.test, p.labels, opt);
  if (!opt.models_dir.empty()) {
    std::filesystem::create_directories(opt.models_dir);
    learning::save_model(model, opt.models_dir / (row.key + "_fold" + std::to_string(f.k + 1) + ".model"));
  }
  return p;
}

// Confusion matrices and scores of the tasks the row predicts, on the test subject.
void score_fold(const std::vector<const Video*>& test, const Predictions& p, const mrf::ModelOptions& tasks,
           FoldResult& fr) {
  fr.confusion = {ConfusionMatrix(dataset::kNumAffordances),
                  ConfusionMatrix(dataset::kNumSubActivities),
                  ConfusionMatrix(dataset::kNumActivities)};
  std::array<SegmentalCounts, 3> seg{};
  for (std::size_t j = 0; j < test.size(); ++j) {
    const Video& v = *test[j];
    const auto& y = p.labels[j];
    const auto truth = mrf::truth_of(v);
    for (std::size_t s = 0; s < v.segments.size(); ++s) {
      fr.confusion[kSubActivity].add(truth.sub_activity[s], y.sub_activity[s]);
      for (int o = 0; o < v.num_objects; ++o)
        fr.confusion[kAffordance].add(truth.affordance[s][o], y.affordance[s][o]);
    }
    for (int t = 0; t < 3; ++t)
      add_segmental(seg[t], truth.sub_activity, y.sub_activity, kSegmentalOverlaps[t]);
    if (v.activity >= 0) fr.confusion[kHighLevel].add(v.activity, p.activity[j]);
  }
  if (tasks.object_nodes)
    fr.scores[kAffordance] = score(fr.confusion[kAffordance], MacroAverage::ClassesWithTruth);
  if (tasks.sub_activity_nodes) {
    fr.scores[kSubActivity] = score(fr.confusion[kSubActivity], MacroAverage::AllClasses);
    for (int t = 0; t < 3; ++t) fr.segmental_f1[t] = seg[t].f1();
  }
  fr.scores[kHighLevel] = score(fr.confusion[kHighLevel], MacroAverage::AllClasses);
}

void log_fold(std::ostream& log, const RowSpec& row, const FoldVideos& f, const FoldResult& fr) {
  log << "  " << row.name << ", fold " << f.k + 1 << " (subject " << fr.subject << "): ";
  for (int t = 0; t < 3; ++t)
    if (fr.scores[t]) log << kTaskNames[t] << " " << 100.0 * fr.scores[t]->micro_p << "  ";
  switch (row.method) {
    case Method::NodeClassifiers:
      log << "[C " << fr.node_C[0] << " sub-activity, " << fr.node_C[1] << " affordance (leave-one-subject-out)"
          << (fr.converged ? "" : ", NOT converged") << ", activity C " << fr.activity_C << " on "
          << fr.activity_features << ", " << fr.train_seconds << " s]";
      break;
    case Method::StructuredSvm:
      log << "[" << fr.iterations << " SSVM iterations" << (fr.converged ? "" : ", NOT converged")
          << ", activity C " << fr.activity_C << " on " << fr.activity_features << ", "
          << fr.train_seconds << " s]";
      break;
    case Method::MaxClass:
      break;
  }
  if (fr.high_level_truth_reference >= 0)
    log << " [high-level from the true labels (reference): " << 100.0 * fr.high_level_truth_reference << "]";
  if (fr.high_level_all_training >= 0)
    log << " [high-level with the activity SVM trained on all "
        << f.training.ssvm.size() + f.training.held_out.size()
        << " training-subject videos: " << 100.0 * fr.high_level_all_training << "]";
  log << "\n" << std::flush;
}

}  // namespace

std::vector<RowSpec> paper_rows() {
  using O = mrf::ModelOptions;
  return {{"max class", "max_class", Method::MaxClass, O::full(), {}},
          {"SVM multiclass (nodes only)", "nodes_only", Method::StructuredSvm, O::nodes_only(), {}},
          {"SVM multiclass, C tuned (nodes only)", "nodes_only_tuned", Method::NodeClassifiers, O::nodes_only(), {}},
          {"object only", "object_only", Method::StructuredSvm, O::object_only(), {}},
          {"sub-activity only", "sub_activity_only", Method::StructuredSvm, O::sub_activity_only(), {}},
          {"no temporal interactions", "no_temporal", Method::StructuredSvm, O::no_temporal(), {}},
          {"no object interactions", "no_object_object", Method::StructuredSvm, O::no_object_object(), {}},
          {"full model", "full", Method::StructuredSvm, O::full(), {}}};
}

std::vector<RowSpec> beyond_paper_rows() {
  // The authors' QPBO oracle solves a relaxation without sum-to-one, so the SSVM learns to
  // separate fractional labelings that test-time MAP never returns; the exact engine gives the
  // loss-augmented MAP itself (measured in src/afford_evaluation/RESULTS.md).
  // The paper's fold SSVMs train on the 63 videos of their fold files; the training subjects'
  // other 30 (cvfold) only feed the activity SVM. With the activity SVM's rows taken from the
  // cross-subject SSVMs (the default), the SSVMs may learn from all 93.
  return {{"full model, exact oracle", "full_exact", Method::StructuredSvm, mrf::ModelOptions::full(), "exact"},
          {"full model, exact oracle, all training videos", "full_exact_all", Method::StructuredSvm,
           mrf::ModelOptions::full(), "exact", true}};
}

std::vector<RowSpec> select_rows(const std::string& list) {
  if (list.empty() || list == "all") return paper_rows();
  auto all = paper_rows();
  for (auto& r : beyond_paper_rows()) all.push_back(std::move(r));
  std::vector<RowSpec> out;
  std::size_t start = 0;
  while (start <= list.size()) {
    const auto end = std::min(list.find(',', start), list.size());
    const auto key = list.substr(start, end - start);
    auto it = std::find_if(all.begin(), all.end(), [&](const RowSpec& r) { return r.key == key; });
    if (it == all.end()) {
      std::string known;
      for (const auto& r : all) known += (known.empty() ? "" : ", ") + r.key;
      throw std::invalid_argument("unknown row '" + key + "' (known: all, " + known + ")");
    }
    out.push_back(*it);
    start = end + 1;
  }
  return out;
}

RowResult evaluate_row(const dataset::Dataset& data, const dataset::Folds& folds,
                       const RowSpec& row, const ProtocolOptions& given) {
  ProtocolOptions opt = given;
  if (!row.oracle.empty()) opt.train.ssvm.oracle = row.oracle;
  if (row.all_training_videos) opt.train.include_cvfold = true;
  RowResult result;
  result.name = row.name;
  result.key = row.key;
  learning::InnerModels inner(data, folds, row.options, opt.train, opt.segmentation);
  NodeClassifierCache node_classifiers(data, folds, opt.train.jobs);
  if (opt.only_fold < -1 || opt.only_fold > 3)
    throw std::invalid_argument("fold index " + std::to_string(opt.only_fold) + " is not 0..3");
  for (int k = 0; k < 4; ++k) {
    if (opt.only_fold >= 0 && k != opt.only_fold) continue;
    // train_model reports the training videos it skips itself.
    const auto f = fold_videos(data, folds, k, opt, row.method != Method::StructuredSvm);
    FoldResult fr;
    fr.subject = folds.folds[k].subject;
    const auto t0 = std::chrono::steady_clock::now();
    Predictions p;
    switch (row.method) {
      case Method::MaxClass: p = predict_max_class(f); break;
      case Method::NodeClassifiers: p = predict_node_classifiers(f, node_classifiers, data.layout, opt, fr); break;
      case Method::StructuredSvm: p = predict_structured(data, folds, row, f, inner, opt, fr); break;
    }
    fr.train_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (row.method != Method::MaxClass)
      fr.high_level_truth_reference = truth_reference(data, folds, f, row.options, opt.train.activity);
    score_fold(f.test, p, row.options, fr);
    if (opt.train.log) log_fold(*opt.train.log, row, f, fr);
    result.folds.push_back(std::move(fr));
  }
  return result;
}

}  // namespace afford::evaluation
