// afford_msgs' label constants must name the same classes, in the same order, as the one place
// that defines the label maps, afford_dataset/labels.hpp.
#include <afford_dataset/labels.hpp>
#include <afford_msgs/msg/Labels.h>
#include <afford_msgs/msg/Skeleton.h>

#include <gtest/gtest.h>

#include <utility>
#include <vector>

namespace L = afford_msgs::msg::Labels_Constants;
namespace ds = afford::dataset;

TEST(Labels, CountsMatchTheDatasetLabelMaps) {
  EXPECT_EQ(L::NUM_SUB_ACTIVITIES, ds::kNumSubActivities);
  EXPECT_EQ(L::NUM_AFFORDANCES, ds::kNumAffordances);
  EXPECT_EQ(L::NUM_ACTIVITIES, ds::kNumActivities);
}

TEST(Labels, SubActivityIdsMatchClassmapOrder) {
  const std::vector<std::pair<int, const char*>> ids = {
      {L::SUB_ACTIVITY_REACHING, "reaching"}, {L::SUB_ACTIVITY_MOVING, "moving"},
      {L::SUB_ACTIVITY_POURING, "pouring"},   {L::SUB_ACTIVITY_EATING, "eating"},
      {L::SUB_ACTIVITY_DRINKING, "drinking"}, {L::SUB_ACTIVITY_OPENING, "opening"},
      {L::SUB_ACTIVITY_PLACING, "placing"},   {L::SUB_ACTIVITY_CLOSING, "closing"},
      {L::SUB_ACTIVITY_NULL, "null"},         {L::SUB_ACTIVITY_CLEANING, "cleaning"}};
  ASSERT_EQ(ids.size(), ds::kSubActivityNames.size());
  for (const auto& [id, name] : ids) {
    ASSERT_LT(id, ds::kNumSubActivities) << name;
    EXPECT_EQ(ds::kSubActivityNames[id], name) << "id " << id;
  }
}

TEST(Labels, AffordanceIdsMatchAffmapOrder) {
  const std::vector<std::pair<int, const char*>> ids = {
      {L::AFFORDANCE_MOVABLE, "movable"},         {L::AFFORDANCE_STATIONARY, "stationary"},
      {L::AFFORDANCE_REACHABLE, "reachable"},     {L::AFFORDANCE_POURABLE, "pourable"},
      {L::AFFORDANCE_POURTO, "pourto"},           {L::AFFORDANCE_CONTAINABLE, "containable"},
      {L::AFFORDANCE_DRINKABLE, "drinkable"},     {L::AFFORDANCE_OPENABLE, "openable"},
      {L::AFFORDANCE_PLACEABLE, "placeable"},     {L::AFFORDANCE_CLOSEABLE, "closeable"},
      {L::AFFORDANCE_CLEANABLE, "cleanable"},     {L::AFFORDANCE_CLEANER, "cleaner"}};
  ASSERT_EQ(ids.size(), ds::kAffordanceNames.size());
  for (const auto& [id, name] : ids) {
    ASSERT_LT(id, ds::kNumAffordances) << name;
    EXPECT_EQ(ds::kAffordanceNames[id], name) << "id " << id;
  }
}

TEST(Labels, ActivityIdsMatchYhighOrder) {
  const std::vector<std::pair<int, const char*>> ids = {
      {L::ACTIVITY_PICKING_OBJECTS, "picking_objects"},
      {L::ACTIVITY_MAKING_CEREAL, "making_cereal"},
      {L::ACTIVITY_CLEANING_OBJECTS, "cleaning_objects"},
      {L::ACTIVITY_HAVING_MEAL, "having_meal"},
      {L::ACTIVITY_TAKING_MEDICINE, "taking_medicine"},
      {L::ACTIVITY_MICROWAVING_FOOD, "microwaving_food"},
      {L::ACTIVITY_ARRANGING_OBJECTS, "arranging_objects"},
      {L::ACTIVITY_STACKING_OBJECTS, "stacking_objects"},
      {L::ACTIVITY_TAKING_FOOD, "taking_food"},
      {L::ACTIVITY_UNSTACKING_OBJECTS, "unstacking_objects"}};
  ASSERT_EQ(ids.size(), ds::kActivityNames.size());
  for (const auto& [id, name] : ids) {
    ASSERT_LT(id, ds::kNumActivities) << name;
    EXPECT_EQ(ds::kActivityNames[id], name) << "id " << id;
  }
}

TEST(Labels, UnknownIsOutsideEveryLabelRange) {
  EXPECT_GE(L::UNKNOWN, ds::kNumSubActivities);
  EXPECT_GE(L::UNKNOWN, ds::kNumAffordances);
  EXPECT_GE(L::UNKNOWN, ds::kNumActivities);
}

// The joint order of the CAD-120 skeleton file (afford_raw/skeleton.hpp): 11 oriented joints 0..10,
// then the hands and feet, position only.
TEST(Labels, SkeletonJointIdsFollowTheCad120File) {
  namespace K = afford_msgs::msg::Skeleton_Constants;
  EXPECT_EQ(K::HEAD, 0);
  EXPECT_EQ(K::NECK, 1);
  EXPECT_EQ(K::TORSO, 2);
  EXPECT_EQ(K::LEFT_SHOULDER, 3);
  EXPECT_EQ(K::LEFT_ELBOW, 4);
  EXPECT_EQ(K::RIGHT_SHOULDER, 5);
  EXPECT_EQ(K::RIGHT_ELBOW, 6);
  EXPECT_EQ(K::LEFT_HIP, 7);
  EXPECT_EQ(K::LEFT_KNEE, 8);
  EXPECT_EQ(K::RIGHT_HIP, 9);
  EXPECT_EQ(K::RIGHT_KNEE, 10);
  EXPECT_EQ(K::LEFT_HAND, 11);
  EXPECT_EQ(K::RIGHT_HAND, 12);
  EXPECT_EQ(K::LEFT_FOOT, 13);
  EXPECT_EQ(K::RIGHT_FOOT, 14);
  afford_msgs::msg::Skeleton s;
  EXPECT_EQ(s.position().size(), std::size_t{K::NUM_JOINTS});
  EXPECT_EQ(s.position_confidence().size(), std::size_t{K::NUM_JOINTS});
  EXPECT_EQ(s.orientation().size(), std::size_t{K::NUM_ORIENTED_JOINTS});
  EXPECT_EQ(s.orientation()[0].size(), 9u);
  EXPECT_EQ(s.orientation_confidence().size(), std::size_t{K::NUM_ORIENTED_JOINTS});
}
