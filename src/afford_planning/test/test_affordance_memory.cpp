// AffordanceMemory: relabeled segments replace earlier labels, videos aggregate under one key,
// forget_video removes exactly one video, bad input throws naming the object; the constraint rule
// of the paper (movable; drinkable / pourable / pour-to keep upright).
#include <gtest/gtest.h>

#include "afford_dataset/labels.hpp"
#include "afford_planning/affordance_memory.hpp"

using namespace afford;
using planning::AffordanceMemory;

namespace {
int aff(const char* name) { return *dataset::affordance_index(name); }
}  // namespace

TEST(AffordanceMemory, RelabeledSegmentReplacesTheEarlierLabel) {
  AffordanceMemory m;
  m.record("cup", "v1", 0, aff("reachable"));
  m.record("cup", "v1", 1, aff("stationary"));
  m.record("cup", "v1", 1, aff("movable"));  // labeling revised segment 1
  const auto t = m.tally("cup");
  EXPECT_EQ(t.total, 2);
  EXPECT_EQ(t.videos, 1);
  EXPECT_EQ(t.segments[aff("stationary")], 0);
  EXPECT_EQ(t.segments[aff("movable")], 1);
  EXPECT_EQ(t.inferred_affordances(), (std::vector<int>{aff("movable"), aff("reachable")}));
  EXPECT_EQ(m.num_labels(), 2u);
}

TEST(AffordanceMemory, VideosAggregateAndForgetOneVideo) {
  AffordanceMemory m;
  m.record("bowl", "v1", 0, aff("movable"));
  m.record("bowl", "v2", 0, aff("pourto"));
  m.record("bowl", "v10", 3, aff("pourto"));  // a video id sharing a prefix with v1
  m.record("milk", "v1", 0, aff("pourable"));
  auto t = m.tally("bowl");
  EXPECT_EQ(t.total, 3);
  EXPECT_EQ(t.videos, 3);
  EXPECT_TRUE(planning::constraint_of(t).movable);
  EXPECT_TRUE(planning::constraint_of(t).keep_upright);
  m.forget_video("v1");
  t = m.tally("bowl");
  EXPECT_EQ(t.total, 2);
  EXPECT_FALSE(t.inferred(aff("movable")));
  EXPECT_EQ(m.objects(), std::vector<std::string>{"bowl"});  // milk only had v1
  EXPECT_EQ(m.tally("never seen").total, 0);
}

TEST(AffordanceMemory, BadInputThrowsNamingTheObject) {
  AffordanceMemory m;
  try {
    m.record("cup", "v1", 0, dataset::kNumAffordances);
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'cup'"), std::string::npos) << e.what();
  }
  EXPECT_THROW(m.record("cup", "v1", 0, -1), std::invalid_argument);
  EXPECT_THROW(m.record("cup", "v1", -1, 0), std::invalid_argument);
  EXPECT_THROW(m.record("", "v1", 0, 0), std::invalid_argument);
  EXPECT_EQ(m.num_labels(), 0u);
}

TEST(Constraint, PaperRule) {
  for (int a = 0; a < dataset::kNumAffordances; ++a) {
    planning::AffordanceTally t;
    t.segments[a] = 1;
    t.total = 1;
    const auto c = planning::constraint_of(t);
    const std::string name(dataset::kAffordanceNames[a]);
    EXPECT_EQ(c.movable, name == "movable") << name;
    EXPECT_EQ(c.keep_upright, name == "drinkable" || name == "pourable" || name == "pourto")
        << name;
  }
  EXPECT_FALSE(planning::constraint_of({}).movable);
  EXPECT_FALSE(planning::constraint_of({}).keep_upright);
}
