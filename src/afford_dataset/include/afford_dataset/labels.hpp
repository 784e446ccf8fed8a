// The label maps: the one place that knows the names and order of sub-activities, affordances
// and high-level activities (the order of the authors' classmap.txt and affmap.txt, which the
// released features and learner files use: 0-based here, 1-based in the files). This header owns it.
#pragma once

#include <array>
#include <optional>
#include <string_view>

namespace afford::dataset {

inline constexpr int kNumSubActivities = 10;
inline constexpr int kNumAffordances = 12;
inline constexpr int kNumActivities = 10;

// classmap.txt order. "cleaning" is the paper's "scrubbing".
inline constexpr std::array<std::string_view, kNumSubActivities> kSubActivityNames = {
    "reaching", "moving", "pouring", "eating", "drinking",
    "opening",  "placing", "closing", "null",  "cleaning"};

// affmap.txt order. "cleanable"/"cleaner" are the paper's "scrubbable"/"scrubber". The shipped
// labeling also has "eatable", which has no index here (see labels.cpp for how it is handled).
inline constexpr std::array<std::string_view, kNumAffordances> kAffordanceNames = {
    "movable",   "stationary", "reachable", "pourable",  "pourto",    "containable",
    "drinkable", "openable",   "placeable", "closeable", "cleanable", "cleaner"};

// High-level activities: the CAD-120 folder names, in the order of CAD120.mat's Yhigh.keySet
// (labels 1..10 there), which is the alphabetical order of the short names below, not of the
// folder names.
inline constexpr std::array<std::string_view, kNumActivities> kActivityNames = {
    "picking_objects",  "making_cereal",     "cleaning_objects",  "having_meal",
    "taking_medicine",  "microwaving_food",  "arranging_objects", "stacking_objects",
    "taking_food",      "unstacking_objects"};

// The short names of activityLabel.txt and Yhigh.keySet, same order as kActivityNames.
inline constexpr std::array<std::string_view, kNumActivities> kActivityShortNames = {
    "bending", "cereal",    "cleaning", "eating", "medicine",
    "microwave", "placing", "stacking", "takeout", "unstacking"};

// The affordance name of the shipped labels that has no index in affmap.txt (27 object-segments of
// the authors' Segmentation_labeling.txt, all during "eating"; their format_svm_seg.pl has no number
// to write for it). Readers map it to kUnlabeled (video.hpp) and report how often they did.
inline constexpr std::string_view kEatable = "eatable";

std::optional<int> sub_activity_index(std::string_view name);  // nullopt for an unknown name
std::optional<int> affordance_index(std::string_view name);
// Accepts folder names and the short names of activityLabel.txt (cereal, takeout, ...).
std::optional<int> activity_index(std::string_view name);

}  // namespace afford::dataset
