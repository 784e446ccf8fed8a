// The planning decision: which assistive task the detected activity calls for, which objects it
// acts on, how each object may be handled, and whether to act now, with the reason (an enum to
// branch on and a sentence for a person). Plain data in, plain data out: the planner component
// fills these from its topics; the evaluation fills them from CAD-120.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "afford_planning/affordance_memory.hpp"
#include "afford_planning/tasks.hpp"

namespace afford::planning {

// The high-level activity estimate of a video so far.
struct ActivityView {
  // One score per activity id (afford_dataset/labels.hpp order), higher = more likely (the activity
  // SVM's decision values); empty = no estimate yet. The activity is the argmax (ties to the lower
  // id, as the SVM's predict).
  std::vector<double> scores;
  int segments_observed = 0;  // labeled segments the estimate is based on
  bool is_final = false;      // the video's last segment was seen: the person is done
};

// One object in view, with what is known about its affordances (one video or aggregated).
struct ObjectView {
  std::uint32_t track_id = 0;  // the object within its video (CAD-120: object slot k)
  std::string object_type;     // e.g. "cup"; may be empty when unknown
  AffordanceTally affordances;
};

// The thresholds of the decision to act.
struct DecisionOptions {
  // Confidence = the top activity score minus the runner-up's (the SVM's margin, in its units);
  // the robot acts only when it is at least this.
  double min_margin = 0.0;
  int min_segments = 1;  // labeled segments needed before acting
};

enum class Reason : std::uint8_t {
  Act = 0,           // all conditions hold: carry the task out
  ActivityUnknown,  // no activity estimate yet
  NoResponse,       // the activity calls for no task
  NotConfident,     // margin below DecisionOptions::min_margin
  TooFewSegments,  // fewer than DecisionOptions::min_segments segments seen
  WaitingForEnd,   // the task waits until the person is done (waits_for_end)
  NoTarget,         // the task needs an object to act on and none in view qualifies
};
std::string_view reason_name(Reason);  // "act", "activity_unknown", ...

struct ObjectPlan {
  std::uint32_t track_id = 0;
  std::string object_type;
  std::vector<int> affordances;  // every affordance inferred for it (ascending ids)
  Constraint constraint;
  bool is_target = false;        // the task acts on this object
};

struct Plan {
  Task task = Task::None;
  int activity = -1;          // argmax of the scores; -1 when unknown
  double activity_score = 0;  // its score
  double margin = 0;          // its score minus the runner-up's
  bool act = false;
  Reason reason = Reason::ActivityUnknown;
  std::string explanation;    // e.g. "having_meal (margin 0.84) seen for 9 segments and ..."
  std::vector<ObjectPlan> objects;  // one per ObjectView, same order
};

// Whether `task` acts on an object. clear_table: cups, bowls and plates by type ("move the cup
// and the bowl"), or an object of unknown type inferred drinkable, containable or pour-to; and it
// must be inferred movable. put_away_milk: objects of type milk inferred movable. bring_water and
// none: no object in view (the water is fetched from elsewhere). move_object: decided by the
// instruction, so false here.
bool is_target(Task task, const ObjectView& object);

// Throws std::invalid_argument when the scores are neither empty nor kNumActivities long, or hold
// a value that is not finite.
Plan plan(const ActivityView& activity, const std::vector<ObjectView>& objects,
          const DecisionOptions& options = {});

}  // namespace afford::planning
