// simulate 40 videos (10 activities x 4 subject styles) -> segment with every method ->
// featurize (bins fitted on the training subjects of each fold) -> evaluate, all through the
// `afford` command line as a user runs it.
#include <gtest/gtest.h>

#include <afford_test_support/run_command.hpp>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <regex>
#include <string>

#include "afford_dataset/labels.hpp"
#include "afford_dataset/mat_file.hpp"

namespace fs = std::filesystem;
using namespace afford;

namespace {

using afford::testing::CommandResult;

CommandResult run_afford(const std::string& args) {
  return afford::testing::run_command(std::string(AFFORD_BIN) + " " + args);
}

struct Pipeline : ::testing::Test {
  static fs::path root;
  static void SetUpTestSuite() {
    root = fs::temp_directory_path() / ("afford_e2e_" + std::to_string(std::random_device{}()));
    const CommandResult r = run_afford("simulate " + (root / "rec").string() + " -q");
    ASSERT_EQ(r.code, 0) << r.out;
  }
  static void TearDownTestSuite() { fs::remove_all(root); }
};
fs::path Pipeline::root;

// The fraction of the most frequent sub-activity among the fold's test videos (max class).
double max_class_share(const dataset::Dataset& d, int subject) {
  std::map<int, int> count;
  int total = 0;
  for (const auto& v : d.videos)
    if (v.subject == subject)
      for (const auto& s : v.segments) { ++count[s.sub_activity]; ++total; }
  int best = 0;
  for (const auto& [c, n] : count) best = std::max(best, n);
  return total ? 100.0 * best / total : 0;
}

// The same for the affordances of the labelled object-segments.
double max_affordance_share(const dataset::Dataset& d, int subject) {
  std::map<int, int> count;
  int total = 0;
  for (const auto& v : d.videos)
    if (v.subject == subject)
      for (const auto& s : v.segments)
        for (int a : s.affordances)
          if (a != dataset::kUnlabeled) { ++count[a]; ++total; }
  int best = 0;
  for (const auto& [c, n] : count) best = std::max(best, n);
  return total ? 100.0 * best / total : 0;
}

}  // namespace

TEST_F(Pipeline, SimulatesFortyVideosOfTenActivitiesAndFourSubjects) {
  int videos = 0;
  std::map<std::string, int> per_subject;
  for (const auto& s : fs::directory_iterator(root / "rec")) {
    if (s.path().filename() == "folds") continue;
    int acts = 0;
    for (const auto& a : fs::directory_iterator(s.path())) {
      ++acts;
      for (const auto& f : fs::directory_iterator(a.path())) {
        const auto name = f.path().filename().string();
        if (name.size() == 14 && name.substr(10) == ".txt") ++videos, ++per_subject[s.path().filename().string()];
      }
    }
    EXPECT_EQ(acts, 10) << s.path();
  }
  EXPECT_EQ(videos, 40);
  EXPECT_EQ(per_subject.size(), 4u);
}

TEST_F(Pipeline, EverySegmentationMethodGivesAFeaturesFolder) {
  const std::pair<const char*, const char*> methods[] = {
      {"gt", "--method gt"}, {"uniform_20_0", "--method uniform --size 20"},
      {"m1_500", "--method m1 --k 500"}, {"m2_500", "--method m2 --k 500"},
      {"m1_100_code", "--method m1 --k 100 --released-code"}};
  for (const auto& [name, args] : methods) {
    const fs::path seg = root / "seg" / name, feat = root / "features" / name;
    CommandResult r = run_afford("segment " + (root / "rec").string() + " -o " + seg.string() + " " + args + " -q");
    ASSERT_EQ(r.code, 0) << r.out;
    r = run_afford("featurize " + (root / "rec").string() + " " + seg.string() + " -o " + feat.string() + " -q");
    ASSERT_EQ(r.code, 0) << r.out;
    for (int k = 1; k <= 4; ++k) {
      const auto d = dataset::read_features(feat / ("fold" + std::to_string(k)));
      EXPECT_EQ(d.videos.size(), 40u) << name;
      std::size_t segments = 0;
      for (const auto& v : d.videos) segments += v.segments.size();
      EXPECT_GT(segments, 200u) << name;
    }
  }
}

TEST_F(Pipeline, EvaluateBeatsMaxClassByFar) {
  const fs::path seg = root / "seg_gt", feat = root / "features_gt";
  ASSERT_EQ(run_afford("segment " + (root / "rec").string() + " -o " + seg.string() + " -q").code, 0);
  ASSERT_EQ(run_afford("featurize " + (root / "rec").string() + " " + seg.string() + " -o " + feat.string() + " -q").code, 0);
  // Fold 1's folder has bins fitted without subject 1: its fold-1 result is the honest one.
  // The SSVM runs to convergence with the paper's C and epsilon (a capped run is not a fair test
  // of the features); this is the slow part of the test, about 1 minute a fold on one core. The
  // activity SVM is trained on cvfold predictions: the cross-subject default would add 6 SSVM
  // trainings, and only the node labels are checked here.
  const CommandResult r = run_afford("evaluate " + (feat / "fold1").string() + " --folds " + (root / "rec" / "folds").string() +
                       " --out " + (root / "results").string() + " --rows full --activity-training cvfold");
  ASSERT_EQ(r.code, 0) << r.out;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(r.out, m, std::regex(R"(fold 1 \(subject 1\): affordance ([0-9.]+)\s+sub-activity ([0-9.]+))")))
      << r.out;
  const double affordance = std::stod(m[1]), sub_activity = std::stod(m[2]);
  const auto d = dataset::read_features(feat / "fold1");
  const double max_class = max_class_share(d, 1);
  EXPECT_GT(sub_activity, max_class + 30) << r.out;
  EXPECT_GT(affordance, max_affordance_share(d, 1) + 15) << r.out;
  EXPECT_TRUE(fs::exists(root / "results" / "results.csv"));
}

TEST_F(Pipeline, BadInputsGiveClearErrors) {
  // A missing recordings folder.
  CommandResult r = run_afford("segment " + (root / "nowhere").string() + " -o " + (root / "x").string());
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.out.find("nowhere"), std::string::npos) << r.out;
  // A truncated skeleton file in a copy of one activity folder: the error names file and line.
  const fs::path src = root / "rec" / "Subject1_annotations" / "picking_objects";
  const fs::path bad = root / "bad" / "picking_objects";
  fs::create_directories(bad.parent_path());
  fs::copy(src, bad, fs::copy_options::recursive);
  fs::path skeleton;
  for (const auto& f : fs::directory_iterator(bad))
    if (f.path().filename().string().size() == 14) skeleton = f.path();
  ASSERT_FALSE(skeleton.empty());
  {
    std::string text;
    {
      std::ifstream in(skeleton);
      text.assign(std::istreambuf_iterator<char>(in), {});
    }
    std::ofstream(skeleton, std::ios::trunc) << text.substr(0, text.size() / 2);
  }
  ASSERT_EQ(run_afford("segment " + bad.string() + " -o " + (root / "bad_seg").string() + " -q").code, 0);
  r = run_afford("featurize " + bad.string() + " " + (root / "bad_seg").string() + " -o " + (root / "bad_feat").string());
  EXPECT_EQ(r.code, 1) << r.out;
  EXPECT_NE(r.out.find(skeleton.filename().string() + ":"), std::string::npos) << r.out;
  // An unknown method is a usage error.
  r = run_afford("segment " + bad.string() + " -o " + (root / "x").string() + " --method m3");
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("--method"), std::string::npos) << r.out;
}
