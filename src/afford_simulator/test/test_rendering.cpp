// The renderer: object appearance (shape and pattern per type) and the true boxes beside it.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>

#include "afford_raw/object_track.hpp"
#include "afford_simulator/rendering.hpp"

using namespace afford;
using namespace afford::simulator;
namespace fs = std::filesystem;

namespace {
SimulatedVideo cereal_video() {
  VideoOptions o;
  o.activity = activity_by_name("making_cereal");
  o.style = default_styles()[0];
  o.seed = 21;
  return simulate_video(o);
}

int type_index(const SimulatedVideo& v, const std::string& type) {
  const auto& t = v.activity_label.object_types;
  return static_cast<int>(std::find(t.begin(), t.end(), type) - t.begin());
}
}  // namespace

TEST(Rendering, TrueBoxesLieInTheProjectedBoxesAndSeeEveryObject) {
  const auto v = cereal_video();
  std::mt19937_64 rng(5);
  const auto f = render_scene(v, 0, 0, rng);
  ASSERT_EQ(f.truth.size(), v.objects.size());
  for (std::size_t k = 0; k < f.truth.size(); ++k) {
    const auto& t = f.truth[k];
    const auto& box = v.objects[k].frames[0].box;  // the whole 3-D box projected, +-1.5 px noise
    ASSERT_TRUE(t.visible()) << k;
    EXPECT_GE(t.box[0], box[0] - 6) << k;
    EXPECT_GE(t.box[1], box[1] - 6) << k;
    EXPECT_LE(t.box[2], box[2] + 6) << k;
    EXPECT_LE(t.box[3], box[3] + 6) << k;
    EXPECT_LE(t.visible_pixels, t.unoccluded_pixels);
    const double area = (t.box[2] - t.box[0] + 1) * (t.box[3] - t.box[1] + 1);
    EXPECT_LE(t.visible_pixels, area) << k;
    EXPECT_GT(t.visible_pixels, 0.3 * area) << k;
  }
}

TEST(Rendering, ObjectsHaveShapeAndPattern) {
  const auto v = cereal_video();
  std::mt19937_64 rng(5);
  const auto f = render_scene(v, 0, 0, rng);
  for (std::size_t k = 0; k < f.truth.size(); ++k) {
    const auto& b = f.truth[k].box;
    std::set<int> colours;  // coarse colours inside the object's box: faces, shading and pattern
    for (int y = static_cast<int>(b[1]); y <= b[3]; ++y)
      for (int x = static_cast<int>(b[0]); x <= b[2]; ++x) {
        const std::size_t i = (static_cast<std::size_t>(y) * 640 + x) * 3;
        colours.insert((f.rgbd.rgb[i] / 32) * 64 + (f.rgbd.rgb[i + 1] / 32) * 8 + f.rgbd.rgb[i + 2] / 32);
      }
    EXPECT_GE(colours.size(), 4u) << v.activity_label.object_types[k];
  }
  // A bowl is round: its silhouette leaves the corners of its image box empty.
  const int bowl = type_index(v, "bowl");
  ASSERT_LT(bowl, static_cast<int>(f.truth.size()));
  const auto& t = f.truth[bowl];
  const double area = (t.box[2] - t.box[0] + 1) * (t.box[3] - t.box[1] + 1);
  EXPECT_LT(t.unoccluded_pixels, 0.93 * area);
  // Instances differ a little; the same object of the same video is the same.
  const auto a = object_appearance("bowl", v.id, 0), b2 = object_appearance("bowl", "1999999999", 0);
  EXPECT_EQ(a.base, object_appearance("bowl", v.id, 0).base);
  EXPECT_NE(a.base, b2.base);
  EXPECT_EQ(a.shape, ObjectShape::Bowl);
  EXPECT_EQ(object_appearance("box", v.id, 1).shape, ObjectShape::Box);
}

TEST(Rendering, DeterministicAndTheHandOccludes) {
  const auto v = cereal_video();
  std::mt19937_64 r1(9), r2(9);
  const auto f1 = render_scene(v, 3, 1.4e-6, r1), f2 = render_scene(v, 3, 1.4e-6, r2);
  EXPECT_EQ(f1.rgbd.rgb, f2.rgbd.rgb);
  EXPECT_EQ(f1.rgbd.depth, f2.rgbd.depth);
  // Somewhere in the video a hand covers part of an object it reaches for.
  double most = 0;
  std::mt19937_64 rng(1);
  for (std::size_t i = 0; i < v.scenes.size(); i += 16) {
    const auto f = render_scene(v, static_cast<int>(i), 0, rng);
    for (const auto& t : f.truth) most = std::max(most, t.hand_occlusion());
  }
  EXPECT_GT(most, 0.1);
}

TEST(Rendering, WriteVideoPutsTrueBoxesBesideTheFrames) {
  const fs::path dir = fs::temp_directory_path() / ("afford_render_" + std::to_string(std::random_device{}()));
  VideoOptions o;
  o.activity = activity_by_name("making_cereal");
  o.seed = 21;
  o.rgbd = RgbdOutput::Png;
  o.rgbd_max_frames = 2;
  const auto v = simulate_video(o);
  write_video(v, o, dir);
  for (std::size_t k = 0; k < v.objects.size(); ++k) {
    const auto track = raw::read_object_track(raw::truth_track_path(dir, v.id, static_cast<int>(k) + 1));
    ASSERT_EQ(track.frames.size(), 2u);
    EXPECT_EQ(track.frames[1].frame, 2);
    EXPECT_EQ(track.frames[0].object_id, static_cast<int>(k) + 1);
    EXPECT_GT(track.frames[0].transform[0], 0);                           // visible pixels
    EXPECT_GE(track.frames[0].transform[1], track.frames[0].transform[0]);  // without the person
  }
  // Without RGB-D there is no truth file.
  fs::remove_all(dir);
  o.rgbd = RgbdOutput::None;
  write_video(v, o, dir);
  EXPECT_FALSE(fs::exists(raw::truth_track_path(dir, v.id, 1)));
  fs::remove_all(dir);
}
