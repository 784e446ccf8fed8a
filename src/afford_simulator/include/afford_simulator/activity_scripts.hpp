// The 10 CAD-120 high-level activities as scripts of sub-activity steps with object roles,
// written by hand from the paper's Table 2 and the structure of the dataset's labeling.txt files
// (which sub-activities follow which, which object is reachable/movable/pourable/... in each).
// A step says what the hand does to which object; the affordance labels follow from it.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace afford::simulator {

enum class Motion {
  Null,    // hand at rest, idle sway
  Reach,   // hand to the object's grasp point
  Move,    // hand (with the held object, if any) to a destination
  Pour,    // held object tilted above the target
  Place,   // held object lowered onto the table / the target, then released
  Open,    // hand pulls the object's door/lid along an arc
  Close,   // the reverse arc
  Eat,     // hand at the mouth, small bites
  Drink,   // held cup at the mouth
  Clean,   // held cloth scrubs the target in circles
};

// Where a Move ends.
enum class Destination { None, AboveTarget, Mouth, NewSpot, IntoTarget, OntoStack, Lift, Food };

struct Step {
  std::string sub_activity;   // classmap name
  Motion motion = Motion::Null;
  int object = -1;            // the object the hand works on (index into the object list), -1 none
  int target = -1;            // the second object (pour into, place into, clean), -1 none
  Destination destination = Destination::None;
  double frames = 30;         // base duration at 30 Hz, before the subject's speed and jitter
  std::string target_affordance;  // label of `target` when not the default rule
};

struct ActivityScript {
  std::string folder;         // e.g. making_cereal (labels.hpp kActivityNames)
  std::string short_name;     // activityLabel.txt name, e.g. cereal
  std::vector<std::string> object_types;
  std::vector<Step> steps;
};

// Script of activity `activity` (0-based, afford_dataset/labels.hpp kActivityNames order). `variant` (0, 1, ...) picks among
// the object sets and orderings the dataset shows for it (e.g. stacking 3 or 4 objects).
ActivityScript activity_script(int activity, int variant);
// kActivityNames index of a folder or short name (making_cereal, cereal); invalid_argument if unknown.
int activity_by_name(std::string_view name);

// Affordance of every object during `step` (the rule of the dataset's labels: the hand's object
// is reachable/movable/pourable/placeable/openable/closeable/drinkable/cleaner, a pour target is
// pourto, a placing target containable, a cleaning target cleanable, the rest stationary).
std::vector<std::string> step_affordances(const Step& step, std::size_t num_objects);

}  // namespace afford::simulator
