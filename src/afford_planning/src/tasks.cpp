#include "afford_planning/tasks.hpp"

#include "afford_dataset/labels.hpp"

namespace afford::planning {

namespace {
// Activity ids by name, so that the mapping reads like the paper and a reordering of labels.hpp
// cannot silently change it.
int activity(std::string_view name) { return *dataset::activity_index(name); }
}  // namespace

Task response_to(int a) {
  static const int meal = activity("having_meal");
  static const int medicine = activity("taking_medicine");
  static const int cereal = activity("making_cereal");
  if (a == meal) return Task::ClearTable;
  if (a == medicine) return Task::BringWater;
  if (a == cereal) return Task::PutAwayMilk;
  return Task::None;
}

std::string_view task_name(Task t) {
  switch (t) {
    case Task::None: return "none";
    case Task::ClearTable: return "clear_table";
    case Task::BringWater: return "bring_water";
    case Task::PutAwayMilk: return "put_away_milk";
    case Task::MoveObject: return "move_object";
  }
  return "invalid";
}

std::string_view task_description(Task t) {
  switch (t) {
    case Task::None: return "nothing to do";
    case Task::ClearTable: return "clear the table";
    case Task::BringWater: return "bring a glass of water";
    case Task::PutAwayMilk: return "put the milk into the fridge";
    case Task::MoveObject: return "move the object";
  }
  return "invalid task";
}

bool waits_for_end(Task t) { return t == Task::ClearTable || t == Task::PutAwayMilk; }

}  // namespace afford::planning
