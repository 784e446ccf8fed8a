// What the robot knows about each object's affordances, from watching people use it, and the
// manipulation constraint that follows (the paper's "Using Affordances"): move only objects
// inferred movable; move objects inferred drinkable, pourable or pour-to without tilting them
// ("no rotation in the xy plane": no rotation about horizontal axes). The paper's robot also
// aggregates "the affordances associated with the objects" over several activities with the same
// objects ("multi. obsrv."); AffordanceMemory keeps the per-segment labels of every video under an
// object key the caller chooses (the object within one video, or an identity across videos, e.g.
// its type in one kitchen), so one observation and many read the same way.
#pragma once

#include <array>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "afford_dataset/labels.hpp"

namespace afford::planning {

// One object's affordance labels over the segments recorded for it.
struct AffordanceTally {
  std::array<int, dataset::kNumAffordances> segments{};  // segments labelled with each affordance
  int total = 0;                                         // segments recorded
  int videos = 0;                                        // distinct videos they come from
  // An affordance is inferred for the object when labeling gave it in at least one segment (the
  // paper: "if it has inferred at least one of the following affordances").
  bool inferred(int affordance) const;
  std::vector<int> inferred_affordances() const;  // ascending ids
};

struct Constraint {
  bool movable = false;       // may be picked up and moved: inferred movable
  bool keep_upright = false;  // never tilt: inferred drinkable, pourable or pour-to
};

// Whether an affordance asks for upright handling (drinkable, pourable, pour-to).
bool needs_upright(int affordance);
Constraint constraint_of(const AffordanceTally&);

class AffordanceMemory {
 public:
  // The affordance labeling gave `object` in segment `segment` (0-based) of video `video_id`. A
  // later call for the same object, video and segment replaces it: labeling revises the labels of
  // earlier segments as the video goes on. Throws std::invalid_argument naming the object for an
  // affordance outside [0, kNumAffordances), a negative segment or an empty key.
  void record(const std::string& object, const std::string& video_id, int segment, int affordance);

  AffordanceTally tally(const std::string& object) const;  // all zero for an object never seen
  std::vector<std::string> objects() const;                // keys, ascending
  std::size_t num_labels() const;                          // (object, video, segment) entries
  void forget_video(const std::string& video_id);
  void clear() { labels_.clear(); }

 private:
  // object -> (video, segment) -> affordance
  std::map<std::string, std::map<std::pair<std::string, int>, int>> labels_;
};

}  // namespace afford::planning
