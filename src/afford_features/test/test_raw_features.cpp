// Each feature map against a hand computation on a tiny recording (identity transform and
// orientations, so world = OpenNI with y and z swapped).
#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>

#include "afford_features/raw_features.hpp"

using namespace afford;
using namespace afford::features;
using V = Eigen::Vector3d;

namespace {
Recording tiny() {
  Recording r;
  r.id = "0123456789";
  const V c1[] = {{100, 0, 0}, {100, 30, 40}, {130, 0, 0}, {100, 30, 100}, {0, 0, 0}};
  r.objects.resize(2);
  r.centroids.resize(2);
  for (int f = 1; f <= 5; ++f) {
    raw::SkeletonFrame s;
    s.frame = f;
    for (auto& j : s.joints) j.position = {0, 0, 2000};
    s.joints[raw::kHead].position = {60, 500, 2000};
    s.joints[raw::kLeftHip].position = {-100, -100, 2000};
    s.joints[raw::kRightHip].position = {100, -100, 2000};
    s.joints[raw::kLeftHand].position = f == 3 ? V(-170, 140, 1800) : V(-200, 100, 1800);
    s.joints[raw::kLeftFoot].position = {-100, -900, 2000};
    r.skeleton.frames.push_back(s);
    for (int k = 0; k < 2; ++k) {
      raw::ObjectFrame o;
      o.frame = f;
      o.object_id = k + 1;
      o.box = {10.0 * f, 20, 30, 40};
      o.transform = {1, 0, 5, 0, 1, 6.0 * f};
      r.objects[k].frames.push_back(o);
    }
    r.centroids[0].push_back({f, c1[f - 1], f == 5 ? 3 : 100});
    r.centroids[1].push_back({f, {0, 100, 0}, 100});
  }
  return r;
}

std::vector<FrameData> frames(const Recording& r, std::vector<int> f) {
  std::vector<FrameData> out;
  for (int x : f) out.push_back(frame_data(r, x));
  return out;
}
}  // namespace

TEST(ObjectNode, HandComputed) {
  const Recording r = tiny();
  const SegmentRaw s = segment_features(frames(r, {1, 2, 3}), {});
  const auto& o = s.object[0];
  ASSERT_EQ(o.size(), 18u);
  // m_a = floor(3/2) = 1: frame 2's box, transform and centroid.
  EXPECT_EQ(std::vector<double>(o.begin(), o.begin() + 10), (std::vector<double>{20, 20, 30, 40, 1, 0, 5, 0, 1, 12}));
  EXPECT_EQ(o[10], 100); EXPECT_EQ(o[11], 30); EXPECT_EQ(o[12], 40);
  // (c(f0) - c(f2)) / 3 = (-30, 0, 0) / 3; sq / 3 = 900 / 3.
  EXPECT_EQ(o[13], -10); EXPECT_EQ(o[14], 0); EXPECT_EQ(o[15], 0);
  EXPECT_EQ(o[16], 300);
  // (|c1-c2|^2 + |c2-c3|^2) / 3 = (2500 + 3400) / 3 = 1966.67 (6 significant digits).
  EXPECT_EQ(o[17], 1966.67);
}

TEST(ObjectNode, FewPointsFallBackToOrigin) {
  const Recording r = tiny();
  const SegmentRaw s = segment_features(frames(r, {5}), {});  // frame 5: 3 points
  EXPECT_EQ(s.object[0][10], 0);
  EXPECT_EQ(s.object[0][11], 0);
  EXPECT_EQ(s.object[0][12], 0);
}

TEST(SubActivityNode, HandComputed) {
  const Recording r = tiny();
  const SegmentRaw s = segment_features(frames(r, {1, 2, 3}), {});
  const auto& k = s.skeleton;
  ASSERT_EQ(k.size(), 63u);
  // L-hand rel head at frame 2: (-200-60, 100-500, 1800-2000) / 1000.
  EXPECT_DOUBLE_EQ(k[0], -0.26); EXPECT_DOUBLE_EQ(k[1], -0.4); EXPECT_DOUBLE_EQ(k[2], -0.2);
  // rel torso (0, 0, 2000).
  EXPECT_DOUBLE_EQ(k[3], -0.2); EXPECT_DOUBLE_EQ(k[4], 0.1); EXPECT_DOUBLE_EQ(k[5], -0.2);
  // L-foot rel torso.
  EXPECT_DOUBLE_EQ(k[12], -0.1); EXPECT_DOUBLE_EQ(k[13], -0.9); EXPECT_DOUBLE_EQ(k[14], 0);
  for (int i = 18; i < 22; ++i) EXPECT_EQ(k[i], 0);  // the dead hand-height features
  // Head lean: hip->head (60, 600, 0) against vertical = atan(0.1); head farther out -> negative.
  EXPECT_NEAR(k[22], -std::atan(0.1) * 180 / M_PI, 1e-4);
  // Left hand = joint 7 of 8: world (x, z, y): f0 (-200, 1800, 100), f2 (-170, 1800, 140).
  const int lh = 23 + 6 * 5;
  EXPECT_EQ(k[lh + 0], -10);
  EXPECT_EQ(k[lh + 1], 0);
  EXPECT_EQ(k[lh + 2], round_to_6_digits(-40.0 / 3));
  EXPECT_EQ(k[lh + 3], round_to_6_digits(2500.0 / 3));
  EXPECT_EQ(k[lh + 4], round_to_6_digits(2500.0 / 3));  // path: 0 + 2500
  // The neck did not move.
  for (int i = 23; i < 28; ++i) EXPECT_EQ(k[i], 0);
}

TEST(SubActivityNode, PaperVariantHas103WithQuaternionsFirst) {
  FeatureOptions o;
  o.body_pose_quaternions = true;
  const SegmentRaw s = segment_features(frames(tiny(), {1, 2, 3}), o);
  ASSERT_EQ(s.skeleton.size(), 103u);
  // Identity orientations: m = I, q1 = 1/2 sqrt(1 + 1 - 1 - 1) = 0 -> division by zero -> all 0.
  for (int i = 0; i < 40; ++i) EXPECT_EQ(s.skeleton[i], 0);
  EXPECT_DOUBLE_EQ(s.skeleton[40], -0.26);
}

TEST(ObjectObjectEdge, HandComputedBothDirections) {
  const SegmentRaw s = segment_features(frames(tiny(), {1, 2, 3}), {});
  const auto& e = s.object_object[0][1];
  ASSERT_EQ(e.size(), 20u);
  // g = [c1 - c2, sq]: f0 (100,-100,0; 20000), m_b=1 (100,-70,40; 16500), f2 (130,-100,0; 26900).
  const std::vector<double> expect = {100, -100, 0, 20000, 100, -70, 40, 16500, 130, -100, 0, 26900,
                                      round_to_6_digits(100.0 / 3), round_to_6_digits(-100.0 / 3), 0, 5500,
                                      round_to_6_digits(130.0 / 3), round_to_6_digits(-70.0 / 3),
                                      round_to_6_digits(40.0 / 3), round_to_6_digits(26900.0 / 3)};
  EXPECT_EQ(e, expect);
  EXPECT_EQ(s.object_object[1][0][0], -100);
  EXPECT_TRUE(s.object_object[0][0].empty());
  // The code's FLT_MIN max: y is negative in every frame, so its max/n becomes FLT_MIN/3.
  FeatureOptions bug;
  bug.flt_min_max_bug = true;
  const auto b = segment_features(frames(tiny(), {1, 2, 3}), bug).object_object[0][1];
  EXPECT_EQ(b[17], round_to_6_digits(FLT_MIN / 3));
  EXPECT_EQ(b[16], e[16]);
}

TEST(ObjectSubActivityEdge, HandComputed) {
  const SegmentRaw s = segment_features(frames(tiny(), {1, 2, 3}), {});
  const auto& e = s.object_skeleton[0];
  ASSERT_EQ(e.size(), 40u);
  // Left hand (joint 7) to object 1 at f0: (-200,1800,100) - (100,0,0) -> 90000 + 3240000 + 10000.
  EXPECT_EQ(e[6], 3340000);
  // Neck (0, 2000, 0) world at f0 vs (100, 0, 0): 10000 + 4000000.
  EXPECT_EQ(e[0], 4010000);
  // min over frames of the neck distance: frame 2 (c = (100,30,40)): 10000 + 1970^2 + 1600 = 3892500 -> /3.
  EXPECT_EQ(e[24], round_to_6_digits(3892500.0 / 3));
}

TEST(TemporalFeatures, HandComputed) {
  const Recording r = tiny();
  const TemporalRaw t = temporal_features(frames(r, {1, 2, 3}), frames(r, {4, 5}), {});
  // A = frame 2 (m_b of 3), B = frame 4 (m_b of 2), gap 2: c moves (0, 0, 60) in world.
  EXPECT_EQ(t.object[0], (std::vector<double>{3600, 60, 1800, 30}));
  EXPECT_EQ(t.object[1], (std::vector<double>{0, 0, 0, 0}));
  ASSERT_EQ(t.skeleton.size(), 16u);
  for (double x : t.skeleton) EXPECT_EQ(x, 0);  // frames 2 and 4 have the same pose
  const TemporalRaw u = temporal_features(frames(r, {1}), frames(r, {3}), {});
  // Left hand head-local moves (30, 40, 0): sq 2500, gap 2.
  EXPECT_EQ(u.skeleton[12], 2500);
  EXPECT_EQ(u.skeleton[13], 1250);
  EXPECT_THROW(temporal_features(frames(r, {3}), frames(r, {3}), {}), std::invalid_argument);
}

TEST(VideoFeatures, MissingFrameIsAnError) {
  const Recording r = tiny();
  EXPECT_THROW(video_features(r, {{1, 2}, {9}}, {}), std::invalid_argument);
  const VideoRaw v = video_features(r, {{1, 2, 3}, {4, 5}}, {});
  EXPECT_EQ(v.segments.size(), 2u);
  EXPECT_EQ(v.temporal.size(), 1u);
}

TEST(Rounding, SixSignificantDigits) {
  EXPECT_EQ(round_to_6_digits(1966.6666666), 1966.67);
  EXPECT_EQ(round_to_6_digits(-0.000123456789), -0.000123457);
  EXPECT_EQ(round_to_6_digits(1234567.0), 1234570.0);
}
