// plan(): the decision to act in each case of Reason, targets by type and by affordance, the
// constraints per object, and bad scores rejected.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "afford_dataset/labels.hpp"
#include "afford_planning/planner.hpp"

using namespace afford;
using planning::Reason;
using planning::Task;

namespace {

int aff(const char* name) { return *dataset::affordance_index(name); }
int act(const char* name) { return *dataset::activity_index(name); }

// Scores with `activity` on top by `margin`, the others spread below.
std::vector<double> scores_for(int activity, double margin) {
  std::vector<double> s(dataset::kNumActivities);
  for (int a = 0; a < dataset::kNumActivities; ++a) s[a] = -1.0 - 0.1 * a;
  s[activity] = -1.0 + margin;  // runner-up: class 0 (or 1) at about -1.0
  if (activity == 0) s[activity] = -1.1 + margin;  // runner-up then class 1 at -1.1
  return s;
}

planning::ObjectView object(std::uint32_t track, const std::string& type,
                            std::initializer_list<const char*> affordances) {
  planning::ObjectView o;
  o.track_id = track;
  o.object_type = type;
  for (const char* a : affordances) {
    ++o.affordances.segments[aff(a)];
    ++o.affordances.total;
  }
  o.affordances.videos = 1;
  return o;
}

planning::ActivityView view(int activity, double margin, int segments, bool is_final) {
  return {scores_for(activity, margin), segments, is_final};
}

}  // namespace

TEST(Planner, UnknownActivity) {
  const auto p = planning::plan({}, {object(0, "cup", {"movable"})});
  EXPECT_EQ(p.reason, Reason::ActivityUnknown);
  EXPECT_FALSE(p.act);
  EXPECT_EQ(p.task, Task::None);
  EXPECT_EQ(p.activity, -1);
  ASSERT_EQ(p.objects.size(), 1u);
  EXPECT_TRUE(p.objects[0].constraint.movable);  // constraints are known before the activity
  EXPECT_FALSE(p.objects[0].is_target);
}

TEST(Planner, MarginAndArgmaxFromScores) {
  const auto p = planning::plan(view(act("having_meal"), 0.75, 5, true), {});
  EXPECT_EQ(p.activity, act("having_meal"));
  EXPECT_NEAR(p.margin, 0.75, 1e-12);
  EXPECT_NEAR(p.activity_score, -0.25, 1e-12);
  // ties go to the lower id, as the SVM's predict
  std::vector<double> tie(dataset::kNumActivities, 0.0);
  tie[7] = 2.0;
  tie[4] = 2.0;
  const auto q = planning::plan({tie, 3, false}, {});
  EXPECT_EQ(q.activity, 4);
  EXPECT_EQ(q.margin, 0.0);
}

TEST(Planner, ClearTableWaitsForTheEndThenMovesCupAndBowl) {
  const std::vector<planning::ObjectView> objects = {
      object(0, "cup", {"reachable", "movable", "drinkable"}),
      object(1, "bowl", {"movable", "containable"}),
      object(2, "microwave", {"openable", "closeable"}),
      object(3, "plate", {"reachable"}),  // a dish never seen moved: not moved
  };
  const auto during = planning::plan(view(act("having_meal"), 1.0, 4, false), objects);
  EXPECT_EQ(during.task, Task::ClearTable);
  EXPECT_EQ(during.reason, Reason::WaitingForEnd);
  EXPECT_FALSE(during.act);
  const auto after = planning::plan(view(act("having_meal"), 1.0, 9, true), objects);
  EXPECT_TRUE(after.act);
  EXPECT_EQ(after.reason, Reason::Act);
  ASSERT_EQ(after.objects.size(), 4u);
  EXPECT_TRUE(after.objects[0].is_target);
  EXPECT_TRUE(after.objects[0].constraint.keep_upright);
  EXPECT_TRUE(after.objects[1].is_target);
  EXPECT_FALSE(after.objects[1].constraint.keep_upright);
  EXPECT_FALSE(after.objects[2].is_target);
  EXPECT_FALSE(after.objects[2].constraint.movable);
  EXPECT_FALSE(after.objects[3].is_target);
  EXPECT_NE(after.explanation.find("clear the table"), std::string::npos) << after.explanation;
  EXPECT_NE(after.explanation.find("cup"), std::string::npos) << after.explanation;
}

TEST(Planner, ClearTableByAffordanceWhenTypeUnknownAndNoTarget) {
  const auto p = planning::plan(view(act("having_meal"), 1.0, 9, true),
                                {object(0, "", {"movable", "drinkable"}), object(1, "", {"movable"})});
  EXPECT_TRUE(p.act);
  EXPECT_TRUE(p.objects[0].is_target);
  EXPECT_FALSE(p.objects[1].is_target);
  const auto none = planning::plan(view(act("having_meal"), 1.0, 9, true),
                                   {object(0, "box", {"movable", "pourable"})});
  EXPECT_FALSE(none.act);
  EXPECT_EQ(none.reason, Reason::NoTarget);
}

TEST(Planner, BringWaterActsBeforeTheEndWithoutTarget) {
  const auto p = planning::plan(view(act("taking_medicine"), 0.5, 3, false),
                                {object(0, "medcinebox", {"movable", "openable"}),
                                 object(1, "cup", {"movable", "drinkable"})});
  EXPECT_EQ(p.task, Task::BringWater);
  EXPECT_TRUE(p.act);
  for (const auto& o : p.objects) EXPECT_FALSE(o.is_target);
}

TEST(Planner, PutAwayMilkTargetsTheMilk) {
  const auto p = planning::plan(view(act("making_cereal"), 0.5, 12, true),
                                {object(0, "bowl", {"movable", "pourto"}),
                                 object(1, "box", {"movable", "pourable"}),
                                 object(2, "milk", {"movable", "pourable"})});
  EXPECT_EQ(p.task, Task::PutAwayMilk);
  EXPECT_TRUE(p.act);
  EXPECT_FALSE(p.objects[0].is_target);
  EXPECT_FALSE(p.objects[1].is_target);
  EXPECT_TRUE(p.objects[2].is_target);
  EXPECT_TRUE(p.objects[2].constraint.keep_upright);
}

TEST(Planner, ThresholdsAndOtherActivities) {
  planning::DecisionOptions options;
  options.min_margin = 0.6;
  options.min_segments = 4;
  auto p = planning::plan(view(act("taking_medicine"), 0.5, 9, true), {}, options);
  EXPECT_EQ(p.reason, Reason::NotConfident);
  EXPECT_FALSE(p.act);
  p = planning::plan(view(act("taking_medicine"), 0.7, 3, false), {}, options);
  EXPECT_EQ(p.reason, Reason::TooFewSegments);
  p = planning::plan(view(act("taking_medicine"), 0.7, 4, false), {}, options);
  EXPECT_EQ(p.reason, Reason::Act);
  p = planning::plan(view(act("stacking_objects"), 5.0, 9, true), {object(0, "bowl", {"movable"})},
                     options);
  EXPECT_EQ(p.task, Task::None);
  EXPECT_EQ(p.reason, Reason::NoResponse);
  EXPECT_FALSE(p.act);
  EXPECT_FALSE(p.objects[0].is_target);
}

TEST(Planner, BadScoresThrow) {
  EXPECT_THROW(planning::plan({std::vector<double>(3, 0.0), 1, false}, {}), std::invalid_argument);
  auto s = scores_for(1, 1.0);
  s[2] = std::nan("");
  EXPECT_THROW(planning::plan({s, 1, false}, {}), std::invalid_argument);
  s[2] = INFINITY;
  EXPECT_THROW(planning::plan({s, 1, false}, {}), std::invalid_argument);
}

TEST(Planner, ReasonNamesDistinct) {
  std::set<std::string> names;
  for (int r = 0; r <= static_cast<int>(Reason::NoTarget); ++r)
    names.emplace(planning::reason_name(static_cast<Reason>(r)));
  EXPECT_EQ(names.size(), 7u);
  EXPECT_EQ(names.count("invalid"), 0u);
}
