// `afford plan-eval` as a user runs it: missing models, a model trained on its own test subject,
// and a full run on the real data with four stand-in fold models whose every object label is
// "movable" (weight 1 on an object-node feature of class movable, no activity classifier), so the
// predicted constraints are known: every instance movable and none kept upright, no task chosen.
#include <gtest/gtest.h>

#include <afford_test_support/cad120.hpp>
#include <afford_test_support/run_command.hpp>

#include <filesystem>
#include <map>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include "afford_dataset/dataset.hpp"
#include "afford_learning/model/model_file.hpp"
#include "afford_mrf/feature_map.hpp"
#include "afford_test_support/temp_dir.hpp"

namespace fs = std::filesystem;

namespace {

afford::testing::CommandResult run(const std::string& args) {
  return afford::testing::run_command(std::string(AFFORD_BIN) + " " + args);
}

using afford::testing::TempDir;

// Stand-in fold models: all-movable labels; `trained_on` goes into fold 2's training videos;
// `meal_always`: an activity classifier that says having_meal (margin 1) for every video.
void write_models(const fs::path& dir, const std::string& trained_on = "", bool meal_always = false) {
  for (int k = 1; k <= 4; ++k) {
    afford::learning::MrfModel m;
    m.w.assign(afford::mrf::FeatureMap(m.layout, m.options).dimension(), 0.0);
    m.w[0] = 1.0;  // object node feature 0 for class 0 ("movable")
    m.segmentation = "groundtruth";
    if (k == 2 && !trained_on.empty()) m.training_videos = {trained_on};
    if (meal_always) {
      afford::learning::ActivityClassifier c;
      const int d = afford::learning::activity_feature_count(c.features);
      std::vector<double> w(afford::dataset::kNumActivities * (d + 1), 0.0);
      w[*afford::dataset::activity_index("having_meal") * (d + 1) + d] = 1.0;  // its bias
      c.svm = afford::learning::LinearMulticlass(w, afford::dataset::kNumActivities, d, true);
      m.activity = c;
    }
    afford::learning::save_model(m, dir / ("full_fold" + std::to_string(k) + ".model"));
  }
}

std::vector<std::string> lines_of(const fs::path& file) {
  std::ifstream in(file);
  std::vector<std::string> out;
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

}  // namespace

TEST(PlanEvalVerb, HelpAndMissingModels) {
  const auto help = run("plan-eval --help");
  EXPECT_EQ(help.code, 0);
  EXPECT_NE(help.out.find("Using Affordances"), std::string::npos) << help.out;
  TempDir tmp;
  const auto r = run("plan-eval " + tmp.path.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("full_fold1.model"), std::string::npos) << r.out;
}

TEST(PlanEvalVerb, RefusesAModelTrainedOnItsTestSubject) {
  AFFORD_REQUIRE_CAD120(features, "features/groundtruth/CAD120.mat");
  AFFORD_REQUIRE_CAD120(folds, "folds/fold2.txt");
  TempDir tmp;
  std::ifstream list(folds);
  std::string first;
  list >> first;
  const std::string id = fs::path(first).stem().string();
  write_models(tmp.path, id);
  const auto r = run("plan-eval " + tmp.path.string() + " " + features.parent_path().string());
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("fold 2 model was trained on its test video " + id), std::string::npos)
      << r.out;
}

TEST(PlanEvalVerb, AllMovableModelsGiveKnownConstraints) {
  AFFORD_REQUIRE_CAD120(features, "features/groundtruth/CAD120.mat");
  AFFORD_REQUIRE_CAD120(annotations, "annotations");
  TempDir tmp;
  write_models(tmp.path);
  const auto out = tmp.path / "out";
  const auto r = run("plan-eval " + tmp.path.string() + " " + features.parent_path().string() +
                     " --out " + out.string() + " --jobs 2");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("| object movement |"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("has no activity classifier"), std::string::npos) << r.out;

  const auto data = afford::dataset::read_features(features.parent_path());
  const auto folds = afford::dataset::read_folds(features.parent_path() / "../../folds", data);
  std::size_t objects = 0;
  for (const auto& id : folds.all_ids()) objects += data.find(id)->num_objects;
  const auto instances = lines_of(out / "planning_instances.csv");
  ASSERT_EQ(instances.size(), objects + 1);
  // columns: ...,single_movable,single_upright,multi_movable,multi_upright,multi_videos
  for (std::size_t i = 1; i < instances.size(); ++i) {
    std::vector<std::string> f;
    std::stringstream ss(instances[i]);
    for (std::string x; std::getline(ss, x, ',');) f.push_back(x);
    ASSERT_EQ(f.size(), 14u) << instances[i];
    EXPECT_EQ(f[9], "1") << instances[i];
    EXPECT_EQ(f[10], "0") << instances[i];
    EXPECT_EQ(f[11], "1") << instances[i];
    EXPECT_EQ(f[12], "0") << instances[i];
  }
  const auto videos = lines_of(out / "planning_videos.csv");
  ASSERT_EQ(videos.size(), 125u);
  for (std::size_t i = 1; i < videos.size(); ++i)
    EXPECT_NE(videos[i].find(",none,0,activity_unknown,"), std::string::npos) << videos[i];
  EXPECT_TRUE(fs::is_regular_file(out / "planning.md"));
}

// Every video read as having meal, every object movable: clear the table is carried out on the
// last segment of every video that shows a cup, bowl or plate (never before: it waits for the
// end), and only there; right for the having-meal videos, wrong for the others.
TEST(PlanEvalVerb, OnlineDecisionsWithAnAlwaysMealClassifier) {
  AFFORD_REQUIRE_CAD120(features, "features/groundtruth/CAD120.mat");
  AFFORD_REQUIRE_CAD120(annotations, "annotations");
  TempDir tmp;
  write_models(tmp.path, "", true);
  const auto r = run("plan-eval " + tmp.path.string() + " " + features.parent_path().string() +
                     " --online --jobs 2");
  ASSERT_EQ(r.code, 0) << r.out;
  const auto labels = afford::dataset::read_label_files(annotations);
  const auto data = afford::dataset::read_features(features.parent_path());
  const auto folds = afford::dataset::read_folds(features.parent_path() / "../../folds", data);
  std::map<std::string, int> videos, with_dish;
  for (const auto& id : folds.all_ids()) {
    const auto* lv = labels.find(id);
    ASSERT_NE(lv, nullptr) << id;
    const std::string activity(afford::dataset::kActivityNames[lv->activity]);
    ++videos[activity];
    bool dish = false;
    for (const auto& t : lv->object_types) dish = dish || t == "cup" || t == "bowl" || t == "plate";
    with_dish[activity] += dish;
  }
  for (const auto& [activity, n] : videos) {
    const bool meal = activity == "having_meal";
    // | activity | expected | videos | carried out | mean fraction | wrong |
    std::ostringstream want;
    if (meal)
      want << "| having_meal | clear_table | " << n << " | " << with_dish[activity] << " | 1 | 0 |";
    else
      want << " | " << n << " | " << (activity == "making_cereal" || activity == "taking_medicine"
                                          ? "0 | - | "
                                          : "- | - | ")
           << with_dish[activity] << " |";
    const auto online = r.out.find("Online:");
    ASSERT_NE(online, std::string::npos) << r.out;
    const auto line_at = r.out.find("| " + activity + " |", online);
    ASSERT_NE(line_at, std::string::npos) << activity;
    const auto line = r.out.substr(line_at, r.out.find('\n', line_at) - line_at);
    EXPECT_NE(line.find(want.str()), std::string::npos) << line << "\nwanted: " << want.str();
  }
}
