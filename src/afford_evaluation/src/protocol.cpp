#include "afford_evaluation/protocol.hpp"

#include <algorithm>
#include <chrono>
#include <map>
#include <memory>
#include <stdexcept>

#include "afford_dataset/labels.hpp"
#include "afford_learning/model_file.hpp"
#include "afford_learning/activity_classifier.hpp"
#include "afford_learning/model_training.hpp"
#include "afford_learning/node_classifier.hpp"

namespace afford::evaluation {
namespace {

using dataset::Video;

std::vector<const Video*> lookup(const dataset::Dataset& data, const std::vector<std::string>& ids,
                                 std::ostream* log, const char* what, int fold) {
  std::vector<const Video*> out;
  for (const auto& id : ids) {
    if (const auto* v = data.find(id))
      out.push_back(v);
    else if (log)
      *log << "  fold " << fold << ": " << what << " video " << id << " is not in " << data.source
           << ", skipped\n";
  }
  return out;
}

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
  const auto labels = learning::label_videos(model, all, opt.engine, opt.jobs);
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
      for (const auto* v : subject_videos(data_, folds_, j))
        out.push_back(example(clf, *v));
    }
    return out;
  }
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

}  // namespace

std::vector<RowSpec> paper_rows() {
  using O = mrf::ModelOptions;
  return {{"max class", "max_class", true, O::full()},
          {"SVM multiclass (nodes only)", "nodes_only", false, O::nodes_only()},
          {"SVM multiclass, C tuned (nodes only)", "nodes_only_tuned", false, O::nodes_only(), true},
          {"object only", "object_only", false, O::object_only()},
          {"sub-activity only", "sub_activity_only", false, O::sub_activity_only()},
          {"no temporal interactions", "no_temporal", false, O::no_temporal()},
          {"no object interactions", "no_object_object", false, O::no_object_object()},
          {"full model", "full", false, O::full()}};
}

std::vector<RowSpec> select_rows(const std::string& list) {
  const auto all = paper_rows();
  if (list.empty() || list == "all") return all;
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
                       const RowSpec& row, const ProtocolOptions& opt) {
  RowResult result;
  result.name = row.name;
  result.key = row.key;
  learning::TrainOptions to;
  to.C = opt.C;
  to.epsilon = opt.epsilon;
  to.oracle = opt.oracle;
  to.engine = opt.engine;
  to.max_iterations = opt.max_iterations;
  to.cache_size = opt.cache_size;
  to.jobs = opt.jobs;
  to.progress = opt.ssvm_progress ? opt.log : nullptr;

  InnerModels inner(data, folds, row.options, to, opt.segmentation,
                    opt.train_on_all_training_subject_videos, opt.log);
  NodeClassifierCache node_classifiers(data, folds, opt.jobs);
  for (int k = 0; k < 4; ++k) {
    const auto& fold = folds.folds[k];
    auto train_ids = fold.train;
    if (opt.train_on_all_training_subject_videos)
      train_ids.insert(train_ids.end(), fold.held_out.begin(), fold.held_out.end());
    const auto train = lookup(data, train_ids, opt.log, "training", k + 1);
    const auto held_out = lookup(data, fold.held_out, opt.log, "held-out", k + 1);
    const auto test = lookup(data, fold.test(), opt.log, "test", k + 1);
    if (train.empty() || test.empty())
      throw std::runtime_error(data.source + ": fold " + std::to_string(k + 1) +
                               " has no training or no test videos in this features folder");
    FoldResult fr;
    fr.subject = fold.subject;
    const auto t0 = std::chrono::steady_clock::now();

    std::vector<mrf::Labeling> predicted(test.size());
    std::vector<int> predicted_activity(test.size(), dataset::kUnlabeled);
    if (row.max_class) {
      std::vector<long> aff(dataset::kNumAffordances, 0), sub(dataset::kNumSubActivities, 0),
          act(dataset::kNumActivities, 0);
      for (const auto* v : train) {
        for (const auto& s : v->segments) {
          if (s.sub_activity >= 0) ++sub[s.sub_activity];
          for (int o = 0; o < v->num_objects; ++o)
            if (s.affordances[o] >= 0) ++aff[s.affordances[o]];
        }
      }
      // The high-level baseline counts all training-subject videos (fold and cvfold files): the
      // high-level classifier of the other rows is trained on the cvfold ones.
      for (const auto* list : {&train, &held_out})
        for (const auto* v : *list)
          if (v->activity >= 0) ++act[v->activity];
      const int a = most_frequent(aff), s = most_frequent(sub);
      for (std::size_t i = 0; i < test.size(); ++i) {
        auto y = learning::complete_labeling(*test[i], {});
        std::fill(y.sub_activity.begin(), y.sub_activity.end(), s);
        for (auto& seg : y.affordance) std::fill(seg.begin(), seg.end(), a);
        predicted[i] = std::move(y);
        predicted_activity[i] = most_frequent(act);
      }
    } else if (row.node_classifier) {
      std::vector<int> training_folds;
      unsigned key = 0;
      for (int o = 0; o < 4; ++o)
        if (o != k) {
          training_folds.push_back(o);
          key |= 1u << o;
        }
      // The cache is keyed by the training folds' fold files; --train-set all adds the cvfold ones.
      if (opt.train_on_all_training_subject_videos) key |= 1u << 8;
      const auto& clf = node_classifiers.get(train, key);
      fr.node_C = {clf.sub_activity_C, clf.affordance_C};
      fr.converged = clf.converged;
      for (std::size_t i = 0; i < test.size(); ++i)
        predicted[i] = learning::complete_labeling(*test[i], learning::label_with_node_classifiers(clf, *test[i], data.layout));
      std::vector<learning::ActivityExample> cvfold, cross;
      if (opt.activity_training != ActivityTraining::cross_subject)
        for (const auto* v : held_out)
          if (v->activity >= 0) cvfold.push_back(node_classifiers.example(clf, *v));
      if (opt.activity_training != ActivityTraining::cvfold)
        cross = node_classifiers.cross_subject(training_folds);
      const auto activity = train_activity(opt.activity_training, cross, cvfold);
      fr.activity_C = activity.C;
      fr.activity_features = activity.features.describe();
      for (std::size_t i = 0; i < test.size(); ++i)
        predicted_activity[i] = activity.classify(predicted[i].sub_activity, predicted[i].affordance, test[i]->occlusion);
    } else {
      const bool cvfold_only = opt.activity_training == ActivityTraining::cvfold;
      auto model = learning::train_model(data, train, cvfold_only ? held_out : std::vector<const Video*>{},
                                         row.options, to, opt.segmentation);
      if (!cvfold_only) {
        std::vector<int> training_folds;
        for (int o = 0; o < 4; ++o)
          if (o != k) training_folds.push_back(o);
        std::vector<learning::ActivityExample> cvfold;
        if (opt.activity_training == ActivityTraining::cross_subject_and_cvfold)
          cvfold = labelled_examples(model, held_out, opt.engine, opt.jobs);
        model.activity = train_activity(opt.activity_training, inner, training_folds, cvfold,
                                        opt.engine, opt.jobs);
      }
      fr.iterations = model.iterations;
      fr.converged = model.converged;
      if (model.activity) {
        fr.activity_C = model.activity->C;
        fr.activity_features = model.activity->features.describe();
      }
      predicted = learning::label_videos(model, test, opt.engine, opt.jobs);
      for (std::size_t i = 0; i < test.size(); ++i)
        predicted_activity[i] = learning::classify_activity(model, *test[i], predicted[i]);
      if (opt.compare_activity_training)
        fr.high_level_all_training = activity_trained_on_all(model, train, held_out, test, predicted, opt);
      if (!opt.models_dir.empty()) {
        std::filesystem::create_directories(opt.models_dir);
        learning::save_model(model, opt.models_dir / (row.key + "_fold" + std::to_string(k + 1) + ".model"));
      }
    }
    fr.train_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

    // Scores on the test subject.
    fr.confusion = {ConfusionMatrix(dataset::kNumAffordances),
                    ConfusionMatrix(dataset::kNumSubActivities),
                    ConfusionMatrix(dataset::kNumActivities)};
    std::array<SegmentalCounts, 3> seg{};
    for (std::size_t j = 0; j < test.size(); ++j) {
      const Video& v = *test[j];
      const auto& y = predicted[j];
      const auto truth = mrf::truth_of(v);
      for (std::size_t s = 0; s < v.segments.size(); ++s) {
        fr.confusion[kSubActivity].add(truth.sub_activity[s], y.sub_activity[s]);
        for (int o = 0; o < v.num_objects; ++o)
          fr.confusion[kAffordance].add(truth.affordance[s][o], y.affordance[s][o]);
      }
      for (int t = 0; t < 3; ++t)
        add_segmental(seg[t], truth.sub_activity, y.sub_activity, kSegmentalOverlaps[t]);
      if (v.activity >= 0) fr.confusion[kHighLevel].add(v.activity, predicted_activity[j]);
    }
    if (row.options.object_nodes)
      fr.scores[kAffordance] = score(fr.confusion[kAffordance], MacroAverage::classes_with_truth);
    if (row.options.sub_activity_nodes) {
      fr.scores[kSubActivity] = score(fr.confusion[kSubActivity], MacroAverage::all_classes);
      for (int t = 0; t < 3; ++t) fr.segmental_f1[t] = seg[t].f1();
    }
    fr.scores[kHighLevel] = score(fr.confusion[kHighLevel], MacroAverage::all_classes);

    if (opt.log) {
      *opt.log << "  " << row.name << ", fold " << k + 1 << " (subject " << fold.subject << "): ";
      for (int t = 0; t < 3; ++t)
        if (fr.scores[t]) *opt.log << kTaskNames[t] << " " << 100.0 * fr.scores[t]->micro_p << "  ";
      if (row.node_classifier)
        *opt.log << "[C " << fr.node_C[0] << " sub-activity, " << fr.node_C[1] << " affordance (leave-one-subject-out)"
                 << (fr.converged ? "" : ", NOT converged")
                 << ", activity C " << fr.activity_C << " on " << fr.activity_features << ", " << fr.train_seconds << " s]";
      else if (!row.max_class)
        *opt.log << "[" << fr.iterations << " SSVM iterations"
                 << (fr.converged ? "" : ", NOT converged") << ", activity C " << fr.activity_C << " on " << fr.activity_features
                 << ", " << fr.train_seconds << " s]";
      if (fr.high_level_all_training >= 0)
        *opt.log << " [high-level with the activity SVM trained on all " << train.size() + held_out.size()
                 << " training-subject videos: " << 100.0 * fr.high_level_all_training << "]";
      *opt.log << "\n" << std::flush;
    }
    result.folds.push_back(std::move(fr));
  }
  return result;
}

}  // namespace afford::evaluation
