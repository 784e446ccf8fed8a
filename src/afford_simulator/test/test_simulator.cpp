#include <gtest/gtest.h>

#include <afford_test_support/cad120.hpp>
#include <algorithm>
#include <random>
#include <map>
#include <set>
#include <sstream>

#include "afford_raw/camera.hpp"
#include "afford_raw/global_transform.hpp"
#include "afford_raw/label_files.hpp"
#include "afford_raw/object_track.hpp"
#include "afford_raw/rgbd.hpp"
#include "afford_raw/text_fields.hpp"
#include "afford_simulator/simulator.hpp"

using namespace afford;
using namespace afford::simulator;
namespace fs = std::filesystem;

namespace {
struct TempDir {
  fs::path path;
  TempDir() {
    path = fs::temp_directory_path() / ("afford_sim_test_" + std::to_string(std::random_device{}()));
    fs::create_directories(path);
  }
  ~TempDir() { std::error_code ec; fs::remove_all(path, ec); }
};

VideoOptions cereal(std::uint64_t seed) {
  VideoOptions o;
  o.activity = activity_by_name("making_cereal");
  o.style = default_styles()[0];
  o.seed = seed;
  return o;
}
}  // namespace

TEST(Simulator, DeterministicForASeed) {
  const auto a = simulate_video(cereal(7)), b = simulate_video(cereal(7)), c = simulate_video(cereal(8));
  EXPECT_EQ(raw::format_skeleton(a.skeleton), raw::format_skeleton(b.skeleton));
  EXPECT_EQ(raw::format_object_track(a.objects[1]), raw::format_object_track(b.objects[1]));
  EXPECT_NE(raw::format_skeleton(a.skeleton), raw::format_skeleton(c.skeleton));
}

TEST(Simulator, MakingCerealFollowsThePaper) {
  const auto v = simulate_video(cereal(1));
  EXPECT_EQ(v.activity_label.object_types, (std::vector<std::string>{"bowl", "box", "milk"}));
  std::set<std::string> subs, affs;
  for (const auto& l : v.labels) {
    subs.insert(l.sub_activity);
    ASSERT_EQ(l.affordances.size(), 3u);
    affs.insert(l.affordances.begin(), l.affordances.end());
  }
  EXPECT_EQ(subs, (std::set<std::string>{"reaching", "moving", "pouring", "placing"}));
  EXPECT_TRUE(affs.count("pourto") && affs.count("pourable") && affs.count("reachable"));
  // Intervals tile the video: 1..n without gaps, every frame has skeleton and object lines.
  int next = 1;
  for (const auto& l : v.labels) { EXPECT_EQ(l.start_frame, next); next = l.end_frame + 1; }
  EXPECT_EQ(static_cast<int>(v.skeleton.frames.size()), next - 1);
  for (const auto& o : v.objects) EXPECT_EQ(o.frames.size(), v.skeleton.frames.size());
  EXPECT_GE(v.labels.size(), 10u);
}

TEST(Simulator, EveryActivityUsesItsTable2SubActivities) {
  // Paper Table 2 (scrubbing = cleaning); picking has no placing, taking food no moving is
  // allowed to differ: we check the ticks we simulate are a subset of the row.
  const std::map<std::string, std::set<std::string>> table2 = {
      {"arranging_objects", {"reaching", "moving", "placing", "null"}},
      {"cleaning_objects", {"reaching", "moving", "opening", "closing", "cleaning", "null", "placing"}},  // + placing the cloth
      {"having_meal", {"reaching", "moving", "eating", "drinking", "null", "placing"}},  // + placing the cup
      {"making_cereal", {"reaching", "moving", "placing", "pouring", "null"}},
      {"microwaving_food", {"reaching", "moving", "placing", "opening", "closing", "null"}},
      {"picking_objects", {"reaching", "moving", "null"}},
      {"stacking_objects", {"reaching", "moving", "placing", "null"}},
      {"taking_food", {"reaching", "moving", "placing", "opening", "closing", "null"}},
      {"taking_medicine", {"reaching", "moving", "placing", "opening", "eating", "drinking", "null"}},
      {"unstacking_objects", {"reaching", "moving", "placing", "null"}}};
  for (const auto& [name, row] : table2)
    for (int variant = 0; variant < 4; ++variant) {
      VideoOptions o;
      o.activity = activity_by_name(name);
      EXPECT_EQ(activity_script(o.activity, variant).folder, name);
      o.variant = variant;
      o.style = default_styles()[variant];
      const auto v = simulate_video(o);
      for (const auto& l : v.labels) {
        EXPECT_TRUE(row.count(l.sub_activity)) << name << " " << l.sub_activity;
        EXPECT_EQ(l.affordances.size(), v.activity_label.object_types.size());
      }
      EXPECT_GE(v.skeleton.frames.size(), 100u);
    }
}

TEST(Simulator, SegmentBoundariesAreNotMarkedInTheData) {
  // Honesty: without noise the hand path is continuous across segment boundaries, so the
  // segmentation has to find them from the motion.
  VideoOptions o = cereal(3);
  o.noise.joint_jitter_mm = 0;
  o.noise.dropout_per_frame = 0;
  const auto v = simulate_video(o);
  double max_jump = 0;
  for (const auto& l : v.labels) {
    if (l.start_frame == 1) continue;
    const auto& a = v.skeleton.frames[l.start_frame - 2].joints[raw::kRightHand].position;
    const auto& b = v.skeleton.frames[l.start_frame - 1].joints[raw::kRightHand].position;
    max_jump = std::max(max_jump, (a - b).norm());
  }
  EXPECT_LT(max_jump, 30.0);
}

TEST(Simulator, NoiseDropsJointsAndOccludesObjects) {
  VideoOptions o = cereal(5);
  o.noise.dropout_per_frame = 0.02;
  const auto v = simulate_video(o);
  int dropped = 0, occluded = 0;
  for (const auto& f : v.skeleton.frames)
    for (const auto& j : f.joints) dropped += j.position_confidence == 0;
  for (const auto& c : v.centroids)
    for (const auto& x : c) occluded += x.occluded();
  EXPECT_GT(dropped, 0);
  EXPECT_GT(occluded, 0);
  // An occluded object keeps the (0,0,0) fallback centroid.
  for (const auto& c : v.centroids)
    for (const auto& x : c) {
      if (x.occluded()) { EXPECT_EQ(x.centroid, Eigen::Vector3d::Zero()); }
    }
}

TEST(Simulator, SkeletonIsInOpenNICoordinatesOfTheCamera) {
  VideoOptions o = cereal(2);
  o.noise.joint_jitter_mm = 0;
  const auto v = simulate_video(o);
  const auto& j = v.skeleton.frames[0].joints;
  // Head above torso (OpenNI y up), the person 1.5-3 m away (z), the centroid of the first object
  // (on the table) maps back to world z above the table.
  EXPECT_GT(j[raw::kHead].position.y(), j[raw::kTorso].position.y() + 200);
  EXPECT_GT(j[raw::kTorso].position.z(), 1500);
  EXPECT_LT(j[raw::kTorso].position.z(), 3000);
  const Eigen::Vector3d head_world = raw::joint_to_world(v.global_transform, j[raw::kHead].position);
  EXPECT_NEAR(head_world.z(), 0.93 * 1750, 80);
}

TEST(Simulator, WritesACad120FolderThatReadsBack) {
  TempDir d;
  VideoOptions o = cereal(4);
  o.rgbd = RgbdOutput::Png;
  o.rgbd_max_frames = 2;
  const auto v = simulate_video(o);
  write_video(v, o, d.path);
  const auto sk = raw::read_skeleton(d.path / (v.id + ".txt"));
  EXPECT_EQ(sk.frames.size(), v.skeleton.frames.size());
  const auto labels = raw::read_activity_labels(d.path / "activityLabel.txt");
  ASSERT_EQ(labels.size(), 1u);
  EXPECT_EQ(labels[0].activity, "cereal");
  EXPECT_EQ(raw::read_labeling(d.path / "labeling.txt").size(), v.labels.size());
  EXPECT_EQ(raw::read_object_track(raw::object_track_path(d.path, v.id, 3)).frames.size(), sk.frames.size());
  const Eigen::Matrix4d t = raw::read_global_transform(raw::global_transform_path(d.path, v.id));
  // RGB-D: the object box of frame 1 sees the object's depth; table pixels map to world z ~ 750.
  const auto rgbd = raw::read_png_pair(d.path / v.id, 1);
  EXPECT_FALSE(fs::exists(d.path / v.id / "RGB_3.png"));
  const auto& box = v.objects[0].frames[0].box;
  const int u = static_cast<int>((box[0] + box[2]) / 2), vv = static_cast<int>((box[1] + box[3]) / 2);
  const auto p = raw::to_world(t, raw::back_project(u, vv, rgbd.depth_at(u, vv)));
  EXPECT_NEAR(p.x(), v.true_centres[0][0].x(), 120);
  EXPECT_GT(p.z(), 740);
  EXPECT_LT(p.z(), 900);
  // The rows that look at the table (1.35-1.95 m ahead, 0.4 m below the camera) see its top.
  int table_hits = 0;
  for (int row = 225; row < 265; row += 4)
    for (int uu = 0; uu < 640; uu += 8) {
      const int d0 = rgbd.depth_at(uu, row);
      if (!d0) continue;
      const auto q = raw::to_world(t, raw::back_project(uu, row, d0));
      table_hits += std::abs(q.z() - 750) < 15;
    }
  EXPECT_GT(table_hits, 10);
}

TEST(Simulator, DatasetHasFoldsAndAllActivities) {
  TempDir d;
  DatasetOptions o;
  o.activities = {activity_by_name("picking_objects"), activity_by_name("arranging_objects")};
  const int n = simulate_dataset(d.path, o);
  EXPECT_EQ(n, 8);
  int lines = 0;
  for (int k = 1; k <= 4; ++k) {
    const auto f = raw::read_text_file(d.path / "folds" / ("fold" + std::to_string(k) + ".txt"));
    const auto cv = raw::read_text_file(d.path / "folds" / ("cvfold" + std::to_string(k) + ".txt"));
    lines += std::count(f.begin(), f.end(), '\n') + std::count(cv.begin(), cv.end(), '\n');
  }
  EXPECT_EQ(lines, 8);
  EXPECT_TRUE(fs::exists(d.path / "Subject4_annotations" / "picking_objects" / "activityLabel.txt"));
  EXPECT_EQ(raw::read_activity_labels(d.path / "Subject5_annotations" / "arranging_objects" / "activityLabel.txt")[0].subject, 5);
}

// The held-out third (cvfold) of every subject holds one video of every activity with 3 videos
// per pair: the activity SVM trained on cvfold rows sees every activity.
TEST(Simulator, HeldOutVideosCoverEveryActivity) {
  TempDir d;
  DatasetOptions o;
  o.videos_per_pair = 3;
  o.activities = {activity_by_name("picking_objects"), activity_by_name("arranging_objects"),
                  activity_by_name("having_meal")};
  o.noise.dropout_per_frame = 0;
  ASSERT_EQ(simulate_dataset(d.path, o), 36);
  for (int k = 1; k <= 4; ++k) {
    std::istringstream cv(raw::read_text_file(d.path / "folds" / ("cvfold" + std::to_string(k) + ".txt")));
    std::set<std::string> activities;
    int lines = 0;
    for (std::string line; std::getline(cv, line); ++lines)
      activities.insert(line.substr(line.rfind('/') + 3, 2));  // 1<subject><activity>...: digits 2-3
    EXPECT_EQ(lines, 3) << k;
    EXPECT_EQ(activities.size(), 3u) << k;
  }
}

