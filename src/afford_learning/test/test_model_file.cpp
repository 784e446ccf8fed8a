// Model files: a saved model reloads bit for bit and gives identical predictions; damaged,
// truncated, wrong-version, wrong-dimension and wrong-layout models are refused clearly.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "afford_inference/engine.hpp"
#include "afford_learning/model/model_file.hpp"
#include "afford_learning/model/mrf_problem.hpp"
#include "afford_mrf/feature_map.hpp"
#include "afford_test_support/synthetic_videos.hpp"
#include "afford_test_support/temp_dir.hpp"

using namespace afford;
using namespace afford::learning;
namespace fs = std::filesystem;

namespace {

using afford::testing::TempDir;

MrfModel trained_model(const dataset::Dataset& data) {
  MrfModel m;
  m.layout = data.layout;
  m.options = mrf::ModelOptions::full();
  mrf::FeatureMap fm(m.layout, m.options);
  std::vector<const dataset::Video*> videos;
  for (const auto& v : data.videos) {
    videos.push_back(&v);
    m.training_videos.push_back(v.id);
  }
  MrfProblem problem(videos, fm, inference::make_engine("qpbo"));
  CuttingPlaneOptions opt;
  opt.jobs = 1;
  const auto res = train_cutting_plane(problem, opt);
  m.w = res.w;
  m.iterations = res.iterations;
  m.converged = res.converged;
  m.primal = res.primal;
  m.dual = res.dual;
  m.segmentation = "synthetic";
  m.features_source = data.source;
  std::vector<std::vector<double>> x;
  std::vector<int> y;
  // A feature set other than the default: the file must say which one the weights read.
  const auto features = ActivityFeatureOptions::parse("frac,chunks=2,bigrams,occ=5");
  for (int i = 0; i < 20; ++i) {
    x.push_back(std::vector<double>(activity_feature_count(features), 0.0));
    x.back()[i % 10] = 1.0;
    y.push_back(i % 10);
  }
  ActivityTrainingOptions ao;
  ao.C_grid = {1.0};
  m.activity = train_activity_classifier(x, y, ao);
  m.activity->features = features;
  return m;
}

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void write(const fs::path& p, const std::string& s) { std::ofstream(p) << s; }

// Expects load_model to throw a ModelError whose message names the file and contains `what`.
void expect_refused(const fs::path& p, const std::string& what) {
  try {
    load_model(p);
    ADD_FAILURE() << "model accepted: " << p;
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find(p.string()), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
  }
}

}  // namespace

TEST(ModelFile, ReloadsExactlyAndPredictsTheSame) {
  TempDir tmp;
  const auto data = synthetic::make_dataset(8, 21);
  const auto m = trained_model(data);
  const auto file = tmp.path / "full.model";
  save_model(m, file);
  const auto back = load_model(file);
  EXPECT_EQ(back.w, m.w);  // %.17g round-trips doubles exactly
  EXPECT_EQ(back.training_videos, m.training_videos);
  EXPECT_EQ(back.options, m.options);
  EXPECT_EQ(back.layout, m.layout);
  EXPECT_EQ(back.C, m.C);
  EXPECT_EQ(back.iterations, m.iterations);
  ASSERT_TRUE(back.activity.has_value());
  EXPECT_EQ(back.activity->svm.weights(), m.activity->svm.weights());
  EXPECT_EQ(back.activity->features, m.activity->features);
  mrf::FeatureMap fm(m.layout, m.options), fm_back(back.layout, back.options);
  auto exact = inference::make_engine("exact");
  for (const auto& v : data.videos) {
    const auto a = predict(v, fm, m.w, *exact), b = predict(v, fm_back, back.w, *exact);
    EXPECT_EQ(a.sub_activity, b.sub_activity);
    EXPECT_EQ(a.affordance, b.affordance);
  }
  EXPECT_NO_THROW(check_fits(back, data, file.string()));
}

TEST(ModelFile, RefusesDamagedModels) {
  TempDir tmp;
  const auto data = synthetic::make_dataset(4, 2);
  const auto file = tmp.path / "good.model";
  save_model(trained_model(data), file);
  const std::string good = read(file);

  const auto truncated = tmp.path / "truncated.model";
  write(truncated, good.substr(0, good.size() / 2));
  expect_refused(truncated, "truncated");

  auto replace = [&](const std::string& from, const std::string& to, const std::string& name) {
    std::string s = good;
    const auto at = s.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    s.replace(at, from.size(), to);
    const auto p = tmp.path / name;
    write(p, s);
    return p;
  };
  expect_refused(replace("afford-mrf-model 1", "afford-mrf-model 7", "version.model"),
                 "format version");
  const int dim = mrf::FeatureMap(data.layout, mrf::ModelOptions::full()).dimension();
  expect_refused(replace("dimension " + std::to_string(dim), "dimension " + std::to_string(dim + 1),
                         "dimension.model"),
                 "dimension");
  expect_refused(replace("temporal_edges=1", "temporal_edges=0", "switches.model"),
                 "does not match its switches");
  expect_refused(replace("movable stationary", "stationary movable", "labels.model"),
                 "label map");
  expect_refused(replace("\nend\n", "\n", "noend.model"), "end");
  expect_refused(tmp.path / "missing.model", "cannot open");
}

TEST(ModelFile, RefusesWrongDimensionsOnSaveAndWrongLayoutOnUse) {
  TempDir tmp;
  const auto data = synthetic::make_dataset(4, 8);
  auto m = trained_model(data);
  m.w.pop_back();
  EXPECT_THROW(save_model(m, tmp.path / "short.model"), ModelError);

  // A model for the released layout cannot label the synthetic (small-layout) data.
  MrfModel released;
  released.w.assign(mrf::FeatureMap(released.layout, released.options).dimension(), 0.0);
  try {
    check_fits(released, data, "released.model");
    ADD_FAILURE() << "wrong layout accepted";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("does not fit the data"), std::string::npos) << e.what();
  }
}
