#include "afford_planning/planner.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace afford::planning {

namespace {

bool one_of(const std::string& type, std::initializer_list<std::string_view> types) {
  for (auto t : types)
    if (type == t) return true;
  return false;
}

// The meal's dishes, by affordance, for an object whose type is not known.
bool looks_like_a_dish(const AffordanceTally& t) {
  static const int drinkable = *dataset::affordance_index("drinkable");
  static const int containable = *dataset::affordance_index("containable");
  static const int pourto = *dataset::affordance_index("pourto");
  return t.inferred(drinkable) || t.inferred(containable) || t.inferred(pourto);
}

std::string fixed(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3g", v);
  return buffer;
}

std::string describe_object(const ObjectPlan& o) {
  std::string s = (o.object_type.empty() ? std::string("object") : o.object_type) + " (track " +
                  std::to_string(o.track_id);
  if (o.constraint.keep_upright) s += ", keep upright";
  return s + ")";
}

}  // namespace

std::string_view reason_name(Reason r) {
  switch (r) {
    case Reason::Act: return "act";
    case Reason::ActivityUnknown: return "activity_unknown";
    case Reason::NoResponse: return "no_response";
    case Reason::NotConfident: return "not_confident";
    case Reason::TooFewSegments: return "too_few_segments";
    case Reason::WaitingForEnd: return "waiting_for_end";
    case Reason::NoTarget: return "no_target";
  }
  return "invalid";
}

bool is_target(Task task, const ObjectView& object) {
  const Constraint c = constraint_of(object.affordances);
  if (!c.movable) return false;  // the paper: move only objects inferred movable
  switch (task) {
    case Task::ClearTable:
      return one_of(object.object_type, {"cup", "bowl", "plate"}) ||
             (object.object_type.empty() && looks_like_a_dish(object.affordances));
    case Task::PutAwayMilk:
      return object.object_type == "milk";
    case Task::None:
    case Task::BringWater:
    case Task::MoveObject:
      return false;
  }
  return false;
}

Plan plan(const ActivityView& activity, const std::vector<ObjectView>& objects,
          const DecisionOptions& options) {
  const auto& scores = activity.scores;
  if (!scores.empty() && scores.size() != static_cast<std::size_t>(dataset::kNumActivities))
    throw std::invalid_argument("planner: " + std::to_string(scores.size()) +
                                " activity scores, expected " +
                                std::to_string(dataset::kNumActivities));
  for (std::size_t i = 0; i < scores.size(); ++i)
    if (!std::isfinite(scores[i]))
      throw std::invalid_argument("planner: activity score " + std::to_string(i) +
                                  " is not finite");

  Plan p;
  if (!scores.empty()) {
    int best = 0;
    for (int a = 1; a < dataset::kNumActivities; ++a)
      if (scores[a] > scores[best]) best = a;
    double runner_up = -INFINITY;
    for (int a = 0; a < dataset::kNumActivities; ++a)
      if (a != best && scores[a] > runner_up) runner_up = scores[a];
    p.activity = best;
    p.activity_score = scores[best];
    p.margin = scores[best] - runner_up;
    p.task = response_to(best);
  }

  bool any_target = false;
  p.objects.reserve(objects.size());
  for (const auto& o : objects) {
    ObjectPlan op;
    op.track_id = o.track_id;
    op.object_type = o.object_type;
    op.affordances = o.affordances.inferred_affordances();
    op.constraint = constraint_of(o.affordances);
    op.is_target = is_target(p.task, o);
    any_target = any_target || op.is_target;
    p.objects.push_back(std::move(op));
  }

  if (p.activity < 0) {
    p.reason = Reason::ActivityUnknown;
    p.explanation = "no activity estimate yet";
    return p;
  }
  const std::string name(dataset::kActivityNames[p.activity]);
  const std::string seen = name + " (score " + fixed(p.activity_score) + ", margin " +
                           fixed(p.margin) + ") after " +
                           std::to_string(activity.segments_observed) + " segment(s)";
  const std::string task(task_description(p.task));
  const bool needs_target = p.task == Task::ClearTable || p.task == Task::PutAwayMilk;
  if (p.task == Task::None) {
    p.reason = Reason::NoResponse;
    p.explanation = seen + ": no assistive response for this activity";
  } else if (p.margin < options.min_margin) {
    p.reason = Reason::NotConfident;
    p.explanation = seen + ": margin below " + fixed(options.min_margin) + ", not sure enough to " +
                    task;
  } else if (activity.segments_observed < options.min_segments) {
    p.reason = Reason::TooFewSegments;
    p.explanation = seen + ": waiting for " + std::to_string(options.min_segments) +
                    " segments before deciding to " + task;
  } else if (waits_for_end(p.task) && !activity.is_final) {
    p.reason = Reason::WaitingForEnd;
    p.explanation = seen + ": will " + task + " once the person is done";
  } else if (needs_target && !any_target) {
    p.reason = Reason::NoTarget;
    p.explanation = seen + ": would " + task + ", but no object in view is a movable " +
                    (p.task == Task::ClearTable ? "cup, bowl or plate" : "milk");
  } else {
    p.act = true;
    p.reason = Reason::Act;
    p.explanation = seen + ": " + task;
    std::string targets;
    for (const auto& o : p.objects)
      if (o.is_target) targets += (targets.empty() ? "" : ", ") + describe_object(o);
    if (!targets.empty()) p.explanation += ": move " + targets;
  }
  return p;
}

}  // namespace afford::planning
