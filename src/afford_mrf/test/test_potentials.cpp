// score(Potentials, y) == w·Psi(x, y) (+ Delta when loss-augmented) for random w and y.
#include <gtest/gtest.h>

#include <random>
#include <stdexcept>

#include "afford_mrf/feature_map.hpp"
#include "afford_mrf/loss.hpp"
#include "afford_mrf/potentials.hpp"
#include "synthetic_video.hpp"

namespace afford::mrf {
namespace {

std::vector<double> random_weights(std::mt19937& rng, int d) {
  std::normal_distribution<double> g(0.0, 0.01);
  std::vector<double> w(d);
  for (auto& x : w) x = g(rng);
  return w;
}

Labeling random_labeling(std::mt19937& rng, const dataset::Video& v, bool with_missing) {
  Labeling y = truth_of(v);
  std::uniform_int_distribution<int> aff(with_missing ? -1 : 0, 11), act(with_missing ? -1 : 0, 9);
  for (auto& a : y.sub_activity) a = act(rng);
  for (auto& seg : y.affordance)
    for (auto& a : seg) a = aff(rng);
  return y;
}

TEST(Potentials, ScoreEqualsWeightsDotPsi) {
  std::mt19937 rng(11);
  for (const auto& o : {ModelOptions::full(), ModelOptions::nodes_only(), ModelOptions::object_only(),
                        ModelOptions::sub_activity_only(), ModelOptions::no_temporal(),
                        ModelOptions::no_object_object()}) {
    const FeatureMap fm(dataset::FeatureLayout{}, o);
    for (int trial = 0; trial < 4; ++trial) {
      const dataset::Video v = testing::synthetic_video(rng, 1 + trial, 2 + trial);
      const auto w = random_weights(rng, fm.dimension());
      const Potentials p = build_potentials(v, fm, w);
      for (int k = 0; k < 5; ++k) {
        const Labeling y = random_labeling(rng, v, k % 2 == 1);
        const double expect = dot(w, fm.psi(v, y));
        EXPECT_NEAR(score(p, y), expect, 1e-9 * (1 + std::abs(expect))) << o.name();
      }
    }
  }
}

TEST(Potentials, FractionalScoreEqualsWeightsDotPsi) {
  std::mt19937 rng(12);
  const FeatureMap fm(dataset::FeatureLayout{}, ModelOptions::full());
  const dataset::Video v = testing::synthetic_video(rng, 3, 4);
  const auto w = random_weights(rng, fm.dimension());
  const Potentials p = build_potentials(v, fm, w);
  std::uniform_real_distribution<double> u(0, 1);
  FractionalLabeling f = to_fractional(p.graph, truth_of(v));
  for (auto& row : f.node) for (auto& x : row) x = u(rng);
  for (auto& row : f.edge) for (auto& x : row) x = u(rng);
  const double expect = dot(w, fm.psi(v, f));
  EXPECT_NEAR(score(p, f), expect, 1e-9 * (1 + std::abs(expect)));
}

TEST(Potentials, LossAugmentationAddsDelta) {
  std::mt19937 rng(13);
  const FeatureMap fm(dataset::FeatureLayout{}, ModelOptions::full());
  const dataset::Video v = testing::synthetic_video(rng, 2, 6);
  const auto w = random_weights(rng, fm.dimension());
  Labeling truth = truth_of(v);
  truth.affordance[1][0] = -1;   // an unlabelled node stays out of Delta
  Potentials p = build_potentials(v, fm, w);
  add_loss_augmentation(p, v, truth);
  EXPECT_TRUE(p.loss_augmented);
  for (int k = 0; k < 10; ++k) {
    const Labeling y = random_labeling(rng, v, k % 3 == 0);
    const double expect = dot(w, fm.psi(v, y)) + loss(v, truth, y);
    EXPECT_NEAR(score(p, y), expect, 1e-9 * (1 + std::abs(expect)));
  }
  EXPECT_NEAR(score(p, truth), dot(w, fm.psi(v, truth)), 1e-9);
}

TEST(Potentials, WrongWeightCountIsAnError) {
  std::mt19937 rng(1);
  const FeatureMap fm(dataset::FeatureLayout{}, ModelOptions::full());
  const dataset::Video v = testing::synthetic_video(rng, 1, 2);
  EXPECT_THROW(build_potentials(v, fm, std::vector<double>(10)), std::invalid_argument);
}

// The feature-major path builds the same tables, bit for bit, for every model variant: the
// learner's oracle uses it, the labeling path the plain one.
TEST(Potentials, TransposedWeightsGiveIdenticalTables) {
  std::mt19937 rng(21);
  for (const auto& o : {ModelOptions::full(), ModelOptions::nodes_only(), ModelOptions::object_only(),
                        ModelOptions::sub_activity_only(), ModelOptions::no_temporal(),
                        ModelOptions::no_object_object()}) {
    const FeatureMap fm(dataset::FeatureLayout{}, o);
    const auto w = random_weights(rng, fm.dimension());
    const TransposedWeights tw(fm, w);
    EXPECT_EQ(tw.weights(), w);
    for (int trial = 0; trial < 3; ++trial) {
      const dataset::Video v = testing::synthetic_video(rng, 1 + 2 * trial, 2 + trial);
      const Potentials plain = build_potentials(v, fm, w);
      const Potentials fast = build_potentials(v, tw);
      EXPECT_EQ(fast.unary, plain.unary) << o.name();
      EXPECT_EQ(fast.pairwise, plain.pairwise) << o.name();
    }
  }
}

TEST(Potentials, TransposedWeightsRejectWrongDimension) {
  const FeatureMap fm(dataset::FeatureLayout{}, ModelOptions::full());
  EXPECT_THROW(TransposedWeights(fm, std::vector<double>(fm.dimension() - 1, 0.0)),
               std::invalid_argument);
}

}  // namespace
}  // namespace afford::mrf
