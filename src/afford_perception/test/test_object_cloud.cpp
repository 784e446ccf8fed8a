// Perception on ray-cast RGB-D frames of the simulator, whose scene we know.
#include <gtest/gtest.h>

#include <random>

#include "afford_perception/object_cloud.hpp"
#include "afford_raw/camera.hpp"
#include "afford_simulator/simulator.hpp"

using namespace afford;
namespace fs = std::filesystem;

namespace {
struct Scene : ::testing::Test {
  static simulator::SimulatedVideo video;
  static raw::RgbdFrame frame;
  static void SetUpTestSuite() {
    simulator::VideoOptions o;
    o.activity = simulator::activity_by_name("making_cereal");
    o.style = simulator::default_styles()[0];
    o.seed = 11;
    o.rgbd = simulator::RgbdOutput::Png;
    o.rgbd_max_frames = 1;
    video = simulator::simulate_video(o);
    const fs::path dir = fs::temp_directory_path() / ("afford_perception_" + std::to_string(std::random_device{}()));
    simulator::write_video(video, o, dir);
    frame = raw::read_png_pair(dir / video.id, 1);
    fs::remove_all(dir);
  }
};
simulator::SimulatedVideo Scene::video;
raw::RgbdFrame Scene::frame;
}  // namespace

TEST_F(Scene, FindsTheTablePlane) {
  const auto t = perception::find_table(frame, video.global_transform);
  ASSERT_TRUE(t.found);
  EXPECT_GT(t.world_plane.z(), 0.99);                  // horizontal
  EXPECT_NEAR(-t.world_plane[3] / t.world_plane.z(), 750, 10);  // at the table height
  EXPECT_GT(t.inliers, 1000);
}

TEST_F(Scene, ObjectCentroidsMatchTheScene) {
  const auto t = perception::find_table(frame, video.global_transform);
  for (std::size_t k = 0; k < video.objects.size(); ++k) {
    const auto c = perception::object_cloud(frame, video.global_transform, t, video.objects[k].frames[0].box);
    ASSERT_FALSE(c.occluded()) << k;
    // The visible surface lies within the object's box, in front of and above its centre.
    const Eigen::Vector3d centre = video.true_centres[k][0];
    EXPECT_NEAR(c.centroid.x(), centre.x(), 40) << k;
    EXPECT_LT(c.centroid.y(), centre.y() + 5) << k;
    EXPECT_GT(c.centroid.z(), 755) << k;  // above the table
    // ... and agrees with the simulator's perception stand-in.
    EXPECT_LT((c.centroid - video.centroids[k][0].centroid).norm(), 80) << k;
    for (int i : c.indices) EXPECT_GT(frame.depth[i], 0);
  }
}

TEST_F(Scene, FewPointsFallBackAndFlagOcclusion) {
  const auto t = perception::find_table(frame, video.global_transform);
  // Everything in the box beyond 3500 mm: no object point.
  raw::RgbdFrame far = frame;
  for (int v = 5; v <= 20; ++v)
    for (int u = 300; u <= 340; ++u) far.depth[raw::pixel_index(u, v)] = 3600;
  const auto wall = perception::object_cloud(far, video.global_transform, t, {300, 5, 340, 20});
  EXPECT_TRUE(wall.occluded());
  EXPECT_EQ(wall.centroid, Eigen::Vector3d::Zero());
  // An object whose depth is lost (e.g. hidden) keeps (0,0,0).
  raw::RgbdFrame hidden = frame;
  const auto& box = video.objects[0].frames[0].box;
  for (int v = static_cast<int>(box[1]); v <= box[3]; ++v)
    for (int u = static_cast<int>(box[0]); u <= box[2]; ++u) hidden.depth[raw::pixel_index(u, v)] = 0;
  const auto c = perception::object_cloud(hidden, video.global_transform, t, box);
  EXPECT_TRUE(c.occluded());
  EXPECT_EQ(c.centroid, Eigen::Vector3d::Zero());
}

TEST_F(Scene, NoTableInAnEmptyFrame) {
  raw::RgbdFrame empty;
  empty.resize(raw::kImageWidth, raw::kImageHeight);
  EXPECT_FALSE(perception::find_table(empty, video.global_transform).found);
}

#include "afford_perception/perceive_recording.hpp"
#include "afford_raw/parse_error.hpp"

TEST(PerceiveRecording, WritesCentroidsForTheRgbdFrames) {
  const fs::path dir = fs::temp_directory_path() / ("afford_perceive_" + std::to_string(std::random_device{}()));
  simulator::VideoOptions o;
  o.activity = simulator::activity_by_name("picking_objects");
  o.seed = 3;
  o.rgbd = simulator::RgbdOutput::Text;
  o.rgbd_max_frames = 2;
  const auto v = simulator::simulate_video(o);
  simulator::write_video(v, o, dir);
  const auto entries = raw::find_recordings(dir);
  ASSERT_EQ(entries.size(), 1u);
  fs::remove(raw::centroids_path(dir, v.id, 1));
  const auto r = perception::perceive_recording(entries[0]);
  EXPECT_EQ(r.frames, 2);
  EXPECT_EQ(r.tables_missed, 0);
  const auto c = raw::read_centroids(raw::centroids_path(dir, v.id, 1));
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c[1].frame, 2);
  EXPECT_LT((c[0].centroid - v.centroids[0][0].centroid).norm(), 80);
  // Without RGB-D frames there is nothing to perceive: a clear error.
  fs::remove(raw::rgbd_text_path(dir, v.id));
  EXPECT_THROW(perception::perceive_recording(entries[0]), raw::ParseError);
  fs::remove_all(dir);
}
