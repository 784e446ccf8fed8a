#include "afford_learning/model/node_classifier.hpp"

#include <set>
#include <stdexcept>
#include <string>

#include "afford_dataset/labels.hpp"

namespace afford::learning {
namespace {

// One task's examples: dense 0/1 feature rows, labels, and the subject of each row.
struct Examples {
  std::vector<std::vector<double>> x;
  std::vector<int> y, subject;
};

std::vector<double> dense(const dataset::SparseBits& bits, int size) {
  std::vector<double> x(size, 0.0);
  for (auto b : bits) x.at(b) = 1.0;
  return x;
}

Examples sub_activity_examples(const std::vector<const dataset::Video*>& videos, int size) {
  Examples e;
  for (const auto* v : videos)
    for (const auto& s : v->segments)
      if (s.sub_activity >= 0) {
        e.x.push_back(dense(s.sub_activity_node, size));
        e.y.push_back(s.sub_activity);
        e.subject.push_back(v->subject);
      }
  return e;
}

Examples affordance_examples(const std::vector<const dataset::Video*>& videos, int size) {
  Examples e;
  for (const auto* v : videos)
    for (const auto& s : v->segments)
      for (int o = 0; o < v->num_objects; ++o)
        if (s.affordances[o] >= 0) {
          e.x.push_back(dense(s.object_node[o], size));
          e.y.push_back(s.affordances[o]);
          e.subject.push_back(v->subject);
        }
  return e;
}

LinearMulticlass train(const Examples& e, const std::vector<char>& use, int classes, double C,
                       const NodeClassifierOptions& o, bool& converged) {
  std::vector<std::vector<double>> x;
  std::vector<int> y;
  for (std::size_t i = 0; i < e.x.size(); ++i)
    if (use[i]) {
      x.push_back(e.x[i]);
      y.push_back(e.y[i]);
    }
  CuttingPlaneOptions cp;
  cp.C = C;
  cp.epsilon = o.epsilon;
  cp.jobs = o.jobs;
  cp.max_iterations = o.max_iterations;
  bool done = false;
  auto clf = train_multiclass(x, y, classes, cp, true, &done);
  converged = converged && done;
  return clf;
}

// C by leave-one-subject-out accuracy (ties to the smaller C), then the classifier on all rows.
LinearMulticlass tune_and_train(const Examples& e, int classes, const NodeClassifierOptions& o,
                                const char* task, double& chosen_C, double& validation,
                                bool& converged) {
  if (e.x.empty()) throw std::invalid_argument(std::string("node classifier: no labelled ") + task + " node");
  if (o.C_grid.empty()) throw std::invalid_argument("node classifier: empty C grid");
  const std::set<int> subjects(e.subject.begin(), e.subject.end());
  if (subjects.size() < 2)
    throw std::invalid_argument(std::string("node classifier: the ") + task +
                                " examples come from fewer than two subjects: no C can be validated");
  double best = -1;
  for (double C : o.C_grid) {
    long right = 0;
    for (int held : subjects) {
      std::vector<char> use(e.x.size());
      for (std::size_t i = 0; i < e.x.size(); ++i) use[i] = e.subject[i] != held;
      const auto clf = train(e, use, classes, C, o, converged);
      for (std::size_t i = 0; i < e.x.size(); ++i)
        if (!use[i]) right += clf.predict(e.x[i]) == e.y[i];
    }
    const double accuracy = 100.0 * right / e.x.size();
    if (accuracy > best) {
      best = accuracy;
      chosen_C = C;
    }
  }
  validation = best;
  return train(e, std::vector<char>(e.x.size(), 1), classes, chosen_C, o, converged);
}

}  // namespace

NodeClassifiers train_node_classifiers(const std::vector<const dataset::Video*>& train,
                                       const dataset::FeatureLayout& layout,
                                       const NodeClassifierOptions& options) {
  NodeClassifiers c;
  c.sub_activity = tune_and_train(sub_activity_examples(train, layout.sub_activity_node),
                                  dataset::kNumSubActivities, options, "sub-activity",
                                  c.sub_activity_C, c.sub_activity_validation, c.converged);
  c.affordance = tune_and_train(affordance_examples(train, layout.object_node),
                                dataset::kNumAffordances, options, "object",
                                c.affordance_C, c.affordance_validation, c.converged);
  return c;
}

mrf::Labeling label_with_node_classifiers(const NodeClassifiers& c, const dataset::Video& v,
                                          const dataset::FeatureLayout& layout) {
  mrf::Labeling y;
  y.sub_activity.resize(v.segments.size());
  y.affordance.resize(v.segments.size());
  for (std::size_t s = 0; s < v.segments.size(); ++s) {
    const auto& seg = v.segments[s];
    y.sub_activity[s] = c.sub_activity.predict(dense(seg.sub_activity_node, layout.sub_activity_node));
    y.affordance[s].assign(v.num_objects, dataset::kUnlabeled);
    for (int o = 0; o < v.num_objects; ++o)
      y.affordance[s][o] = c.affordance.predict(dense(seg.object_node[o], layout.object_node));
  }
  return y;
}

}  // namespace afford::learning
