#include <gtest/gtest.h>

#include <cmath>

#include "afford_segmentation/segmentation.hpp"

using namespace afford;
using namespace afford::segmentation;

namespace {
// A skeleton whose right hand (head-local x) follows `hand_x`, everything else still.
raw::Skeleton chain(const std::vector<double>& hand_x) {
  raw::Skeleton s;
  for (std::size_t t = 0; t < hand_x.size(); ++t) {
    raw::SkeletonFrame f;
    f.frame = static_cast<int>(t) + 1;
    f.joints[raw::kHead].position = {0, 500, 2000};
    f.joints[raw::kRightHand].position = {hand_x[t], 0, 2000};
    s.frames.push_back(f);
  }
  return s;
}
}  // namespace

TEST(Felzenszwalb, HandComputedChains) {
  // k = 10: the unit edges merge (thr 1 + 10/2, then 1 + 10/3), the weight-100 edge stays cut.
  EXPECT_EQ(felzenszwalb_chain({1, 1, 100, 1, 1}, 10), (std::vector<int>{0, 3}));
  // k = 4: 0-1 and 2-3 merge (thr 1 + 4/2 = 3); the middle edge 5 > 3 stays cut.
  EXPECT_EQ(felzenszwalb_chain({1, 5, 1}, 4), (std::vector<int>{0, 2}));
  // k = 20: thr 1 + 20/2 = 11 >= 5, everything merges.
  EXPECT_EQ(felzenszwalb_chain({1, 5, 1}, 20), (std::vector<int>{0}));
  // w <= thr merges (not <): a single edge equal to k joins.
  EXPECT_EQ(felzenszwalb_chain({4}, 4), (std::vector<int>{0}));
  EXPECT_EQ(felzenszwalb_chain({4.5}, 4), (std::vector<int>{0, 1}));
  EXPECT_EQ(felzenszwalb_chain({}, 4), (std::vector<int>{0}));
}

TEST(Descriptor, HeadLocalJoints) {
  raw::Skeleton s = chain({0});
  auto& j = s.frames[0].joints;
  j[raw::kHead].orientation << 0, -1, 0, 1, 0, 0, 0, 0, 1;  // 90 degrees about z
  j[raw::kRightHand].position = j[raw::kHead].position + Eigen::Vector3d(100, 0, 0);
  const auto d = skeleton_descriptors(s);
  // Right hand is the 8th joint: R^T (100, 0, 0) = (0, -100, 0).
  EXPECT_DOUBLE_EQ(d[0][21], 0);
  EXPECT_DOUBLE_EQ(d[0][22], -100);
  EXPECT_DOUBLE_EQ(d[0][23], 0);
  // Neck is joint 1: at the origin -> minus the head.
  EXPECT_DOUBLE_EQ(d[0][0], -500);  // R^T (0, -500, -2000) = (-500, 0, -2000)
  EXPECT_DOUBLE_EQ(d[0][2], -2000);
}

TEST(Smoothing, MedianAndTheCodesSequentialMinimum) {
  std::vector<Descriptor> d(5);
  const double x[] = {5, 1, 7, 3, 9};
  for (int t = 0; t < 5; ++t) d[t].fill(x[t]);
  auto median = d, minimum = d;
  smooth(median, Filter::Median);
  smooth(minimum, Filter::SequentialMinimum);
  const double m[] = {5, 5, 3, 7, 9}, mn[] = {5, 1, 1, 1, 9};
  for (int t = 0; t < 5; ++t) {
    EXPECT_EQ(median[t][0], m[t]) << t;
    EXPECT_EQ(minimum[t][7], mn[t]) << t;
  }
}

TEST(ChainWeights, MethodsAndDistances) {
  std::vector<Descriptor> d(4);
  for (auto& x : d) x.fill(0);
  // One coordinate moves 0, 3, 6, 10: steps 3, 3, 4.
  d[1][0] = 3; d[2][0] = 6; d[3][0] = 10;
  d[1][1] = 4; d[2][1] = 8; d[3][1] = 12;  // steps 4, 4, 4
  EXPECT_EQ(chain_weights(d, 1, Distance::Squared), (std::vector<double>{25, 25, 32}));
  const auto e = chain_weights(d, 1, Distance::Euclidean);
  EXPECT_DOUBLE_EQ(e[0], 5);
  EXPECT_DOUBLE_EQ(e[2], std::sqrt(32.0));
  // Rate of change: steps (3,4) -> (3,4) -> (4,4): 0, then 1; the last edge repeats.
  EXPECT_EQ(chain_weights(d, 2, Distance::Squared), (std::vector<double>{0, 1, 1}));
}

TEST(GraphSegmentation, CutsAtTheMotion) {
  std::vector<double> x(20, 0.0);
  for (int t = 0; t < 21; ++t) x.push_back(300);  // the hand jumps 300 mm once
  GraphOptions o;
  o.k = 100;
  o.filter = Filter::None;
  const Segments s = graph_segmentation(chain(x), o);
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s[0].front(), 1);
  EXPECT_EQ(s[0].back(), 20);
  EXPECT_EQ(s[1].back(), 41);
  // The released code's variant never assigns the last frame.
  const Segments code = graph_segmentation(chain(x), GraphOptions::released_code(1, 100));
  EXPECT_EQ(code.back().back(), 40);
  o.method = 2;
  const Segments m2 = graph_segmentation(chain(x), o);
  EXPECT_GE(m2.size(), 2u);
}

TEST(GraphSegmentation, FiftyFrameCap) {
  const Segments s = graph_segmentation(chain(std::vector<double>(120, 0.0)), GraphOptions{});
  ASSERT_EQ(s.size(), 3u);
  EXPECT_EQ(s[0].size(), 50u);
  EXPECT_EQ(s[1].front(), 51);
  EXPECT_EQ(s[2].size(), 20u);
  EXPECT_THROW(graph_segmentation(chain({0, 1}), GraphOptions{3}), std::invalid_argument);
}

TEST(SimpleSegmentations, UniformAndGroundTruth) {
  std::vector<int> frames;
  for (int f = 1; f <= 45; ++f) frames.push_back(f);
  const Segments u = uniform_segmentation(frames, 20, 10);
  ASSERT_EQ(u.size(), 3u);
  EXPECT_EQ(u[0].size(), 10u);
  EXPECT_EQ(u[1].front(), 11);
  EXPECT_EQ(u[1].back(), 30);
  EXPECT_EQ(u[2].back(), 45);
  EXPECT_EQ(uniform_segmentation(frames, 20, 0).size(), 3u);
  const Segments g = ground_truth_segmentation({{"0123456789", 3, 5, "null", {}}, {"0123456789", 7, 7, "null", {}}});
  EXPECT_EQ(g, (Segments{{3, 4, 5}, {7}}));
}
