// afford_planning::Task is the one owner of the task ids; the message's TASK_* constants must be
// the same numbers (and the planner's activity ids the Labels constants, already checked against
// labels.hpp by afford_msgs' own test).
#include <afford_msgs/msg/AssistiveTask.h>
#include <gtest/gtest.h>

#include "afford_planning/tasks.hpp"

namespace c = afford_msgs::msg::AssistiveTask_Constants;
using afford::planning::Task;

TEST(PlannerIds, TaskIdsAreTheMessageConstants) {
  EXPECT_EQ(static_cast<int>(Task::None), c::TASK_NONE);
  EXPECT_EQ(static_cast<int>(Task::ClearTable), c::TASK_CLEAR_TABLE);
  EXPECT_EQ(static_cast<int>(Task::BringWater), c::TASK_BRING_WATER);
  EXPECT_EQ(static_cast<int>(Task::PutAwayMilk), c::TASK_PUT_AWAY_MILK);
  EXPECT_EQ(static_cast<int>(Task::MoveObject), c::TASK_MOVE_OBJECT);
  EXPECT_EQ(afford::planning::kNumTasks, c::TASK_MOVE_OBJECT + 1);
}
