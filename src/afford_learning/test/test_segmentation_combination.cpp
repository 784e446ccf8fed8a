// The combination of segmentations (segmentation_combination.hpp): theta's QP keeps its
// constraints and, where one hypothesis is right, weighs it so that the vote beats equal
// weights; the alternating inference never lowers the joint objective and ends at a fixed point.
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <random>
#include <stdexcept>

#include "afford_learning/model/segmentation_combination.hpp"
#include "afford_mrf/feature_map.hpp"
#include "afford_mrf/graph.hpp"
#include "afford_test_support/synthetic_videos.hpp"

using namespace afford;
using namespace afford::learning;

namespace {

constexpr int kFrames = 60;

// A synthetic video (afford_test_support's small layout) with the given objects and segments.
dataset::Video segmented_video(std::mt19937& rng, int objects, int segments) {
  const auto l = synthetic::small_layout();
  dataset::Video v;
  v.id = "1000000000";
  v.num_objects = objects;
  for (int s = 0; s < segments; ++s) {
    dataset::Segment seg;
    seg.sub_activity = static_cast<int>(rng() % dataset::kNumSubActivities);
    seg.sub_activity_node = synthetic::bits(rng, l.sub_activity_node, 0, -1, 0.3);
    seg.object_node.resize(objects);
    seg.object_sub_activity.resize(objects);
    seg.affordances.assign(objects, 0);
    seg.object_object.assign(objects, std::vector<dataset::SparseBits>(objects));
    for (int o = 0; o < objects; ++o) {
      seg.affordances[o] = static_cast<int>(rng() % dataset::kNumAffordances);
      seg.object_node[o] = synthetic::bits(rng, l.object_node, 0, -1, 0.3);
      seg.object_sub_activity[o] = synthetic::bits(rng, l.object_sub_activity, 0, -1, 0.3);
      for (int p = 0; p < objects; ++p)
        if (p != o) seg.object_object[o][p] = synthetic::bits(rng, l.object_object, 0, -1, 0.3);
    }
    v.segments.push_back(std::move(seg));
    if (s > 0) {
      dataset::TemporalLink t;
      t.object.resize(objects);
      for (int o = 0; o < objects; ++o) t.object[o] = synthetic::bits(rng, l.temporal_object, 0, -1, 0.3);
      t.sub_activity = synthetic::bits(rng, l.temporal_sub_activity, 0, -1, 0.3);
      v.temporal.push_back(std::move(t));
    }
  }
  return v;
}

// Random cuts of frames 1..kFrames into `segments` segments.
mrf::SegmentFrames random_cuts(std::mt19937& rng, int segments) {
  std::vector<int> cut(kFrames - 1);
  std::iota(cut.begin(), cut.end(), 2);  // a segment may start at frames 2..kFrames
  std::shuffle(cut.begin(), cut.end(), rng);
  cut.resize(segments - 1);
  std::sort(cut.begin(), cut.end());
  mrf::SegmentFrames f;
  int start = 1;
  for (int c : cut) {
    f.first.push_back(start);
    f.last.push_back(c - 1);
    start = c;
  }
  f.first.push_back(start);
  f.last.push_back(kFrames);
  return f;
}

mrf::Labeling random_labeling(std::mt19937& rng, int segments, int objects) {
  mrf::Labeling l;
  for (int s = 0; s < segments; ++s) {
    l.sub_activity.push_back(static_cast<int>(rng() % dataset::kNumSubActivities));
    l.affordance.emplace_back();
    for (int o = 0; o < objects; ++o) l.affordance.back().push_back(static_cast<int>(rng() % dataset::kNumAffordances));
  }
  return l;
}

// An MRF without edges whose MAP is `labels`, by a margin of 5 at every node: a hypothesis
// that keeps its own prediction, so that the combined labels are theta's vote.
mrf::Potentials predicting(std::mt19937& rng, const mrf::Labeling& labels, int objects) {
  const auto v = segmented_video(rng, objects, static_cast<int>(labels.sub_activity.size()));
  mrf::Potentials p;
  p.graph = mrf::build_graph(v, mrf::ModelOptions::full());
  for (const auto& n : p.graph.nodes) p.unary.emplace_back(n.num_labels, 0.0);
  for (const auto& e : p.graph.edges)
    p.pairwise.emplace_back(p.graph.nodes[e.a].num_labels * p.graph.nodes[e.b].num_labels, 0.0);
  for (std::size_t u = 0; u < p.graph.nodes.size(); ++u) {
    const auto& n = p.graph.nodes[u];
    const int k = n.kind == mrf::NodeKind::SubActivity ? labels.sub_activity[n.segment]
                                                       : labels.affordance[n.segment][n.object];
    p.unary[u][k] = 5.0;
  }
  return p;
}

// One video of the "one hypothesis is right" problem: hypothesis 0 labels the true segments
// with the true labels, hypotheses 1 and 2 guess on segmentations of their own.
struct OneRight {
  mrf::FrameLabels truth;
  std::vector<mrf::Potentials> potentials;
  std::vector<mrf::SegmentFrames> frames;
  std::vector<mrf::FrameLabels> predicted;
};

OneRight one_right(std::mt19937& rng) {
  constexpr int objects = 2;
  OneRight r;
  const auto true_frames = random_cuts(rng, 5);
  const auto truth = random_labeling(rng, 5, objects);
  r.truth = mrf::to_frames(truth, true_frames, 1, kFrames + 1, objects);
  for (int n = 0; n < 3; ++n) {
    const auto frames = n == 0 ? true_frames : random_cuts(rng, 4 + n);
    const auto labels = n == 0 ? truth : random_labeling(rng, frames.size(), objects);
    r.frames.push_back(frames);
    r.potentials.push_back(predicting(rng, labels, objects));
    r.predicted.push_back(mrf::to_frames(labels, frames, 1, kFrames + 1, objects));
  }
  return r;
}

// Frames (sub-activity and affordance together) the combination labels as the truth does.
double combined_accuracy(const std::vector<OneRight>& videos, const CombinationWeights& theta) {
  auto exact = inference::make_engine("exact");
  double right = 0, all = 0;
  for (const auto& v : videos) {
    std::vector<Hypothesis> hyps;
    for (std::size_t n = 0; n < v.potentials.size(); ++n) hyps.push_back({&v.potentials[n], v.frames[n]});
    const auto r = combine_segmentations(hyps, theta, *exact, 2);
    for (int i = 0; i < v.truth.num_frames(); ++i) {
      const int f = v.truth.begin + i;
      right += r.labels.sub_activity_at(f) == v.truth.sub_activity[i];
      for (int o = 0; o < 2; ++o) right += r.labels.affordance_at(o, f) == v.truth.affordance[o][i];
      all += 3;
    }
  }
  return right / all;
}

void expect_on_simplex(const std::vector<std::vector<double>>& theta, int classes) {
  for (int k = 0; k < classes; ++k) {
    double sum = 0;
    for (const auto& h : theta) {
      EXPECT_GE(h[k], 0.0);
      sum += h[k];
    }
    EXPECT_NEAR(sum, 1.0, 1e-12) << "class " << k;
  }
}

}  // namespace

TEST(SegmentationCombination, SimplexProjectionIsTheNearestPointOfTheSimplex) {
  const auto x = project_to_simplex({1.0, 0.3, 0.3});
  EXPECT_NEAR(x[0], 0.8, 1e-12);
  EXPECT_NEAR(x[1], 0.1, 1e-12);
  EXPECT_NEAR(x[2], 0.1, 1e-12);
  EXPECT_EQ(project_to_simplex({5.0, -1.0}), (std::vector<double>{1.0, 0.0}));
  EXPECT_EQ(project_to_simplex({0.0, 0.0}), (std::vector<double>{0.5, 0.5}));
  std::mt19937 rng(3);
  std::normal_distribution<double> gauss;
  std::exponential_distribution<double> expo;
  for (int trial = 0; trial < 50; ++trial) {
    std::vector<double> c(4);
    for (auto& v : c) v = gauss(rng);
    const auto p = project_to_simplex(c);
    double sum = 0, dp = 0;
    for (std::size_t j = 0; j < c.size(); ++j) {
      EXPECT_GE(p[j], 0.0);
      sum += p[j];
      dp += (p[j] - c[j]) * (p[j] - c[j]);
    }
    EXPECT_NEAR(sum, 1.0, 1e-12);
    for (int z = 0; z < 200; ++z) {  // no point of the simplex is nearer
      std::vector<double> q(c.size());
      double s = 0;
      for (auto& v : q) s += v = expo(rng);
      double dq = 0;
      for (std::size_t j = 0; j < c.size(); ++j) dq += (q[j] / s - c[j]) * (q[j] / s - c[j]);
      EXPECT_LE(dp, dq + 1e-12);
    }
  }
  EXPECT_THROW(project_to_simplex({}), std::invalid_argument);
}

TEST(SegmentationCombination, LearnedWeightsKeepTheConstraintsAndBeatEqualWeights) {
  std::mt19937 rng(11);
  std::vector<OneRight> held_out, test;
  for (int v = 0; v < 20; ++v) held_out.push_back(one_right(rng));
  for (int v = 0; v < 20; ++v) test.push_back(one_right(rng));
  std::vector<HeldOutVideo> rows;
  for (const auto& v : held_out) rows.push_back({v.truth, v.predicted});
  const auto theta = learn_combination_weights(rows, 3);
  ASSERT_EQ(theta.hypotheses(), 3);
  expect_on_simplex(theta.sub_activity, dataset::kNumSubActivities);
  expect_on_simplex(theta.affordance, dataset::kNumAffordances);
  // The right hypothesis has recall 1 on every class the held-out frames have, the guesses far
  // less: it gets most of each class's weight.
  for (int k = 0; k < dataset::kNumSubActivities; ++k) {
    EXPECT_GT(theta.sub_activity[0][k], theta.sub_activity[1][k]) << k;
    EXPECT_GT(theta.sub_activity[0][k], theta.sub_activity[2][k]) << k;
  }
  const double learned = combined_accuracy(test, theta);
  const double equal = combined_accuracy(test, uniform_combination_weights(3));
  EXPECT_GT(learned, 0.99);
  EXPECT_LT(equal, 0.9);
  EXPECT_GT(learned, equal);
  EXPECT_THROW(learn_combination_weights(rows, 2), std::invalid_argument);
  EXPECT_THROW(learn_combination_weights(rows, 0), std::invalid_argument);
}

TEST(SegmentationCombination, AlternatingInferenceNeverLowersTheJointObjective) {
  auto exact = inference::make_engine("exact");
  const mrf::FeatureMap fm(synthetic::small_layout(), mrf::ModelOptions::full());
  std::mt19937 rng(5);
  std::normal_distribution<double> gauss;
  int rounds = 0;
  for (int trial = 0; trial < 12; ++trial) {
    const int objects = 1 + trial % 3;
    std::vector<mrf::Potentials> potentials;
    std::vector<Hypothesis> hyps;
    CombinationWeights theta;
    for (int n = 0; n < 3; ++n) {
      const auto frames = random_cuts(rng, 3 + 2 * n);
      std::vector<double> w(fm.dimension());
      for (auto& x : w) x = gauss(rng);
      potentials.push_back(mrf::build_potentials(segmented_video(rng, objects, frames.size()), fm, w));
      hyps.push_back({nullptr, frames});
      std::vector<double> s(dataset::kNumSubActivities), a(dataset::kNumAffordances);
      for (auto& x : s) x = std::abs(gauss(rng));
      for (auto& x : a) x = std::abs(gauss(rng));
      theta.sub_activity.push_back(s);
      theta.affordance.push_back(a);
    }
    for (int n = 0; n < 3; ++n) hyps[n].potentials = &potentials[n];
    CombinationOptions opt;
    opt.agreement_weight = 1.0 + 5.0 * (trial % 4);  // from weak to dominating agreement
    const auto r = combine_segmentations(hyps, theta, *exact, objects, opt);
    ASSERT_EQ(r.objective.size(), 1u + 2u * r.iterations);
    for (std::size_t j = 1; j < r.objective.size(); ++j)
      EXPECT_GE(r.objective[j], r.objective[j - 1] - 1e-9 * std::max(1.0, std::abs(r.objective[j - 1])))
          << "trial " << trial << " step " << j;
    EXPECT_TRUE(r.converged) << "trial " << trial;
    EXPECT_NEAR(r.objective.back(), joint_objective(hyps, theta, r.hypotheses, r.labels, objects, r.lambda), 1e-9);
    rounds += r.iterations;
  }
  EXPECT_GT(rounds, 12) << "every trial converged at once: the test exercised no alternation";
}

TEST(SegmentationCombination, RefusesInputsThatDoNotFit) {
  std::mt19937 rng(2);
  auto exact = inference::make_engine("exact");
  const auto v = one_right(rng);
  std::vector<Hypothesis> hyps;
  for (int n = 0; n < 3; ++n) hyps.push_back({&v.potentials[n], v.frames[n]});
  EXPECT_THROW(combine_segmentations({}, uniform_combination_weights(1), *exact, 2), std::invalid_argument);
  EXPECT_THROW(combine_segmentations(hyps, uniform_combination_weights(2), *exact, 2), std::invalid_argument);
  auto short_frames = hyps;
  short_frames[1].frames.first.pop_back();
  short_frames[1].frames.last.pop_back();
  EXPECT_THROW(combine_segmentations(short_frames, uniform_combination_weights(3), *exact, 2), std::invalid_argument);
  auto no_mrf = hyps;
  no_mrf[2].potentials = nullptr;
  EXPECT_THROW(combine_segmentations(no_mrf, uniform_combination_weights(3), *exact, 2), std::invalid_argument);
}
