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

// How far below the mean of the right-handed subjects the left-handed one may fall (points), for
// sub-activities and affordances: the target of issue #19. Measured on this dataset (40 videos,
// ground-truth segments, honest folds): subject 4 was 61.8 / 79.1 % (sub-activity / affordance)
// with the recorded hands (`afford featurize --recorded-hands`) against 96.6-97.9 / 92.9-94.5 %
// for subjects 1 and 3; in the canonical hand 94.4 / 94.0 % against 97.8-97.9 / 93.4-94.1 %.
constexpr double kLeftHandedMargin = 5;

// High-level activity (issue #19): the true-label reference of every honest fold must reach the
// target (else the simulated activities are too alike to be told apart from their labels), and
// the figure from the predicted labels may fall at most kHighLevelFoldMargin points below it on
// a fold, kHighLevelMeanMargin points in the mean of the four. Each fold scores its subject's 10
// videos (a video is 10 points) with an activity SVM of ~40 rows, so one fold can lose a few
// videos to a handful of wrong segments; the mean over the 40 test videos is the steadier
// figure. Measured on this dataset (2026-12-17): predicted 90 / 90 / 90 / 60, reference 90 / 80
// / 90 / 90; with `--activity-training cvfold` the rows hold 3 of the 10 activities per subject
// and the reference itself falls far below the target. On 120 videos (3 per subject and
// activity, afford_evaluation/README.md) every fold reaches 80 from the predicted labels.
constexpr double kHighLevelTarget = 80;
constexpr double kHighLevelFoldMargin = 30;
constexpr double kHighLevelMeanMargin = 10;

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

// Every honest fold: `afford featurize` writes fold k's folder with bins fitted without subject
// k, and `afford evaluate --fold k` scores subject k there. The SSVM runs to convergence with the
// paper's C and epsilon (a capped run is not a fair test of the features); this is the slow part
// of the test, about 1 minute a fold on one core. The activity SVM is trained with
// `--activity-training truth+cvfold`: the true labels of the training subjects' videos (every
// activity) plus the fold SSVM's cvfold predictions (with one video per subject and activity those
// hold 3 of the 10 activities), C chosen on the predictions; the cross-subject default would add
// 3 SSVM trainings a fold. The high-level figure from the predicted labels is held against the
// true-label reference `afford evaluate` prints beside it: the same activity SVM training with every
// row's labels the true ones, scored on the test subject's true labels.
TEST_F(Pipeline, EveryHonestFoldBeatsMaxClassAndTheLeftHandedSubjectKeepsUp) {
  const fs::path seg = root / "seg_gt", feat = root / "features_gt";
  ASSERT_EQ(run_afford("segment " + (root / "rec").string() + " -o " + seg.string() + " -q").code, 0);
  ASSERT_EQ(run_afford("featurize " + (root / "rec").string() + " " + seg.string() + " -o " + feat.string() + " -q").code, 0);
  std::map<int, std::pair<double, double>> figures;  // subject -> affordance, sub-activity
  double high_level_mean = 0, reference_mean = 0;
  for (int k = 1; k <= 4; ++k) {
    const fs::path folder = feat / ("fold" + std::to_string(k)), results = root / ("results" + std::to_string(k));
    const CommandResult r = run_afford("evaluate " + folder.string() + " --folds " + (root / "rec" / "folds").string() +
                                       " --fold " + std::to_string(k) + " --out " + results.string() +
                                       " --rows full --activity-training truth+cvfold");
    ASSERT_EQ(r.code, 0) << r.out;
    std::smatch m;
    const std::regex line("fold " + std::to_string(k) + R"( \(subject ([0-9]+)\): affordance ([0-9.]+)\s+sub-activity ([0-9.]+)\s+high-level ([0-9.]+).*\[high-level from the true labels \(reference\): ([0-9.]+)\])");
    ASSERT_TRUE(std::regex_search(r.out, m, line)) << r.out;
    const int subject = std::stoi(m[1]);
    const double affordance = std::stod(m[2]), sub_activity = std::stod(m[3]);
    const double high_level = std::stod(m[4]), reference = std::stod(m[5]);
    // The simulated activities must be told apart from their true labels (else the simulator's
    // scripts are too alike), and the predicted labels must keep the high-level figure near that.
    EXPECT_GE(reference, kHighLevelTarget) << "true-label reference, subject " << subject << ":\n" << r.out;
    EXPECT_GE(high_level, reference - kHighLevelFoldMargin) << "high-level from predicted labels, subject " << subject << ":\n" << r.out;
    high_level_mean += high_level / 4;
    reference_mean += reference / 4;
    EXPECT_EQ(r.out.find("fold " + std::to_string(k % 4 + 1) + " (subject"), std::string::npos)
        << "--fold " << k << " evaluated another fold too:\n" << r.out;
    const auto d = dataset::read_features(folder);
    EXPECT_GT(sub_activity, max_class_share(d, subject) + 30) << r.out;
    EXPECT_GT(affordance, max_affordance_share(d, subject) + 15) << r.out;
    EXPECT_TRUE(fs::exists(results / "results.csv"));
    figures[subject] = {affordance, sub_activity};
  }
  // Subject 4 is the left-handed style. Its features are seen in the mirror (afford_features
  // handedness.hpp); without that its sub-activity accuracy fell 35 points below the others' (the
  // model had only seen right hands at work).
  ASSERT_EQ(figures.size(), 4u);
  EXPECT_GE(high_level_mean, reference_mean - kHighLevelMeanMargin) << "high-level over the 4 folds";
  double other_aff = 0, other_sub = 0;
  for (const auto& [subject, f] : figures)
    if (subject != 4) other_aff += f.first / 3, other_sub += f.second / 3;
  EXPECT_GT(figures[4].second, other_sub - kLeftHandedMargin) << "sub-activity, subject 4 against the mean of the others";
  EXPECT_GT(figures[4].first, other_aff - kLeftHandedMargin) << "affordance, subject 4 against the mean of the others";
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
