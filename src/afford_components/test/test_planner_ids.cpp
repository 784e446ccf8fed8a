// afford_planning::Task is the one owner of the task ids; the message's TASK_* constants must be
// the same numbers (and the planner's activity ids the Labels constants, already checked against
// labels.hpp by afford_msgs' own test).
#include <afford_msgs/msg/AssistiveTask.h>
#include <gtest/gtest.h>

#include "afford_planning/tasks.hpp"

namespace c = afford_msgs::msg::AssistiveTask_Constants;
using afford::planning::Task;

TEST(PlannerIds, TaskIdsAreTheMessageConstants) {
  EXPECT_EQ(static_cast<int>(Task::none), c::TASK_NONE);
  EXPECT_EQ(static_cast<int>(Task::clear_table), c::TASK_CLEAR_TABLE);
  EXPECT_EQ(static_cast<int>(Task::bring_water), c::TASK_BRING_WATER);
  EXPECT_EQ(static_cast<int>(Task::put_away_milk), c::TASK_PUT_AWAY_MILK);
  EXPECT_EQ(static_cast<int>(Task::move_object), c::TASK_MOVE_OBJECT);
  EXPECT_EQ(afford::planning::kNumTasks, c::TASK_MOVE_OBJECT + 1);
}
