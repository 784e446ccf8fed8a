#include <gtest/gtest.h>

#include <afford_test_support/cad120.hpp>
#include <algorithm>
#include <map>
#include <set>

#include "afford_raw/label_files.hpp"
#include "afford_raw/parse_error.hpp"
#include "afford_test_support/temp_dir.hpp"

using afford::testing::TempDir;

using namespace afford::raw;
namespace fs = std::filesystem;

TEST(ActivityLabel, RoundTrip) {
  TempDir d;
  std::vector<ActivityLabel> a = {{"0123456789", "cereal", 3, {"bowl", "box", "milk"}},
                                  {"0000000001", "eating", 5, {"cup"}}};
  write_activity_labels(a, d.path / "activityLabel.txt");
  const auto r = read_activity_labels(d.path / "activityLabel.txt");
  ASSERT_EQ(r.size(), 2u);
  EXPECT_EQ(r[0].id, "0123456789");
  EXPECT_EQ(r[0].activity, "cereal");
  EXPECT_EQ(r[0].subject, 3);
  EXPECT_EQ(r[0].object_types, a[0].object_types);
  EXPECT_EQ(r[1].object_types, a[1].object_types);
}

TEST(ActivityLabel, MalformedLines) {
  const char* cases[][2] = {{"123,cereal,subject1,1:bowl,\n", "10-digit"},
                            {"0123456789,cereal\n", "fields"},
                            {"0123456789,cereal,person1,1:bowl,\n", "subject"},
                            {"0123456789,cereal,subject1,bowl,\n", "k:type"},
                            {"0123456789,cereal,subject1,2:bowl,\n", "numbered"},
                            {"0123456789,cereal,subject1,1:,\n", "type"}};
  for (auto& c : cases) {
    try {
      parse_activity_labels(c[0], "activityLabel.txt");
      ADD_FAILURE() << "accepted " << c[0];
    } catch (const ParseError& e) {
      EXPECT_NE(std::string(e.what()).find(c[1]), std::string::npos) << e.what();
      EXPECT_EQ(e.line(), 1);
    }
  }
}

TEST(Labeling, RoundTripKeepsGapsAndOverlaps) {
  TempDir d;
  std::vector<LabeledInterval> l = {{"0123456789", 1, 30, "reaching", {"reachable", "stationary"}},
                                    {"0123456789", 35, 60, "moving", {"movable", "stationary"}},
                                    {"0123456789", 58, 90, "placing", {"placeable", "stationary"}}};
  write_labeling(l, d.path / "labeling.txt");
  const auto r = read_labeling(d.path / "labeling.txt");
  ASSERT_EQ(r.size(), 3u);
  EXPECT_EQ(r[1].start_frame, 35);
  EXPECT_EQ(r[2].start_frame, 58);
  EXPECT_EQ(r[2].affordances, l[2].affordances);
}

TEST(Labeling, MalformedLines) {
  const char* cases[][2] = {{"0123456789,1,30\n", "fields"},
                            {"0123456789,a,30,reaching,reachable\n", "startFrame"},
                            {"0123456789,40,30,reaching,reachable\n", "range"},
                            {"0123456789,1,30,,reachable\n", "subactivity"},
                            {"0123456789,1,30,reaching,,movable\n", "affordance of object 1"}};
  for (auto& c : cases) {
    try {
      parse_labeling(std::string("0123456789,1,2,null,stationary\n") + c[0], "labeling.txt");
      ADD_FAILURE() << "accepted " << c[0];
    } catch (const ParseError& e) {
      EXPECT_NE(std::string(e.what()).find(c[1]), std::string::npos) << e.what();
      EXPECT_EQ(e.line(), 2) << e.what();
    }
  }
}

// The real label files: 124 videos, 1,191 segments (data README), 31 videos per subject.
TEST(RealLabelFiles, AllFoldersParse) {
  AFFORD_REQUIRE_CAD120(root, "annotations");
  std::set<std::string> ids, labeled;
  std::map<int, int> per_subject;
  std::size_t intervals = 0;
  for (const auto& subject : fs::directory_iterator(root)) {
    if (!subject.is_directory()) continue;
    for (const auto& act : fs::directory_iterator(subject.path())) {
      for (const auto& a : read_activity_labels(act.path() / "activityLabel.txt")) {
        ids.insert(a.id);
        ++per_subject[a.subject];
        EXPECT_GE(a.object_types.size(), 1u);
      }
      const auto l = read_labeling(act.path() / "labeling.txt");
      intervals += l.size();
      for (const auto& i : l) labeled.insert(i.id);
    }
  }
  EXPECT_EQ(ids.size(), 124u);
  EXPECT_EQ(intervals, 1191u);
  EXPECT_EQ(labeled, ids);
  EXPECT_EQ(per_subject, (std::map<int, int>{{1, 31}, {3, 31}, {4, 31}, {5, 31}}));
}

TEST(RealLabelFiles, ConcatenatedActivityLabels) {
  AFFORD_REQUIRE_CAD120(file, "annotations/activityLabel_all.txt");
  EXPECT_EQ(read_activity_labels(file).size(), 124u);
}

TEST(RealLabelFiles, TruncatedCopyIsRejectedWithLine) {
  AFFORD_REQUIRE_CAD120(file, "annotations/Subject1_annotations/making_cereal/labeling.txt");
  std::ifstream in(file);
  std::string text((std::istreambuf_iterator<char>(in)), {});
  const auto cut = text.find('\n', text.size() / 2);
  TempDir d;
  // Cut in the middle of a line, right after its id and start frame.
  const auto line_start = text.rfind('\n', cut - 1) + 1;
  const auto damaged = d.write("labeling.txt", text.substr(0, line_start + 13));
  const int line = static_cast<int>(std::count(text.begin(), text.begin() + line_start, '\n')) + 1;
  try {
    read_labeling(damaged);
    FAIL();
  } catch (const ParseError& e) {
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_EQ(e.file(), damaged);
  }
}

#include "afford_raw/recording_folders.hpp"

TEST(RecordingFolders, FindsEveryVideoOfTheRealTree) {
  AFFORD_REQUIRE_CAD120(root, "annotations");
  const auto rec = find_recordings(root);
  EXPECT_EQ(rec.size(), 124u);
  std::size_t intervals = 0;
  for (const auto& r : rec) intervals += r.intervals.size();
  EXPECT_EQ(intervals, 1191u);
}

TEST(RecordingFolders, RejectsLabelsOfUnknownVideos) {
  TempDir d;
  d.write("activityLabel.txt", "0123456789,cereal,subject1,1:bowl,\n");
  d.write("labeling.txt", "0123456789,1,5,null,stationary\n0000000009,1,5,null,stationary\n");
  EXPECT_THROW(find_recordings(d.path), ParseError);
  d.write("labeling.txt", "0123456789,1,5,null,stationary\n");
  const auto r = find_recordings(d.path);
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0].intervals.size(), 1u);
}
