// The real label files (annotations/) and folds, cross-checked against the released features:
// counts and quirks of the data README, and the same labels, activities and subjects as the .mat.
#include <fstream>
#include <set>
#include <sstream>

#include <gtest/gtest.h>

#include <afford_test_support/cad120.hpp>

#include "afford_dataset/error.hpp"
#include "afford_dataset/folds.hpp"
#include "afford_dataset/label_files.hpp"
#include "afford_dataset/labels.hpp"
#include "afford_dataset/mat_file.hpp"
#include "afford_test_support/temp_dir.hpp"

namespace ad = afford::dataset;
namespace fs = std::filesystem;

namespace {

bool notes_mention(const std::vector<std::string>& notes, const std::string& what) {
  for (const auto& n : notes) if (n.find(what) != std::string::npos) return true;
  return false;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace

TEST(LabelFiles, CountsAndQuirksOfTheReadme) {
  AFFORD_REQUIRE_CAD120(root, "annotations");
  const ad::LabelSet set = ad::read_label_files(root);
  EXPECT_EQ(set.videos.size(), 124u);
  EXPECT_EQ(set.num_segments(), 1191u);
  // Gaps and overlaps the README names are reported, the segments kept.
  for (const char* id : {"1204174554", "1204142616", "1130151154"})
    EXPECT_TRUE(notes_mention(set.notes, id)) << id;
  EXPECT_GE(set.gap_count + set.overlap_count, 3);
  std::set<std::string> subjects_seen;
  for (const auto& v : set.videos) {
    EXPECT_FALSE(v.segments.empty()) << v.id;
    for (const auto& s : v.segments) {
      EXPECT_EQ(static_cast<int>(s.affordances.size()), v.num_objects()) << v.id;
      EXPECT_LE(s.start_frame, s.end_frame);
    }
    if (v.activity == *ad::activity_index("having_meal")) {
      EXPECT_EQ(v.object_types.size(), 1u) << v.id;
    }
    EXPECT_TRUE(v.subject == 1 || v.subject == 3 || v.subject == 4 || v.subject == 5) << v.id;
  }
  const ad::LabeledVideo* v = set.find("0126141638");
  ASSERT_NE(v, nullptr);
  EXPECT_EQ(v->activity_name, "cereal");
  EXPECT_EQ(v->object_types, (std::vector<std::string>{"bowl", "box", "milk"}));
  EXPECT_EQ(v->subject, 5);
}

// Label files and the ground-truth features agree: same activity and subject for the 124 videos,
// the same sub-activity and affordance (slot k = object k) per segment, except the five videos
// whose last annotated segment is missing in the features (data README).
TEST(LabelFiles, AgreeWithGroundTruthFeatures) {
  AFFORD_REQUIRE_CAD120(root, "annotations");
  AFFORD_REQUIRE_CAD120(mat, "features/groundtruth/CAD120.mat");
  const ad::LabelSet set = ad::read_label_files(root);
  const ad::Dataset ds = ad::read_mat(mat);
  const std::map<std::string, std::string> lacking = {
      {"0129112342", "null"}, {"0511141007", "null"}, {"0511141231", "null"},
      {"1204173846", "placing"}, {"1204174740", "placing"}};
  std::size_t feature_segments = 0;
  for (const auto& lv : set.videos) {
    const ad::Video* v = ds.find(lv.id);
    ASSERT_NE(v, nullptr) << lv.id;
    EXPECT_EQ(v->activity, lv.activity) << lv.id;
    EXPECT_EQ(v->subject, lv.subject) << lv.id;
    EXPECT_EQ(v->num_objects, lv.num_objects()) << lv.id;
    feature_segments += v->segments.size();
    const auto it = lacking.find(lv.id);
    if (it != lacking.end()) {
      ASSERT_EQ(lv.segments.size(), v->segments.size() + 1) << lv.id;
      EXPECT_EQ(lv.segments.back().sub_activity, *ad::sub_activity_index(it->second)) << lv.id;
    } else {
      ASSERT_EQ(lv.segments.size(), v->segments.size()) << lv.id;
    }
    for (std::size_t s = 0; s < v->segments.size(); ++s) {
      EXPECT_EQ(v->segments[s].sub_activity, lv.segments[s].sub_activity) << lv.id << " segment " << s + 1;
      EXPECT_EQ(v->segments[s].affordances, lv.segments[s].affordances) << lv.id << " segment " << s + 1;
    }
  }
  EXPECT_EQ(feature_segments, 1186u);  // 1,191 - 5
  EXPECT_EQ(ds.find("0505003751") != nullptr && set.find("0505003751") == nullptr, true);
}

// Damaged copies of the real files: the quirks the README warns of are handled, anything unknown
// fails naming file, video and line.
TEST(LabelFiles, QuirksOnDamagedCopies) {
  AFFORD_REQUIRE_CAD120(folder, "annotations/Subject1_annotations/having_meal");
  afford::testing::TempDir dir;
  fs::copy(folder / "activityLabel.txt", dir / "activityLabel.txt");
  std::string lab = slurp(folder / "labeling.txt");
  const ad::LabelSet clean = [&] { ad::LabelSet s; ad::read_label_folder(folder, s); return s; }();

  // An END line, "eatable" in place of the first affordance, and an extra food column.
  const std::size_t first_nl = lab.find('\n');
  std::string first = lab.substr(0, first_nl);
  const std::size_t last_comma = first.rfind(',');
  const std::string video = first.substr(0, 10);
  first = first.substr(0, last_comma) + ",eatable";
  std::ofstream(dir / "labeling.txt") << first << "\n" << lab.substr(first_nl + 1) << "END\n";
  ad::LabelSet set;
  ad::read_label_folder(dir.path, set);
  EXPECT_EQ(set.num_segments(), clean.num_segments());
  EXPECT_EQ(set.eatable_count, 1);
  EXPECT_TRUE(notes_mention(set.notes, "eatable"));
  EXPECT_EQ(set.find(video)->segments[0].affordances[0], ad::kUnlabeled);
  EXPECT_EQ(set.find(video)->segments[0].affordance_names[0], "eatable");

  // An unknown affordance.
  std::ofstream(dir / "labeling.txt") << first.substr(0, first.rfind(',')) << ",edible\n";
  try {
    ad::LabelSet bad;
    ad::read_label_folder(dir.path, bad);
    FAIL() << "no error";
  } catch (const ad::Error& e) {
    EXPECT_EQ(e.file(), (dir / "labeling.txt").string());
    EXPECT_EQ(e.video(), video);
    EXPECT_NE(e.problem().find("line 1"), std::string::npos);
    EXPECT_NE(e.problem().find("edible"), std::string::npos);
  }
  // An unknown sub-activity and an unknown activity.
  std::ofstream(dir / "labeling.txt") << video << ",1,10,dancing,stationary\n";
  EXPECT_THROW({ ad::LabelSet s; ad::read_label_folder(dir.path, s); }, ad::Error);
  std::ofstream(dir / "labeling.txt") << lab;
  std::ofstream(dir / "activityLabel.txt") << video << ",juggling,subject1,1:cup,\n";
  EXPECT_THROW({ ad::LabelSet s; ad::read_label_folder(dir.path, s); }, ad::Error);
}

TEST(Folds, ProtocolOfTheAuthors) {
  AFFORD_REQUIRE_CAD120(folds_dir, "folds");
  AFFORD_REQUIRE_CAD120(mat, "features/groundtruth/CAD120.mat");
  const ad::Dataset ds = ad::read_mat(mat);
  const ad::Folds f = ad::read_folds(folds_dir, ds);
  std::set<int> subjects;
  std::set<std::string> all;
  for (int k = 0; k < 4; ++k) {
    const ad::Fold& fold = f.folds[k];
    EXPECT_EQ(fold.fold.size(), 21u);
    EXPECT_EQ(fold.cvfold.size(), 10u);
    EXPECT_EQ(fold.train.size(), 63u);
    EXPECT_EQ(fold.held_out.size(), 30u);
    subjects.insert(fold.subject);
    // The test set is exactly the subject's 31 videos of the features.
    const std::vector<std::string> test_ids = fold.test();
    std::set<std::string> test(test_ids.begin(), test_ids.end()), of_subject;
    for (const auto& v : ds.videos) if (v.subject == fold.subject) of_subject.insert(v.id);
    EXPECT_EQ(test, of_subject) << "fold " << k + 1;
    for (const auto& id : fold.train) EXPECT_NE(ds.find(id)->subject, fold.subject);
    for (const auto& id : fold.held_out) EXPECT_NE(ds.find(id)->subject, fold.subject);
    all.insert(test.begin(), test.end());
  }
  EXPECT_EQ(subjects, (std::set<int>{1, 3, 4, 5}));
  EXPECT_EQ(f.folds[0].subject, 1);  // fold 1 holds 1204142055 of Subject1
  EXPECT_EQ(all.size(), 124u);
  EXPECT_EQ(f.left_out(ds), std::vector<std::string>{"0505003751"});
  EXPECT_TRUE(notes_mention(f.notes, "0505003751"));
}

TEST(Folds, BadListsFail) {
  AFFORD_REQUIRE_CAD120(folds_dir, "folds");
  afford::testing::TempDir dir;
  for (const auto& e : fs::directory_iterator(folds_dir)) fs::copy(e.path(), dir / e.path().filename().string());
  // A video in two folds.
  const std::string id = slurp(dir / "fold1.txt").substr(0, slurp(dir / "fold1.txt").find('\n'));
  std::ofstream(dir / "cvfold2.txt", std::ios::app) << id << "\n";
  EXPECT_THROW(ad::read_folds(dir.path), ad::Error);
  // A missing list.
  fs::remove(dir / "cvfold2.txt");
  try {
    ad::read_folds(dir.path);
    FAIL() << "no error";
  } catch (const ad::Error& e) {
    EXPECT_NE(e.file().find("cvfold2.txt"), std::string::npos) << e.what();
  }
  // A line that names no video file.
  std::ofstream(dir / "cvfold2.txt") << "not-a-video\n";
  EXPECT_THROW(ad::read_folds(dir.path), ad::Error);
}
