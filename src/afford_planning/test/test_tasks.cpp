// The activity -> task mapping reads the paper's three scenarios, and every other activity gets
// none; names and descriptions exist for every task.
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "afford_dataset/labels.hpp"
#include "afford_planning/tasks.hpp"

using namespace afford;
using planning::Task;

TEST(Tasks, PaperResponses) {
  EXPECT_EQ(planning::response_to(*dataset::activity_index("having_meal")), Task::ClearTable);
  EXPECT_EQ(planning::response_to(*dataset::activity_index("taking_medicine")), Task::BringWater);
  EXPECT_EQ(planning::response_to(*dataset::activity_index("making_cereal")), Task::PutAwayMilk);
}

TEST(Tasks, EveryOtherActivityAndBadIdsGetNone) {
  int with_response = 0;
  for (int a = 0; a < dataset::kNumActivities; ++a) {
    const std::string name(dataset::kActivityNames[a]);
    const Task t = planning::response_to(a);
    if (name == "having_meal" || name == "taking_medicine" || name == "making_cereal") {
      EXPECT_NE(t, Task::None) << name;
      ++with_response;
    } else {
      EXPECT_EQ(t, Task::None) << name;
    }
    EXPECT_NE(t, Task::MoveObject) << "no activity implies an explicit instruction";
  }
  EXPECT_EQ(with_response, 3);
  EXPECT_EQ(planning::response_to(-1), Task::None);
  EXPECT_EQ(planning::response_to(255), Task::None);
  EXPECT_EQ(planning::response_to(dataset::kNumActivities), Task::None);
}

TEST(Tasks, NamesAreDistinctAndWaitingFollowsThePaper) {
  std::set<std::string> names, descriptions;
  for (int i = 0; i < planning::kNumTasks; ++i) {
    const auto t = static_cast<Task>(i);
    names.emplace(planning::task_name(t));
    descriptions.emplace(planning::task_description(t));
  }
  EXPECT_EQ(names.size(), static_cast<std::size_t>(planning::kNumTasks));
  EXPECT_EQ(descriptions.size(), static_cast<std::size_t>(planning::kNumTasks));
  EXPECT_EQ(names.count("invalid"), 0u);
  EXPECT_TRUE(planning::waits_for_end(Task::ClearTable));  // "after the subject finishes eating"
  EXPECT_FALSE(planning::waits_for_end(Task::BringWater));  // the person waits for it
}
