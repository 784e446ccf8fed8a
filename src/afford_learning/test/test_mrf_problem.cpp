// The MRF learning problem end to end on synthetic videos: the SSVM with the exact and the QPBO
// oracle reaches zero training loss when tell-tale features make the labels separable, and the
// dual stays below the primal.
#include <gtest/gtest.h>

#include <stdexcept>

#include "afford_inference/engine.hpp"
#include "afford_learning/model/mrf_problem.hpp"
#include "afford_mrf/loss.hpp"
#include "afford_test_support/synthetic_videos.hpp"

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

// The oracle keeps a feature-major copy of the last w: calls that alternate between two weight
// vectors must each get the answer for their own w (the copy is rebuilt, never reused stale).
TEST(MrfProblem, OracleFollowsTheWeightsOfEachCall) {
  const auto data = synthetic::make_dataset(3, 4);
  mrf::FeatureMap fm(data.layout, mrf::ModelOptions::full());
  std::vector<const dataset::Video*> videos;
  for (const auto& v : data.videos) videos.push_back(&v);
  MrfProblem problem(videos, fm, inference::make_engine("qpbo"));
  std::vector<double> w1(fm.dimension(), 0.0), w2(fm.dimension(), 0.0);
  for (int f = 0; f < fm.dimension(); ++f) {
    w1[f] = 0.01 * ((f * 7) % 13 - 6);
    w2[f] = -w1[f];
  }
  int differ = 0;  // videos where the two w pick different labelings (else the test is void)
  for (int i = 0; i < problem.num_examples(); ++i) {
    MrfProblem fresh1(videos, fm, inference::make_engine("qpbo"));
    MrfProblem fresh2(videos, fm, inference::make_engine("qpbo"));
    const auto a = problem.separate(i, w1), b = problem.separate(i, w2), c = problem.separate(i, w1);
    const auto ref1 = fresh1.separate(i, w1), ref2 = fresh2.separate(i, w2);
    EXPECT_EQ(a.psi.index, ref1.psi.index);
    EXPECT_EQ(a.psi.value, ref1.psi.value);
    EXPECT_EQ(b.psi.value, ref2.psi.value);
    EXPECT_EQ(b.loss, ref2.loss);
    EXPECT_EQ(c.psi.value, ref1.psi.value);
    EXPECT_EQ(c.loss, ref1.loss);
    differ += a.psi.value != b.psi.value || a.psi.index != b.psi.index;
  }
  EXPECT_GT(differ, 0);
  EXPECT_THROW(problem.separate(0, std::vector<double>(fm.dimension() + 1, 0.0)),
               std::invalid_argument);
}
