// The canonical hand (handedness.hpp): the mirror is its own inverse and keeps joint frames
// rotations; the leading hand needs a clear lead and ignores dropped joints; a right-handed
// simulated recording and its mirror image (a left-handed person) give the same features once the
// hand has led, and the left-handed simulated subject is seen in the mirror.
#include <gtest/gtest.h>

#include <random>

#include <Eigen/LU>

#include "afford_features/handedness.hpp"
#include "afford_features/raw_features.hpp"
#include "afford_raw/recording_folders.hpp"
#include "afford_segmentation/merge_and_sample.hpp"
#include "afford_simulator/simulator.hpp"

using namespace afford;
namespace fs = std::filesystem;

namespace {

struct SimulatedPair {
  fs::path root;
  std::vector<raw::RecordingEntry> entries;  // subject 1 (right-handed), subject 4 (left-handed)
  std::vector<features::Recording> recs;
  SimulatedPair() {
    root = fs::temp_directory_path() / ("handedness_" + std::to_string(std::random_device{}()));
    simulator::DatasetOptions o;
    o.activities = {simulator::activity_by_name("making_cereal")};
    const auto styles = simulator::default_styles();
    o.styles = {styles[0], styles[2]};
    simulator::simulate_dataset(root, o);
    entries = raw::find_recordings(root);
    for (const auto& e : entries) recs.push_back(features::load_recording(e));
  }
  ~SimulatedPair() { fs::remove_all(root); }
};

// The ground-truth segments' sampled frames (every 3rd frame of each labelled interval).
std::vector<std::vector<int>> sampled_segments(const raw::RecordingEntry& e) {
  std::vector<std::vector<int>> out;
  for (const auto& iv : e.intervals) {
    std::vector<int> s;
    for (int f = iv.start_frame; f <= iv.end_frame; f += 3) s.push_back(f);
    out.push_back(s);
  }
  return out;
}

void expect_near(const std::vector<double>& a, const std::vector<double>& b, const std::string& what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (std::size_t i = 0; i < a.size(); ++i)
    EXPECT_NEAR(a[i], b[i], 1e-4 * (1 + std::abs(b[i]))) << what << " column " << i;
}

}  // namespace

TEST(Handedness, TheMirrorIsItsOwnInverseAndKeepsRotations) {
  SimulatedPair d;
  const auto& rec = d.recs[0];
  const auto once = features::mirrored(rec), twice = features::mirrored(once);
  ASSERT_EQ(twice.skeleton.frames.size(), rec.skeleton.frames.size());
  for (std::size_t i = 0; i < rec.skeleton.frames.size(); i += 37)
    for (int j = 0; j < raw::kNumJoints; ++j) {
      const auto& a = rec.skeleton.frames[i].joints[j];
      const auto& b = twice.skeleton.frames[i].joints[j];
      EXPECT_LT((a.position - b.position).norm(), 1e-9);
      EXPECT_LT((a.orientation - b.orientation).norm(), 1e-12);
      EXPECT_NEAR(once.skeleton.frames[i].joints[j].orientation.determinant(), a.orientation.determinant(), 1e-9);
    }
  // Left and right swap: the mirror's left hand is the recording's right hand, reflected.
  const auto& f0 = rec.skeleton.frames[0];
  const auto& m0 = once.skeleton.frames[0];
  EXPECT_NEAR(m0.joints[raw::kLeftHand].position.y(), f0.joints[raw::kRightHand].position.y(), 1e-9);
  EXPECT_NEAR(m0.joints[raw::kLeftHand].position.x() + f0.joints[raw::kRightHand].position.x(),
              2 * f0.joints[raw::kTorso].position.x(), 1e-9);
  for (std::size_t k = 0; k < rec.objects.size(); ++k)
    for (std::size_t i = 0; i < rec.objects[k].frames.size(); i += 41) {
      EXPECT_EQ(twice.objects[k].frames[i].transform, rec.objects[k].frames[i].transform);
      for (int c = 0; c < 4; ++c) EXPECT_NEAR(twice.objects[k].frames[i].box[c], rec.objects[k].frames[i].box[c], 1e-9);
      EXPECT_LT((twice.centroids[k][i].centroid - rec.centroids[k][i].centroid).norm(), 1e-9);
    }
}

TEST(Handedness, TheLeadingHandNeedsAClearLeadAndIgnoresDroppedJoints) {
  raw::SkeletonFrame s;
  for (auto& j : s.joints) j.position_confidence = 1;
  s.joints[raw::kTorso].position = {0, 0, 2000};
  s.joints[raw::kLeftHand].position = {200, -100, 1900};
  s.joints[raw::kRightHand].position = {-200, -100, 1900};
  features::LeadingHand lead;
  lead.add(s);
  EXPECT_FALSE(lead.left());
  s.joints[raw::kLeftHand].position.y() += features::kLeadMarginMm * 0.8;  // not a clear lead yet
  lead.add(s);
  EXPECT_FALSE(lead.left());
  raw::SkeletonFrame dropped = s;  // a dropped left hand far away says nothing
  dropped.joints[raw::kLeftHand].position.x() += 1000;
  dropped.joints[raw::kLeftHand].position_confidence = 0;
  lead.add(dropped);
  EXPECT_FALSE(lead.left());
  s.joints[raw::kLeftHand].position.z() -= 300;  // reaching forward
  lead.add(s);
  EXPECT_TRUE(lead.left());
  // The whole body walking does not move the hands relative to the torso.
  features::LeadingHand walk;
  for (int i = 0; i < 10; ++i) {
    raw::SkeletonFrame w = s;
    for (auto& j : w.joints) j.position.x() += 100.0 * i;
    walk.add(w);
  }
  EXPECT_FALSE(walk.left());
}

TEST(Handedness, AMirroredPersonGivesTheOriginalFeaturesOnceTheHandLeads) {
  SimulatedPair d;
  const auto& right = d.recs[0];
  ASSERT_EQ(d.entries[0].label.subject, 1);
  const auto sampled = sampled_segments(d.entries[0]);
  const features::Recording left = features::mirrored(right);  // the same person, left-handed
  const auto a = features::video_features(right, sampled, {});
  const auto b = features::video_features(left, sampled, {});
  features::FeatureOptions recorded;
  recorded.canonical_hand = false;
  const auto as_recorded = features::video_features(right, sampled, recorded);
  int mirrored = 0;
  for (std::size_t s = 0; s < sampled.size(); ++s) {
    EXPECT_FALSE(a.mirrored[s]) << "segment " << s + 1 << " of the right-handed person";
    expect_near(a.segments[s].skeleton, as_recorded.segments[s].skeleton, "right-handed, canonical = recorded");
    if (!b.mirrored[s]) continue;
    ++mirrored;
    const std::string what = "segment " + std::to_string(s + 1);
    expect_near(b.segments[s].skeleton, a.segments[s].skeleton, what + " sub-activity");
    for (std::size_t k = 0; k < a.segments[s].object.size(); ++k) {
      expect_near(b.segments[s].object[k], a.segments[s].object[k], what + " object");
      expect_near(b.segments[s].object_skeleton[k], a.segments[s].object_skeleton[k], what + " object-sub-activity");
    }
    if (s > 0 && b.mirrored[s - 1]) expect_near(b.temporal[s - 1].skeleton, a.temporal[s - 1].skeleton, what + " temporal");
  }
  // Only the first null segment (hands at rest) is left as recorded.
  EXPECT_GE(mirrored, static_cast<int>(sampled.size()) - 1);
  // The simulated left-handed subject leads with the left hand.
  ASSERT_EQ(d.entries[1].label.subject, 4);
  const auto own = features::video_features(d.recs[1], sampled_segments(d.entries[1]), {});
  EXPECT_GE(std::count(own.mirrored.begin(), own.mirrored.end(), true), static_cast<long>(own.mirrored.size()) - 1);
}
