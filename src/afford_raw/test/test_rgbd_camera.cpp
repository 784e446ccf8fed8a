#include <gtest/gtest.h>


#include "afford_raw/camera.hpp"
#include "afford_raw/parse_error.hpp"
#include "afford_raw/rgbd.hpp"
#include "afford_raw/text_fields.hpp"
#include "afford_test_support/temp_dir.hpp"

using afford::testing::TempDir;

using namespace afford::raw;

namespace {
RgbdFrame small_frame(int frame, int w = 4, int h = 3) {
  RgbdFrame f;
  f.frame = frame;
  f.resize(w, h);
  for (std::size_t i = 0; i < f.depth.size(); ++i) {
    f.depth[i] = static_cast<std::uint16_t>(500 + 37 * i + frame);
    for (int c = 0; c < 3; ++c) f.rgb[i * 3 + c] = static_cast<std::uint8_t>((i * 50 + c * 80 + frame) % 256);
  }
  return f;
}
}  // namespace

TEST(RgbdText, RoundTripSeveralFramesAndGridOrder) {
  TempDir d;
  const auto file = rgbd_text_path(d.path, "0123456789");
  {
    RgbdTextWriter w(file);
    w.write(small_frame(1));
    w.write(small_frame(2));
  }
  RgbdTextReader r(file, 4, 3);
  RgbdFrame f;
  ASSERT_TRUE(r.next(f));
  EXPECT_EQ(f.frame, 1);
  EXPECT_EQ(f.depth, small_frame(1).depth);
  EXPECT_EQ(f.rgb, small_frame(1).rgb);
  EXPECT_EQ(f.depth_at(1, 2), 500 + 37 * 9 + 1);  // x outer-inner: index y*w + x
  ASSERT_TRUE(r.next(f));
  EXPECT_EQ(f.frame, 2);
  EXPECT_FALSE(r.next(f));
  // Text layout: frame, then R,G,B,D per pixel.
  const auto text = read_text_file(file);
  EXPECT_EQ(text.substr(0, text.find(',', text.find(',', text.find(',', text.find(',', 2) + 1) + 1) + 1)),
            "1,1,81,161,501");
}

TEST(RgbdText, MalformedFramesNameLineAndPixel) {
  TempDir d;
  const auto cases = std::vector<std::pair<std::string, std::string>>{
      {"1,1,2,3,4,1,2,3,4\n", "truncated"},                           // 2 of 4 pixels
      {"1" + std::string(",1,2,3,4") + ",1,2,3,4,1,x,3,4,1,2,3,4\n", "G of pixel (x=0, y=1)"},
      {"1,1,2,3,4,1,2,3,4,1,2,3,4,1,2,300,4\n", "outside 0..255"},
      {"1,1,2,3,4,1,2,3,4,1,2,3,4,1,2,3,70000\n", "depth"},
      {"1,1,2,3,4,1,2,3,4,1,2,3,4,1,2,3,4,5\n", "extra values"},
  };
  for (const auto& [text, needle] : cases) {
    const auto file = d.write("v_rgbd.txt", "1,1,2,3,4,1,2,3,4,1,2,3,4,1,2,3,4\n" + text);
    RgbdTextReader r(file, 2, 2);
    RgbdFrame f;
    ASSERT_TRUE(r.next(f));
    try {
      r.next(f);
      ADD_FAILURE() << "accepted " << text;
    } catch (const ParseError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
      EXPECT_EQ(e.line(), 2) << e.what();
    }
  }
  EXPECT_THROW(RgbdTextReader(d.path / "missing.txt"), ParseError);
}

TEST(RgbdPng, RoundTripAndBadFiles) {
  TempDir d;
  write_png_pair(small_frame(7, 5, 4), d.path);
  const RgbdFrame r = read_png_pair(d.path, 7);
  EXPECT_EQ(r.width, 5);
  EXPECT_EQ(r.depth, small_frame(7, 5, 4).depth);
  EXPECT_EQ(r.rgb, small_frame(7, 5, 4).rgb);
  EXPECT_THROW(read_png_pair(d.path, 8), ParseError);  // missing pair
  d.write("Depth_7.png", "not a png");
  EXPECT_THROW(read_png_pair(d.path, 7), ParseError);
  // An 8-bit depth image is rejected: depth must be 16-bit mm.
  write_png_pair(small_frame(9, 5, 4), d.path);
  std::filesystem::copy_file(d.path / "RGB_9.png", d.path / "Depth_9.png",
                             std::filesystem::copy_options::overwrite_existing);
  EXPECT_THROW(read_png_pair(d.path, 9), ParseError);
}

TEST(Camera, BackProjectionMatchesSpecConstants) {
  const Eigen::Vector3d c = back_project(320, 240, 1500);
  EXPECT_DOUBLE_EQ(c.x(), 0);
  EXPECT_DOUBLE_EQ(c.y(), 1500);
  EXPECT_DOUBLE_EQ(c.z(), 0);
  const Eigen::Vector3d p = back_project(640, 0, 1000);
  EXPECT_NEAR(p.x(), 320 * 1000 * 1.1147 / 640, 1e-9);   // 557.35
  EXPECT_NEAR(p.z(), 240 * 1000 * 0.8336 / 480, 1e-9);   // 416.8: Z up
  const Eigen::Vector3d uvd = project(p);
  EXPECT_NEAR(uvd.x(), 640, 1e-9);
  EXPECT_NEAR(uvd.y(), 0, 1e-9);
  EXPECT_EQ(pixel_index(3, 2), 2 * 640 + 3);
}

TEST(Camera, WorldTransformAndYZSwap) {
  Eigen::Matrix4d t = Eigen::Matrix4d::Identity();
  t.topRightCorner<3, 1>() = Eigen::Vector3d(10, 20, 30);
  const Eigen::Vector3d w = joint_to_world(t, {1, 2, 3});  // OpenNI x=1, y(up)=2, z(away)=3
  EXPECT_EQ(w, Eigen::Vector3d(11, 23, 32));
  EXPECT_EQ(camera_to_openni(openni_to_camera({4, 5, 6})), Eigen::Vector3d(4, 5, 6));
}
