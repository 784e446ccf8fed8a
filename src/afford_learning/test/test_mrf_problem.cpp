// The MRF learning problem end to end on synthetic videos: the SSVM with the exact and the QPBO
// oracle reaches zero training loss when tell-tale features make the labels separable, and the
// dual stays below the primal.
#include <gtest/gtest.h>

#include "afford_inference/engine.hpp"
#include "afford_learning/mrf_problem.hpp"
#include "afford_mrf/loss.hpp"
#include "afford_learning/testing/synthetic_videos.hpp"

using namespace afford;
using namespace afford::learning;

namespace {

double training_loss(const dataset::Dataset& d, const mrf::FeatureMap& fm,
                     const std::vector<double>& w) {
  auto exact = inference::make_engine("exact");
  double total = 0;
  for (const auto& v : d.videos)
    total += mrf::loss(v, mrf::truth_of(v, fm.options()), predict(v, fm, w, *exact));
  return total;
}

void expect_learns(const std::string& oracle, const mrf::ModelOptions& options) {
  const auto data = synthetic::make_dataset(12, 3);
  mrf::FeatureMap fm(data.layout, options);
  std::vector<const dataset::Video*> videos;
  for (const auto& v : data.videos) videos.push_back(&v);
  MrfProblem problem(videos, fm, inference::make_engine(oracle));
  EXPECT_EQ(problem.dimension(), fm.dimension());
  CuttingPlaneOptions opt;
  opt.C = 100.0;
  opt.epsilon = 1e-3;
  opt.jobs = 2;
  opt.on_iteration = [](int, double primal, double dual) { EXPECT_LE(dual, primal + 1e-9); };
  const auto res = train_cutting_plane(problem, opt);
  EXPECT_TRUE(res.converged) << oracle;
  EXPECT_EQ(training_loss(data, fm, res.w), 0.0) << oracle << " " << options.name();
}

}  // namespace

TEST(MrfProblem, ExactOracleReachesZeroTrainingLoss) {
  expect_learns("exact", mrf::ModelOptions::full());
}

TEST(MrfProblem, QpboOracleReachesZeroTrainingLoss) {
  expect_learns("qpbo", mrf::ModelOptions::full());
}

TEST(MrfProblem, AblatedModelLearnsItsOwnNodes) {
  expect_learns("exact", mrf::ModelOptions::object_only());
}

TEST(MrfProblem, PsiOfTruthScoresTheTruth) {
  const auto data = synthetic::make_dataset(2, 5);
  mrf::FeatureMap fm(data.layout, mrf::ModelOptions::full());
  std::vector<const dataset::Video*> videos{&data.videos[0], &data.videos[1]};
  MrfProblem problem(videos, fm, inference::make_engine("exact"));
  std::vector<double> w(fm.dimension(), 0.0);
  // With w = 0 the oracle maximises the loss alone: every node wrong.
  const auto sep = problem.separate(0, w);
  const auto& v = data.videos[0];
  EXPECT_NEAR(sep.loss, v.segments.size() * (0.2 + 2.0 / 12.0), 1e-9);
  EXPECT_FALSE(problem.psi_truth(0).index.empty());
}
