// evaluate_planning and its tables on a handful of synthetic videos whose results are counted by
// hand in the comments: instances, aggregation per (subject, object type), truth scopes, the
// paper's "constrained movement over movable objects" rule, the task table and the CSV/Markdown.
#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>

#include "afford_dataset/labels.hpp"
#include "afford_planning/plan_evaluation.hpp"

using namespace afford;
using namespace afford::planning;

namespace {

int aff(const char* n) { return *dataset::affordance_index(n); }
int act(const char* n) { return *dataset::activity_index(n); }

// A one-object video: true and predicted affordance per segment.
dataset::Video video(const std::string& id, int subject, const char* activity,
                     std::vector<const char*> truth) {
  dataset::Video v;
  v.id = id;
  v.subject = subject;
  v.activity = act(activity);
  v.num_objects = 1;
  for (const char* a : truth) {
    dataset::Segment s;
    s.sub_activity = 0;
    s.affordances = {aff(a)};
    v.segments.push_back(s);
  }
  return v;
}

ObservedVideo observed(const dataset::Video& v, const std::string& type,
                       std::vector<const char*> predicted, int top_activity) {
  ObservedVideo o;
  o.video = &v;
  o.object_types = {type};
  for (const char* a : predicted) {
    o.predicted.sub_activity.push_back(0);
    o.predicted.affordance.push_back({aff(a)});
  }
  if (top_activity >= 0) {
    o.activity_scores.assign(dataset::kNumActivities, -1.0);
    o.activity_scores[top_activity] = 1.0;
  }
  return o;
}

struct Fixture : ::testing::Test {
  // subject 1: A cup (meal), B cup (cereal), C microwave; subject 3: D cup.
  dataset::Video a = video("A", 1, "having_meal", {"reachable", "movable", "drinkable"});
  dataset::Video b = video("B", 1, "making_cereal", {"movable", "drinkable"});
  dataset::Video c = video("C", 1, "microwaving_food", {"openable", "closeable"});
  dataset::Video d = video("D", 3, "stacking_objects", {"stationary"});
  std::vector<ObservedVideo> observed_videos() const {
    return {observed(a, "cup", {"reachable", "movable", "movable"}, act("having_meal")),
            observed(b, "cup", {"drinkable", "drinkable"}, act("taking_medicine")),
            observed(c, "microwave", {"openable", "movable"}, act("microwaving_food")),
            observed(d, "cup", {"movable"}, -1)};
  }
};

}  // namespace

TEST_F(Fixture, InstancesAggregatePerSubjectAndType) {
  const auto e = evaluate_planning(observed_videos());
  ASSERT_EQ(e.instances.size(), 4u);
  const auto& ia = e.instances[0];  // A: single movable only; the subject's cups: movable+drinkable
  EXPECT_TRUE(ia.single.movable);
  EXPECT_FALSE(ia.single.keep_upright);
  EXPECT_TRUE(ia.multi.movable);
  EXPECT_TRUE(ia.multi.keep_upright);
  EXPECT_EQ(ia.multi_videos, 2);
  EXPECT_TRUE(ia.truth_object.movable && ia.truth_object.keep_upright);
  const auto& ib = e.instances[1];  // B: single drinkable only
  EXPECT_FALSE(ib.single.movable);
  EXPECT_TRUE(ib.single.keep_upright);
  EXPECT_TRUE(ib.multi.movable);
  const auto& id = e.instances[3];  // D: subject 3's cup is not subject 1's
  EXPECT_EQ(id.multi_videos, 1);
  EXPECT_FALSE(id.multi.keep_upright);
  EXPECT_FALSE(id.truth_object.movable);
}

TEST_F(Fixture, ManipulationTableCountsByHand) {
  const auto e = evaluate_planning(observed_videos());
  const auto rows = manipulation_table(e, TruthScope::Object);
  ASSERT_EQ(rows.size(), 3u);  // subjects 1, 3, all
  const auto& s1 = rows[0];
  EXPECT_EQ(s1.subject, 1);
  // movement: A right, B wrong, C wrong (microwave predicted movable) / multi: A, B right
  EXPECT_EQ(s1.movement_single.instances, 3);
  EXPECT_EQ(s1.movement_single.right, 1);
  EXPECT_EQ(s1.movement_multi.right, 2);
  // constrained, over the truly movable A and B: single A wrong, B right; multi both right
  EXPECT_EQ(s1.constrained_single.instances, 2);
  EXPECT_EQ(s1.constrained_single.right, 1);
  EXPECT_EQ(s1.constrained_multi.right, 2);
  const auto& all = rows[2];
  EXPECT_EQ(all.subject, 0);
  EXPECT_EQ(all.movement_single.instances, 4);  // + D, wrong both ways
  EXPECT_EQ(all.movement_single.right, 1);
  EXPECT_EQ(all.movement_multi.right, 2);
  EXPECT_EQ(all.constrained_single.instances, 2);
  EXPECT_DOUBLE_EQ(all.constrained_multi.percent(), 100.0);

  // Truth of the video alone: B's own labels are movable+drinkable too, A's as well: same counts
  // here, but C's truth stays not movable and D's too.
  const auto by_video = manipulation_table(e, TruthScope::Video);
  EXPECT_EQ(by_video.back().movement_single.right, 1);
}

TEST_F(Fixture, TaskTable) {
  const auto e = evaluate_planning(observed_videos());
  ASSERT_EQ(e.videos.size(), 4u);
  EXPECT_EQ(e.videos[0].plan.task, Task::ClearTable);
  EXPECT_TRUE(e.videos[0].plan.act);  // last segment, cup predicted movable
  EXPECT_TRUE(e.videos[0].plan.objects[0].is_target);
  EXPECT_EQ(e.videos[1].plan.task, Task::BringWater);  // cereal misread as medicine
  EXPECT_EQ(e.videos[3].plan.reason, Reason::ActivityUnknown);
  const auto rows = task_table(e);
  ASSERT_EQ(rows.size(), static_cast<std::size_t>(dataset::kNumActivities));
  const auto& meal = rows[act("having_meal")];
  EXPECT_EQ(meal.videos, 1);
  EXPECT_EQ(meal.expected_chosen, 1);
  EXPECT_EQ(meal.acted, 1);
  const auto& cereal = rows[act("making_cereal")];
  EXPECT_EQ(cereal.expected, Task::PutAwayMilk);
  EXPECT_EQ(cereal.expected_chosen, 0);
  EXPECT_EQ(cereal.wrong_acts, 1);
  EXPECT_EQ(cereal.chosen[static_cast<int>(Task::BringWater)], 1);
  const auto& micro = rows[act("microwaving_food")];
  EXPECT_EQ(micro.expected_chosen, 1);  // none, as expected
  EXPECT_EQ(micro.wrong_acts, 0);
}

TEST_F(Fixture, ReportsHaveOneLinePerItem) {
  const auto e = evaluate_planning(observed_videos());
  std::ostringstream md, instances, videos;
  write_markdown(md, e);
  write_instances_csv(instances, e);
  write_videos_csv(videos, e);
  EXPECT_NE(md.str().find("| object movement | 4 | 25.0 (1/4) | 50.0 (2/4) | 19 | 100 | 100 |"),
            std::string::npos)
      << md.str();
  EXPECT_NE(md.str().find("constrained movement | 2 |"), std::string::npos) << md.str();
  auto lines = [](const std::string& s) { return std::count(s.begin(), s.end(), '\n'); };
  EXPECT_EQ(lines(instances.str()), 5);
  EXPECT_EQ(lines(videos.str()), 5);
  EXPECT_NE(videos.str().find("A,1,having_meal,having_meal,2,clear_table,clear_table,1,act,cup"),
            std::string::npos)
      << videos.str();
}

TEST_F(Fixture, MoreObjectsThanTypesThrows) {
  auto o = observed_videos();
  o[0].object_types.clear();
  EXPECT_THROW(evaluate_planning(o), std::invalid_argument);
}
