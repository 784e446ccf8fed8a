// exact against glpk on every video of the ground-truth features, with random weights (node
// blocks N(0, 0.01^2), edge blocks N(0, 0.001^2): node terms dominating, as in trained models).
// GLPK's branch and bound on the paper's linearisation often needs far more than this test's
// budget, so it is capped at 0.2 s per video: where it proves optimality the scores must be
// equal, elsewhere exact's certified optimum must lie in [glpk's LP-fallback score, its LP bound].
// `afford bench inference` runs glpk uncapped.
#include <gtest/gtest.h>

#include <afford_test_support/cad120.hpp>
#include <cmath>
#include <random>

#include "afford_dataset/mat_file.hpp"
#include "afford_inference/engine.hpp"
#include "afford_mrf/feature_map.hpp"
#include "afford_mrf/potentials.hpp"

namespace afford::inference {
namespace {

TEST(RealData, ExactAgreesWithGlpkOnEveryGroundTruthVideo) {
  AFFORD_REQUIRE_CAD120(mat, "features/groundtruth/CAD120.mat");
  const dataset::Dataset ds = dataset::read_mat(mat);
  ASSERT_EQ(ds.videos.size(), 125u);
  const mrf::FeatureMap fm(ds.layout, mrf::ModelOptions::full());
  std::mt19937 rng(2024);
  std::vector<double> w(fm.dimension());
  std::normal_distribution<double> node(0, 0.01), edge(0, 0.001);
  for (int i = 0; i < fm.dimension(); ++i) w[i] = i < fm.offsets().object_object ? node(rng) : edge(rng);
  const auto exact = make_engine("exact");
  EngineOptions capped;
  capped.time_limit_seconds = 0.2;
  const auto glpk = make_engine("glpk", capped);
  int glpk_optimal = 0;
  for (const auto& v : ds.videos) {
    const auto p = mrf::build_potentials(v, fm, w);
    const auto a = exact->solve(p);
    ASSERT_TRUE(a.certified) << v.id << ": " << a.status;
    EXPECT_NEAR(mrf::score(p, a.labeling), a.score, 1e-9 * (1 + std::fabs(a.score))) << v.id;
    const auto b = glpk->solve(p);
    const double tol = 1e-6 * (1 + std::fabs(a.score));
    if (b.certified) {
      ++glpk_optimal;
      EXPECT_NEAR(a.score, b.score, tol) << v.id;
    } else {
      EXPECT_GE(a.score, b.score - tol) << v.id << ": " << b.status;
      if (std::isfinite(b.bound)) {
        EXPECT_LE(a.score, b.bound + tol) << v.id << ": " << b.status;
      }
    }
  }
  RecordProperty("glpk_optimal_within_cap", glpk_optimal);
  EXPECT_GT(glpk_optimal, 0);
}

}  // namespace
}  // namespace afford::inference
