// The assistive tasks and the paper's pre-programmed responses (section "Robotic Applications",
// "Assisting Humans"): having meal -> clear the table (move the cup and the bowl away, after the
// subject finishes eating); taking medicine -> bring a glass of water; making cereal -> put the
// milk into the fridge; every other activity -> nothing. This header is the one owner of the
// activity -> task mapping; the task ids are the values of afford_msgs/msg/AssistiveTask.idl's
// TASK_* constants (afford_components' test_planner_ids checks that they agree).
#pragma once

#include <cstdint>
#include <string_view>

namespace afford::planning {

enum class Task : std::uint8_t {
  None = 0,           // nothing to do (or the activity is not known yet)
  ClearTable = 1,    // having_meal: move the cup and the bowl away
  BringWater = 2,    // taking_medicine: bring a glass of water
  PutAwayMilk = 3,  // making_cereal: put the milk into the fridge
  MoveObject = 4,    // an explicit 'move object x' instruction (never a response to an activity)
};
inline constexpr int kNumTasks = 5;

// The response to a high-level activity (0-based id of afford_dataset/labels.hpp); Task::None for
// every other activity and for ids out of range (e.g. -1 or 255, "unknown").
Task response_to(int activity);

std::string_view task_name(Task);         // "clear_table", ... (for logs, tables, CSV)
std::string_view task_description(Task);  // "clear the table", ... (for a person)

// Whether the task waits until the person is done (the video's last segment): clear the table
// (the paper: "after the subject finishes eating") and put the milk away (the milk is in use while
// the person pours it). Bringing water is what the person waits for, so it does not wait.
bool waits_for_end(Task);

}  // namespace afford::planning
