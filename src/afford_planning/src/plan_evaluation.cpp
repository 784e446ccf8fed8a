#include "afford_planning/plan_evaluation.hpp"

#include <algorithm>
#include <map>
#include <set>
#include <stdexcept>

#include "afford_learning/model/activity_classifier.hpp"
#include "afford_learning/model/model_training.hpp"

namespace afford::planning {

namespace {

AffordanceTally tally_of(const std::vector<std::vector<int>>& per_segment, int slot) {
  AffordanceTally t;
  for (const auto& segment : per_segment) {
    if (slot >= static_cast<int>(segment.size())) continue;
    const int a = segment[slot];
    if (a < 0 || a >= dataset::kNumAffordances) continue;  // no label (model without object nodes)
    ++t.segments[a];
    ++t.total;
  }
  t.videos = t.total > 0 ? 1 : 0;
  return t;
}

std::vector<std::vector<int>> true_affordances(const dataset::Video& v) {
  std::vector<std::vector<int>> out;
  for (const auto& s : v.segments) out.push_back(s.affordances);
  return out;
}

std::string type_key(int subject, const std::string& type) {
  return "subject" + std::to_string(subject) + "/" + type;
}

// Each instance is one observation of its object: (video, slot), so two objects of one type in
// one video (stacking three bowls) are two observations of "the bowl".
std::string observation(const std::string& video_id, int slot) {
  return video_id + "#" + std::to_string(slot);
}

void record_slot(AffordanceMemory& memory, const std::string& key, const std::string& obs,
                 const std::vector<std::vector<int>>& per_segment, int slot) {
  for (std::size_t s = 0; s < per_segment.size(); ++s) {
    if (slot >= static_cast<int>(per_segment[s].size())) continue;
    const int a = per_segment[s][slot];
    if (a >= 0 && a < dataset::kNumAffordances) memory.record(key, obs, static_cast<int>(s), a);
  }
}

}  // namespace

AffordanceTally tally_slot(const mrf::Labeling& labels, int slot) {
  return tally_of(labels.affordance, slot);
}

std::vector<std::string> check_object_slots(const std::vector<const dataset::Video*>& videos,
                                            const dataset::LabelSet& annotations) {
  std::vector<std::string> problems;
  for (const auto* v : videos) {
    const auto* lv = annotations.find(v->id);
    if (!lv) {
      problems.push_back("video " + v->id + ": not in the annotations");
      continue;
    }
    if (static_cast<int>(lv->object_types.size()) != v->num_objects) {
      problems.push_back("video " + v->id + ": " + std::to_string(v->num_objects) +
                         " objects in the features, " + std::to_string(lv->object_types.size()) +
                         " in activityLabel.txt");
      continue;
    }
    if (v->segments.size() > lv->segments.size()) {
      problems.push_back("video " + v->id + ": " + std::to_string(v->segments.size()) +
                         " segments in the features, " + std::to_string(lv->segments.size()) +
                         " in labeling.txt");
      continue;
    }
    for (std::size_t s = 0; s < v->segments.size(); ++s) {
      const auto& fs = v->segments[s];
      const auto& ls = lv->segments[s];
      if (fs.sub_activity != ls.sub_activity)
        problems.push_back("video " + v->id + " segment " + std::to_string(s + 1) +
                           ": sub-activity differs from labeling.txt");
      for (int k = 0; k < v->num_objects; ++k)
        if (k >= static_cast<int>(ls.affordances.size()) || fs.affordances[k] != ls.affordances[k])
          problems.push_back("video " + v->id + " segment " + std::to_string(s + 1) + ": object " +
                             std::to_string(k + 1) + " (" + lv->object_types[k] +
                             ") has another affordance than labeling.txt column " +
                             std::to_string(k + 1));
    }
  }
  return problems;
}

namespace {

std::vector<std::vector<const dataset::Video*>> checked_test_videos(
    const dataset::Dataset& data, const dataset::Folds& folds, const dataset::LabelSet& annotations,
    const std::vector<learning::MrfModel>& models) {
  if (models.size() != folds.folds.size())
    throw std::invalid_argument("planning evaluation: " + std::to_string(models.size()) +
                                " models for " + std::to_string(folds.folds.size()) + " folds");
  // Every check before any labeling, which takes a while.
  std::vector<std::vector<const dataset::Video*>> tests(folds.folds.size());
  for (std::size_t k = 0; k < folds.folds.size(); ++k) {
    const auto& model = models[k];
    const std::set<std::string> trained(model.training_videos.begin(), model.training_videos.end());
    for (const auto& id : folds.folds[k].test()) {
      const auto* v = data.find(id);
      if (!v)
        throw std::invalid_argument("planning evaluation: fold " + std::to_string(k + 1) +
                                    " test video " + id + " is not in " + data.source);
      if (!annotations.find(id))
        throw std::invalid_argument("planning evaluation: test video " + id +
                                    " is not in the annotations");
      if (trained.count(id))
        throw std::invalid_argument("planning evaluation: the fold " + std::to_string(k + 1) +
                                    " model was trained on its test video " + id);
      tests[k].push_back(v);
    }
  }
  for (std::size_t k = 0; k < folds.folds.size(); ++k)
    learning::check_fits(models[k], data, "fold " + std::to_string(k + 1) + " model");
  return tests;
}

std::vector<double> activity_scores(const learning::MrfModel& model, const mrf::Labeling& labels,
                                    const std::vector<double>& occlusion) {
  if (!model.activity) return {};
  return model.activity->svm.scores(learning::activity_features(
      labels.sub_activity, labels.affordance, occlusion, model.activity->features));
}

}  // namespace

std::vector<ObservedVideo> observe_test_subjects(const dataset::Dataset& data,
                                                 const dataset::Folds& folds,
                                                 const dataset::LabelSet& annotations,
                                                 const std::vector<learning::MrfModel>& models,
                                                 int jobs) {
  const auto tests = checked_test_videos(data, folds, annotations, models);
  std::vector<ObservedVideo> out;
  for (std::size_t k = 0; k < folds.folds.size(); ++k) {
    const auto& model = models[k];
    const auto& test = tests[k];
    auto labels = learning::label_videos(model, test, "exact", jobs);
    for (std::size_t i = 0; i < test.size(); ++i) {
      ObservedVideo o;
      o.video = test[i];
      o.object_types = annotations.find(test[i]->id)->object_types;
      o.predicted = std::move(labels[i]);
      o.activity_scores = activity_scores(model, o.predicted, test[i]->occlusion);
      out.push_back(std::move(o));
    }
  }
  return out;
}

std::vector<OnlineDecision> decide_online(const dataset::Dataset& data, const dataset::Folds& folds,
                                          const dataset::LabelSet& annotations,
                                          const std::vector<learning::MrfModel>& models,
                                          const DecisionOptions& options, int jobs) {
  const auto tests = checked_test_videos(data, folds, annotations, models);
  std::vector<OnlineDecision> out;
  for (std::size_t k = 0; k < folds.folds.size(); ++k) {
    const auto& model = models[k];
    // Every prefix of every test video, as a video of its own.
    std::vector<dataset::Video> prefixes;
    for (const auto* v : tests[k])
      for (std::size_t s = 1; s <= v->segments.size(); ++s) {
        dataset::Video p;
        p.id = v->id;
        p.subject = v->subject;
        p.activity = v->activity;
        p.num_objects = v->num_objects;
        p.segments.assign(v->segments.begin(), v->segments.begin() + s);
        p.temporal.assign(v->temporal.begin(), v->temporal.begin() + (s - 1));
        if (s == v->segments.size()) p.occlusion = v->occlusion;
        prefixes.push_back(std::move(p));
      }
    std::vector<const dataset::Video*> pointers;
    for (const auto& p : prefixes) pointers.push_back(&p);
    const auto labels = learning::label_videos(model, pointers, "exact", jobs);
    std::size_t at = 0;
    for (const auto* v : tests[k]) {
      const auto& types = annotations.find(v->id)->object_types;
      OnlineDecision d;
      d.video_id = v->id;
      d.subject = v->subject;
      d.activity = v->activity;
      d.expected = response_to(v->activity);
      d.segments = static_cast<int>(v->segments.size());
      for (int s = 1; s <= d.segments; ++s, ++at) {
        std::vector<ObjectView> objects;
        for (int o = 0; o < v->num_objects && o < static_cast<int>(types.size()); ++o)
          objects.push_back({static_cast<std::uint32_t>(o), types[o], tally_slot(labels[at], o)});
        const auto p = plan({activity_scores(model, labels[at], prefixes[at].occlusion), s,
                             s == d.segments},
                            objects, options);
        if (!p.act) continue;
        if (p.task == d.expected && !d.first_act) d.first_act = s;
        if (p.task != d.expected && !d.wrong_act) d.wrong_act = s;
      }
      out.push_back(d);
    }
  }
  return out;
}

PlanningEvaluation evaluate_planning(const std::vector<ObservedVideo>& videos,
                                     const DecisionOptions& options) {
  // Every observation of each (subject, object type), predicted and true.
  AffordanceMemory predicted, truth;
  for (const auto& o : videos) {
    const auto& v = *o.video;
    const auto true_labels = true_affordances(v);
    for (int k = 0; k < v.num_objects; ++k) {
      if (k >= static_cast<int>(o.object_types.size()))
        throw std::invalid_argument("planning evaluation: video " + v.id + " has " +
                                    std::to_string(v.num_objects) + " objects but " +
                                    std::to_string(o.object_types.size()) + " object types");
      const auto key = type_key(v.subject, o.object_types[k]);
      record_slot(predicted, key, observation(v.id, k), o.predicted.affordance, k);
      record_slot(truth, key, observation(v.id, k), true_labels, k);
    }
  }
  // Videos per (subject, type), for the record.
  std::map<std::string, std::set<std::string>> videos_of;
  for (const auto& o : videos)
    for (int k = 0; k < o.video->num_objects; ++k)
      videos_of[type_key(o.video->subject, o.object_types[k])].insert(o.video->id);

  PlanningEvaluation e;
  for (const auto& o : videos) {
    const auto& v = *o.video;
    const auto true_labels = true_affordances(v);
    std::vector<ObjectView> objects;
    for (int k = 0; k < v.num_objects; ++k) {
      const auto key = type_key(v.subject, o.object_types[k]);
      InstanceResult r;
      r.video_id = v.id;
      r.subject = v.subject;
      r.activity = v.activity;
      r.slot = k;
      r.object_type = o.object_types[k];
      r.truth_video = constraint_of(tally_of(true_labels, k));
      r.truth_object = constraint_of(truth.tally(key));
      const auto single = tally_slot(o.predicted, k);
      r.single = constraint_of(single);
      r.multi = constraint_of(predicted.tally(key));
      r.multi_videos = static_cast<int>(videos_of[key].size());
      e.instances.push_back(r);
      objects.push_back({static_cast<std::uint32_t>(k), o.object_types[k], single});
    }
    VideoDecision d;
    d.video_id = v.id;
    d.subject = v.subject;
    d.activity = v.activity;
    d.expected = response_to(v.activity);
    d.plan = plan({o.activity_scores, static_cast<int>(v.segments.size()), true}, objects, options);
    e.videos.push_back(std::move(d));
  }
  return e;
}

std::vector<ManipulationRow> manipulation_table(const PlanningEvaluation& e, TruthScope scope) {
  std::map<int, ManipulationRow> rows;
  ManipulationRow all;
  auto count = [](Accuracy& a, bool right) {
    ++a.instances;
    a.right += right;
  };
  for (const auto& r : e.instances) {
    const Constraint& t = scope == TruthScope::Object ? r.truth_object : r.truth_video;
    for (ManipulationRow* row : {&rows[r.subject], &all}) {
      count(row->movement_single, r.single.movable == t.movable);
      count(row->movement_multi, r.multi.movable == t.movable);
      if (!t.movable) continue;  // the paper counts constrained movement over movable objects
      count(row->constrained_single, r.single.keep_upright == t.keep_upright);
      count(row->constrained_multi, r.multi.keep_upright == t.keep_upright);
    }
  }
  std::vector<ManipulationRow> out;
  for (auto& [subject, row] : rows) {
    row.subject = subject;
    out.push_back(row);
  }
  all.subject = 0;
  out.push_back(all);
  return out;
}

std::vector<TaskRow> task_table(const PlanningEvaluation& e) {
  std::vector<TaskRow> rows(dataset::kNumActivities);
  for (int a = 0; a < dataset::kNumActivities; ++a) {
    rows[a].activity = a;
    rows[a].expected = response_to(a);
  }
  for (const auto& d : e.videos) {
    if (d.activity < 0 || d.activity >= dataset::kNumActivities) continue;
    auto& row = rows[d.activity];
    ++row.videos;
    ++row.chosen[static_cast<int>(d.plan.task)];
    if (d.plan.task == d.expected) {
      ++row.expected_chosen;
      row.acted += d.plan.act;
    } else {
      row.wrong_acts += d.plan.act;
    }
  }
  return rows;
}

}  // namespace afford::planning
