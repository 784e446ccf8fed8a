// RecordingTruth on a recording tree written here (activityLabel.txt, labeling.txt): a segment
// takes the interval covering most of its frames, its affordances per object; the activity and
// subject are the recording's; unknown videos and empty ranges are refused by name.
#include <gtest/gtest.h>
#include <unistd.h>

#include "afford_assist/recording_truth.hpp"
#include "afford_dataset/labels.hpp"
#include "afford_raw/label_files.hpp"

namespace fs = std::filesystem;
using afford::assist::RecordingTruth;
using afford::assist::TruthSegment;

namespace {

struct Tree {
  fs::path root = fs::temp_directory_path() / ("recording_truth_" + std::to_string(getpid()));
  Tree() {
    fs::create_directories(root / "microwaving_food");
    afford::raw::write_activity_labels({{"0000000001", "microwave", 3, {"bowl", "microwave"}}},
                                       root / "microwaving_food" / "activityLabel.txt");
    afford::raw::write_labeling({{"0000000001", 1, 10, "reaching", {"reachable", "stationary"}},
                                 {"0000000001", 11, 30, "opening", {"stationary", "openable"}}},
                                root / "microwaving_food" / "labeling.txt");
  }
  ~Tree() { fs::remove_all(root); }
};

int index_of(std::optional<int> i) { return i.value_or(-99); }

}  // namespace

TEST(RecordingTruth, ASegmentTakesTheIntervalCoveringMostOfItsFrames) {
  Tree t;
  const RecordingTruth truth(t.root);
  EXPECT_EQ(truth.videos(), 1u);
  TruthSegment s;
  s.video_id = "0000000001";
  truth.fill(s, 1, 8);
  EXPECT_EQ(s.subject, 3);
  EXPECT_EQ(s.activity, index_of(afford::dataset::activity_index("microwaving_food")));
  EXPECT_EQ(s.sub_activity, index_of(afford::dataset::sub_activity_index("reaching")));
  ASSERT_EQ(s.affordances.size(), 2u);
  EXPECT_EQ(s.affordances[0], index_of(afford::dataset::affordance_index("reachable")));
  EXPECT_EQ(s.affordances[1], index_of(afford::dataset::affordance_index("stationary")));
  // Frames 6..20: 5 in the first interval, 10 in the second.
  truth.fill(s, 6, 20);
  EXPECT_EQ(s.sub_activity, index_of(afford::dataset::sub_activity_index("opening")));
  EXPECT_EQ(s.affordances[1], index_of(afford::dataset::affordance_index("openable")));
  // No labelled frame: unknown, the activity still known.
  truth.fill(s, 40, 50);
  EXPECT_EQ(s.sub_activity, -1);
  EXPECT_EQ(s.affordances, (std::vector<int>{-1, -1}));
  EXPECT_EQ(s.activity, index_of(afford::dataset::activity_index("microwaving_food")));
}

TEST(RecordingTruth, RefusesUnknownVideosEmptyRangesAndEmptyTrees) {
  Tree t;
  const RecordingTruth truth(t.root);
  TruthSegment s;
  s.video_id = "0000000002";
  try {
    truth.fill(s, 1, 5);
    FAIL() << "an unknown video was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("0000000002"), std::string::npos) << e.what();
  }
  s.video_id = "0000000001";
  EXPECT_THROW(truth.fill(s, 9, 3), std::invalid_argument);
  EXPECT_THROW(truth.fill(s, 0, 3), std::invalid_argument);
  const fs::path empty = t.root / "empty";
  fs::create_directories(empty);
  EXPECT_THROW(RecordingTruth{empty}, std::invalid_argument);
}
