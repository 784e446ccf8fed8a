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
  if (a == meal) return Task::clear_table;
  if (a == medicine) return Task::bring_water;
  if (a == cereal) return Task::put_away_milk;
  return Task::none;
}

std::string_view task_name(Task t) {
  switch (t) {
    case Task::none: return "none";
    case Task::clear_table: return "clear_table";
    case Task::bring_water: return "bring_water";
    case Task::put_away_milk: return "put_away_milk";
    case Task::move_object: return "move_object";
  }
  return "invalid";
}

std::string_view task_description(Task t) {
  switch (t) {
    case Task::none: return "nothing to do";
    case Task::clear_table: return "clear the table";
    case Task::bring_water: return "bring a glass of water";
    case Task::put_away_milk: return "put the milk into the fridge";
    case Task::move_object: return "move the object";
  }
  return "invalid task";
}

bool waits_for_end(Task t) { return t == Task::clear_table || t == Task::put_away_milk; }

}  // namespace afford::planning
