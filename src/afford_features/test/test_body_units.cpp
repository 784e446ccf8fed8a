// Body units (body_units.hpp): the upper-body size and the hand pace measured on hand-made frames
// (median of the first frames, dropped joints skipped, jitter not counted as motion); which
// columns each factor scales; and on a simulated recording, a person scaled by k (every joint
// about the camera, objects left where they are) gives the unscaled person's skeleton features
// in body units, where the millimetres of the authors' code differ by k.
#include <gtest/gtest.h>

#include <random>

#include "afford_features/body_units.hpp"
#include "afford_features/raw_features.hpp"
#include "afford_raw/recording_folders.hpp"
#include "afford_simulator/simulator.hpp"

using namespace afford;
namespace fs = std::filesystem;
using V = Eigen::Vector3d;

namespace {

// Upper body of size 200 + 2 * half_width (head 200 mm above the torso), hands at `left`, `right`.
raw::SkeletonFrame body(double half_width, const V& left, const V& right) {
  raw::SkeletonFrame s;
  for (auto& j : s.joints) {
    j.position = {0, 0, 2000};
    j.position_confidence = 1;
  }
  s.joints[raw::kHead].position = {0, 200, 2000};
  s.joints[raw::kLeftShoulder].position = {-half_width, 150, 2000};
  s.joints[raw::kRightShoulder].position = {half_width, 150, 2000};
  s.joints[raw::kLeftHand].position = left;
  s.joints[raw::kRightHand].position = right;
  return s;
}

void expect_near(const std::vector<double>& a, const std::vector<double>& b, std::size_t from, std::size_t to,
                 const std::string& what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (std::size_t i = from; i < to; ++i) EXPECT_NEAR(a[i], b[i], 1e-4 * (1 + std::abs(b[i]))) << what << " column " << i;
}

}  // namespace

TEST(BodyUnits, SizeIsTheMedianOfTheFirstTrackedFrames) {
  features::BodyUnits u;
  EXPECT_EQ(u.scale().length, 1);  // nothing seen yet: as recorded
  EXPECT_EQ(u.scale().pace, 1);
  const V rest(-300, 0, 2000), rest_r(300, 0, 2000);
  u.add(body(100, rest, rest_r));  // 200 + 200 = 400 mm
  EXPECT_DOUBLE_EQ(u.scale().length, features::kNominalBodyMm / 400);
  raw::SkeletonFrame dropped = body(1000, rest, rest_r);  // a wild size with the shoulder untracked
  dropped.joints[raw::kLeftShoulder].position_confidence = 0;
  u.add(dropped);
  EXPECT_DOUBLE_EQ(u.scale().length, features::kNominalBodyMm / 400);
  u.add(body(1000, rest, rest_r));  // one outlier among three: the median holds
  u.add(body(100, rest, rest_r));
  EXPECT_DOUBLE_EQ(u.scale().length, features::kNominalBodyMm / 400);
  for (int i = 0; i < features::kBodyFrames; ++i) u.add(body(100, rest, rest_r));
  for (int i = 0; i < 100; ++i) u.add(body(300, rest, rest_r));  // after the first frames: fixed
  EXPECT_DOUBLE_EQ(u.scale().length, features::kNominalBodyMm / 400);
}

TEST(BodyUnits, PaceIsTheMeanSpeedOfTheFasterMovingHand) {
  const V rest_r(300, 0, 2000);
  features::BodyUnits still;
  for (int f = 0; f < 50; ++f) still.add(body(100, V(-300 + (f % 2), 0, 2000), rest_r));  // jitter
  EXPECT_EQ(still.scale().pace, 1);
  features::BodyUnits u;
  for (int f = 0; f < 40; ++f) u.add(body(100, V(-300 + 20.0 * f, 0, 2000), rest_r));  // 20 mm per frame
  EXPECT_DOUBLE_EQ(u.scale().pace, features::kNominalPace / 20);
  for (int f = 0; f < 40; ++f) u.add(body(100, V(500, 0, 2000), V(300 + 50.0 * f, 0, 2000)));  // the other, faster
  // 40 - kPaceLag frames at 20 mm, then the right hand's window fills: 40 - kPaceLag at 50 (the
  // frames in between see the left hand stopping, mixed speeds, all above the threshold).
  const double p = u.scale().pace;
  EXPECT_LT(p, features::kNominalPace / 20);
  EXPECT_GT(p, features::kNominalPace / 50);
  // A dropped hand's frozen position is no motion, and its window starts again.
  features::BodyUnits d;
  for (int f = 0; f < 30; ++f) {
    raw::SkeletonFrame s = body(100, V(-300 + 20.0 * f, 0, 2000), rest_r);
    if (f % 5 == 0) s.joints[raw::kLeftHand].position_confidence = 0;
    d.add(s);
  }
  EXPECT_EQ(d.scale().pace, 1);  // never kPaceLag + 1 tracked frames in a row
}

TEST(BodyUnits, EachFactorScalesItsColumns) {
  const features::Recording rec = [] {
    features::Recording r;
    r.id = "0123456789";
    r.objects.resize(1);
    r.centroids.resize(1);
    for (int f = 1; f <= 5; ++f) {
      r.skeleton.frames.push_back(body(100, V(-300 + 30.0 * f, 10.0 * f, 2000), V(300, 0, 2000 - 20.0 * f)));
      r.skeleton.frames.back().frame = f;
      raw::ObjectFrame o;
      o.frame = f;
      o.object_id = 1;
      o.box = {10, 20, 30, 40};
      r.objects[0].frames.push_back(o);
      r.centroids[0].push_back({f, V(100.0 * f, 0, 500), 100});
    }
    return r;
  }();
  std::vector<features::FrameData> a, b;
  for (int f : {1, 2, 3}) a.push_back(features::frame_data(rec, f));
  for (int f : {4, 5}) b.push_back(features::frame_data(rec, f));
  const features::FeatureOptions o;
  const auto plain = features::segment_features(a, o), scaled = features::segment_features(a, o, {2, 3});
  for (int i = 0; i < 18; ++i) EXPECT_NEAR(scaled.skeleton[i], 2 * plain.skeleton[i], 1e-9) << "position " << i;
  for (int i = 18; i < 23; ++i) EXPECT_EQ(scaled.skeleton[i], plain.skeleton[i]) << "zeros and head lean " << i;
  for (int k = 0; k < 8; ++k)
    for (int c = 0; c < 5; ++c) {
      const int i = 23 + 5 * k + c;
      EXPECT_NEAR(scaled.skeleton[i], (c < 3 ? 3 : 9) * plain.skeleton[i], 1e-4 * (1 + std::abs(plain.skeleton[i])))
          << "joint motion " << i;
    }
  for (int i = 0; i < 13; ++i) EXPECT_EQ(scaled.object[0][i], plain.object[0][i]) << "box, transform, centroid " << i;
  for (int i = 13; i < 18; ++i)
    EXPECT_NEAR(scaled.object[0][i], (i < 16 ? 3 : 9) * plain.object[0][i], 1e-4 * (1 + std::abs(plain.object[0][i])))
        << "object motion " << i;
  EXPECT_EQ(scaled.object_skeleton, plain.object_skeleton);  // the table does not grow with the person
  const auto t0 = features::temporal_features(a, b, o), t1 = features::temporal_features(a, b, o, {2, 3});
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(t1.object[0][i], (i % 2 ? 3 : 9) * t0.object[0][i], 1e-4 * (1 + std::abs(t0.object[0][i])));
  for (int i = 0; i < 16; ++i) EXPECT_NEAR(t1.skeleton[i], 9 * t0.skeleton[i], 1e-4 * (1 + std::abs(t0.skeleton[i])));
}

TEST(BodyUnits, AScaledPersonGivesTheSameSkeletonFeatures) {
  const fs::path root = fs::temp_directory_path() / ("body_units_" + std::to_string(std::random_device{}()));
  simulator::DatasetOptions so;
  so.activities = {simulator::activity_by_name("making_cereal")};
  so.styles = {simulator::default_styles()[0]};
  simulator::simulate_dataset(root, so);
  const auto entries = raw::find_recordings(root);
  ASSERT_FALSE(entries.empty());
  const features::Recording rec = features::load_recording(entries[0]);
  fs::remove_all(root);
  features::Recording big = rec;  // the same person 1.1 times as large about the camera
  for (auto& s : big.skeleton.frames)
    for (auto& j : s.joints) j.position *= 1.1;
  std::vector<std::vector<int>> sampled;
  for (const auto& iv : entries[0].intervals) {
    std::vector<int> s;
    for (int f = iv.start_frame; f <= iv.end_frame; f += 3) s.push_back(f);
    sampled.push_back(s);
  }
  features::FeatureOptions units;
  units.canonical_body = true;
  const auto a = features::video_features(rec, sampled, units), b = features::video_features(big, sampled, units);
  const features::FeatureOptions mm;  // the default: millimetres
  const auto a_mm = features::video_features(rec, sampled, mm), b_mm = features::video_features(big, sampled, mm);
  int differ = 0;
  for (std::size_t s = 0; s < sampled.size(); ++s) {
    const std::string what = "segment " + std::to_string(s + 1);
    expect_near(b.segments[s].skeleton, a.segments[s].skeleton, 0, 18, what + " positions on the body");
    expect_near(b.segments[s].skeleton, a.segments[s].skeleton, 23, 63, what + " joint motion");
    if (s > 0) expect_near(b.temporal[s - 1].skeleton, a.temporal[s - 1].skeleton, 0, 16, what + " temporal");
    for (int i = 0; i < 18; ++i)
      if (std::abs(b_mm.segments[s].skeleton[i] - a_mm.segments[s].skeleton[i]) > 1e-3) ++differ;
  }
  EXPECT_GT(differ, static_cast<int>(sampled.size()));  // in millimetres the larger person differs
}
