// The Perception component's message side without DDS: images in and refused, frames paired by
// stamp in skeleton order (late, missing and orphaned images), the fixed object slots of a video,
// and the two output messages (ObjectTrackArray as Features reads it, Detection3DArray in the
// image's optical frame).
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "afford_components/perception_messages.hpp"
#include "afford_components/recording_messages.hpp"

using namespace afford_components;
namespace perception = afford::perception;
namespace raw = afford::raw;
using namespace std::chrono_literals;

namespace {

raw::RgbdFrame pattern_frame(int frame) {
  raw::RgbdFrame f;
  f.frame = frame;
  f.resize(raw::kImageWidth, raw::kImageHeight);
  for (std::size_t i = 0; i < f.rgb.size(); ++i) f.rgb[i] = static_cast<uint8_t>(i * 7 + frame);
  for (std::size_t i = 0; i < f.depth.size(); ++i) f.depth[i] = static_cast<uint16_t>(500 + i % 3000);
  return f;
}

std_msgs::msg::Header header_at(int64_t ns, const std::string& frame_id = "camera_color_optical_frame") {
  builtin_interfaces::msg::Time t;
  t.sec(static_cast<int32_t>(ns / 1000000000));
  t.nanosec(static_cast<uint32_t>(ns % 1000000000));
  return make_header(t, frame_id);
}

afford_msgs::msg::Skeleton skeleton_msg(int frame, const std::string& video = "v1") {
  raw::SkeletonFrame s;
  s.frame = frame;
  auto m = to_message(s, video);
  m.header(header_at(frame * 33333333LL));
  return m;
}

sensor_msgs::msg::Image color_msg(int frame) {
  auto m = color_image(pattern_frame(frame));
  m.header(header_at(frame * 33333333LL));
  return m;
}

sensor_msgs::msg::Image depth_msg(int frame) {
  auto m = depth_image(pattern_frame(frame));
  m.header(header_at(frame * 33333333LL));
  return m;
}

perception::TrackedObject object(int id, double x, perception::LostReason lost = perception::LostReason::None) {
  perception::TrackedObject o;
  o.track_id = id;
  o.detection.object_type = "cup";
  o.detection.image_box = {x, 10.4, x + 20.6, 40};
  o.detection.centroid = {x, 2000, 300};
  o.detection.num_points = 150;
  o.detection.score = 0.75;
  o.detection.world_box.min = {x - 50, 1950, 250};
  o.detection.world_box.max = {x + 50, 2050, 400};
  o.lost = lost;
  o.frames_tracked = 3;
  return o;
}

perception::FrameObjects frame_objects(int frame, std::vector<perception::TrackedObject> objects) {
  perception::FrameObjects f;
  f.frame = frame;
  f.objects = std::move(objects);
  return f;
}

}  // namespace

// --- images -----------------------------------------------------------------------------------

TEST(PerceptionImages, TheRecordingSourcesImagesComeBackAsTheFrame) {
  const auto f = pattern_frame(7);
  const auto back = rgbd_from_images(color_image(f), depth_image(f), 7);
  EXPECT_EQ(back.frame, 7);
  EXPECT_EQ(back.width, f.width);
  EXPECT_EQ(back.height, f.height);
  EXPECT_EQ(back.rgb, f.rgb);
  EXPECT_EQ(back.depth, f.depth);
}

TEST(PerceptionImages, PaddedRowsAndBigEndianDepthAreRead) {
  const auto f = pattern_frame(2);
  auto color = color_image(f);
  auto depth = depth_image(f);
  // Rows padded by 4 bytes; depth big-endian.
  std::vector<uint8_t> c, d;
  for (int v = 0; v < f.height; ++v) {
    c.insert(c.end(), f.rgb.begin() + 3 * f.width * v, f.rgb.begin() + 3 * f.width * (v + 1));
    c.insert(c.end(), 4, 0xee);
    for (int u = 0; u < f.width; ++u) {
      const uint16_t z = f.depth[static_cast<std::size_t>(v) * f.width + u];
      d.push_back(static_cast<uint8_t>(z >> 8));
      d.push_back(static_cast<uint8_t>(z & 0xff));
    }
  }
  color.step(3 * f.width + 4);
  color.data(c);
  depth.is_bigendian(1);
  depth.data(d);
  const auto back = rgbd_from_images(color, depth, 2);
  EXPECT_EQ(back.rgb, f.rgb);
  EXPECT_EQ(back.depth, f.depth);
}

TEST(PerceptionImages, WrongEncodingSizeOrDataIsRefusedNamingTheImage) {
  const auto f = pattern_frame(1);
  const auto expect_refused = [](const sensor_msgs::msg::Image& c, const sensor_msgs::msg::Image& d,
                                 const std::string& words) {
    try {
      rgbd_from_images(c, d, 1);
      ADD_FAILURE() << "accepted; expected: " << words;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    }
  };
  auto bgr = color_image(f);
  bgr.encoding("bgr8");
  expect_refused(bgr, depth_image(f), "colour image: encoding 'bgr8', expected rgb8");
  auto float_depth = depth_image(f);
  float_depth.encoding("32FC1");
  expect_refused(color_image(f), float_depth, "depth image: encoding '32FC1', expected 16UC1");
  raw::RgbdFrame small;
  small.resize(320, 240);
  expect_refused(color_image(small), depth_image(small), "colour image: 320x240, the camera model is 640x480");
  expect_refused(color_image(f), depth_image(small), "depth image: 320x240");
  auto short_data = depth_image(f);
  short_data.data().resize(short_data.data().size() - 1);
  expect_refused(color_image(f), short_data, "depth image: 614399 bytes of data");
  auto short_step = color_image(f);
  short_step.step(100);
  expect_refused(short_step, depth_image(f), "colour image: step 100 is shorter than a row");
}

// --- pairing ----------------------------------------------------------------------------------

TEST(FramePairer, AFrameLeavesOnceItsImagesAreInWhicheverCameFirst) {
  FramePairer p(5, 10s);
  const auto t0 = FramePairer::Clock::now();
  p.add_color(color_msg(1));
  p.add_skeleton(skeleton_msg(1), t0);
  EXPECT_TRUE(p.take(t0).empty()) << "depth still to come";
  p.add_depth(depth_msg(1));
  p.add_skeleton(skeleton_msg(2), t0);
  p.add_depth(depth_msg(2));
  p.add_color(color_msg(2));
  const auto out = p.take(t0);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0].frame, 1);
  EXPECT_EQ(out[1].frame, 2);
  for (const auto& f : out) {
    EXPECT_TRUE(f.missing.empty());
    ASSERT_TRUE(f.color && f.depth && f.skeleton);
    EXPECT_EQ(stamp_ns(f.color->header()), stamp_ns(f.header));
    EXPECT_EQ(f.video_id, "v1");
  }
  EXPECT_EQ(p.waiting(), 0u);
}

TEST(FramePairer, AFrameWithoutItsImagesGoesOnAfterLaterFramesOrTheWait) {
  FramePairer p(2, 1s);
  const auto t0 = FramePairer::Clock::now();
  p.add_skeleton(skeleton_msg(1), t0);
  p.add_depth(depth_msg(1));   // depth without colour (yet)
  p.add_skeleton(skeleton_msg(2), t0);
  EXPECT_TRUE(p.take(t0).empty()) << "frame 1 within its wait";
  p.add_skeleton(skeleton_msg(3), t0);   // two later skeletons: frame 1 goes on without colour
  auto out = p.take(t0);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].frame, 1);
  EXPECT_EQ(out[0].missing, "colour");
  EXPECT_FALSE(out[0].color);
  p.add_color(color_msg(2));
  p.add_depth(depth_msg(2));
  out = p.take(t0);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].frame, 2);
  EXPECT_TRUE(out[0].missing.empty());
  EXPECT_TRUE(p.take(t0 + 999ms).empty()) << "frame 3 within its wait";
  out = p.take(t0 + 1001ms);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].missing, "colour and depth");
}

// A source running ahead (rate 0) sends many skeletons before a busy reader gets to the images:
// a frame then waits for its images however many skeletons come, but not for one that an image of
// a later frame on the same topic shows to be lost.
TEST(FramePairer, AnImageOfALaterFrameShowsTheEarlierOneLost) {
  FramePairer p(100, 10s);
  const auto t0 = FramePairer::Clock::now();
  for (int f = 1; f <= 3; ++f) p.add_skeleton(skeleton_msg(f), t0);
  p.add_depth(depth_msg(1));
  auto other = color_msg(2);
  other.header().frame_id("another_camera");
  p.add_color(other);
  EXPECT_TRUE(p.take(t0).empty()) << "another camera's colour says nothing of this one's";
  p.add_color(color_msg(2));   // frame 1's colour is lost
  auto out = p.take(t0);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].frame, 1);
  EXPECT_EQ(out[0].missing, "colour");
  p.add_depth(depth_msg(3));   // frame 2's depth is lost; frame 3 still lacks colour
  out = p.take(t0);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].frame, 2);
  EXPECT_EQ(out[0].missing, "depth");
  p.add_color(color_msg(3));
  out = p.take(t0);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_TRUE(out[0].missing.empty());
}

TEST(FramePairer, ImagesWhoseSkeletonNeverComesAreCountedNotKept) {
  FramePairer p(5, 1s, 3);
  for (int f = 1; f <= 5; ++f) p.add_color(color_msg(f));   // no skeletons: the oldest two overflow
  EXPECT_EQ(p.images_without_skeleton(), 2u);
  p.add_skeleton(skeleton_msg(5));   // images older than the oldest waiting skeleton are orphans
  EXPECT_EQ(p.images_without_skeleton(), 4u);
  ASSERT_EQ(p.waiting(), 1u);
  p.add_depth(depth_msg(5));
  const auto out = p.take();
  ASSERT_EQ(out.size(), 1u);
  EXPECT_TRUE(out[0].missing.empty());
}

TEST(FramePairer, ImagesMeetOnStampAndFrameId) {
  FramePairer p(5, 10s);
  const auto t0 = FramePairer::Clock::now();
  p.add_skeleton(skeleton_msg(1), t0);
  auto other = color_msg(1);
  other.header().frame_id("another_camera");
  p.add_color(other);
  p.add_depth(depth_msg(1));
  EXPECT_TRUE(p.take(t0).empty());
  p.add_color(color_msg(1));
  EXPECT_EQ(p.take(t0).size(), 1u);
}

TEST(FramePairer, TakeVideoReleasesOnlyThatVideo) {
  FramePairer p(5, 10s);
  p.add_skeleton(skeleton_msg(1, "a"));
  p.add_skeleton(skeleton_msg(2, "b"));
  const auto a = p.take_video("a");
  ASSERT_EQ(a.size(), 1u);
  EXPECT_EQ(a[0].video_id, "a");
  EXPECT_EQ(p.waiting(), 1u);
  EXPECT_EQ(p.take_all().size(), 1u);
  EXPECT_EQ(p.waiting(), 0u);
}

// --- slots ------------------------------------------------------------------------------------

TEST(TrackSlots, TheFirstFramesTracksAreTheSlotsForTheWholeVideo) {
  TrackSlots slots;
  EXPECT_FALSE(slots.started());
  auto out = slots.assign(frame_objects(1, {object(7, 100), object(3, 300)}));
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0].track_id, 3);   // track-id order
  EXPECT_EQ(out[1].track_id, 7);
  // Frame 2: track 3 missing (carried over, occluded), a new track 9 gets no slot.
  out = slots.assign(frame_objects(2, {object(9, 500), object(7, 110)}));
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0].track_id, 3);
  EXPECT_EQ(out[0].lost, perception::LostReason::Occluded);
  EXPECT_EQ(out[0].detection.centroid.x(), 300) << "the last known centroid";
  EXPECT_EQ(out[0].detection.frame, 2);
  EXPECT_EQ(out[1].detection.centroid.x(), 110);
  EXPECT_EQ(out[1].lost, perception::LostReason::None);
  EXPECT_EQ(slots.unslotted(), std::set<int>{9});
  // A frame without images: every slot carried over, occluded.
  out = slots.carry_over(3);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_NE(out[1].lost, perception::LostReason::None);
  EXPECT_EQ(out[1].detection.centroid.x(), 110);
  EXPECT_EQ(out[1].detection.frame, 3);
}

TEST(TrackSlots, StartedFromALaterFrameEarlierFramesCarryItsBoxes) {
  TrackSlots slots;
  slots.start(frame_objects(5, {object(2, 200)}));
  ASSERT_TRUE(slots.started());
  const auto before = slots.assign(frame_objects(1, {}));   // the perceiver saw nothing yet
  ASSERT_EQ(before.size(), 1u);
  EXPECT_EQ(before[0].lost, perception::LostReason::Occluded);
  EXPECT_EQ(before[0].detection.centroid.x(), 200);
  EXPECT_EQ(before[0].detection.frame, 1);
  const auto at = slots.assign(frame_objects(5, {object(2, 210)}));
  EXPECT_EQ(at[0].lost, perception::LostReason::None);
  EXPECT_EQ(at[0].detection.centroid.x(), 210);
}

// --- output messages --------------------------------------------------------------------------

TEST(PerceptionOutput, TrackArrayIsWhatFeaturesReads) {
  const auto h = header_at(5 * 33333333LL);
  const auto m = to_track_array({object(7, 100), object(3, 300, perception::LostReason::LeftView)}, "v1", 5, h);
  EXPECT_EQ(m.video_id(), "v1");
  EXPECT_EQ(m.frame(), 5u);
  EXPECT_EQ(stamp_ns(m.header()), stamp_ns(h));
  EXPECT_EQ(m.header().frame_id(), h.frame_id());
  ASSERT_EQ(m.tracks().size(), 2u);
  EXPECT_EQ(m.tracks()[0].track_id(), 1u) << "slots, not the perceiver's ids";
  EXPECT_EQ(m.tracks()[1].track_id(), 2u);
  EXPECT_EQ(m.tracks()[0].x1(), 100);
  EXPECT_EQ(m.tracks()[0].y1(), 10);
  EXPECT_EQ(m.tracks()[0].x2(), 121);
  EXPECT_EQ(m.tracks()[0].centroid().x(), 100);
  EXPECT_EQ(m.tracks()[0].centroid().y(), 2000);
  EXPECT_EQ(m.tracks()[0].num_points(), 150u);
  EXPECT_FALSE(m.tracks()[0].occluded());
  EXPECT_TRUE(m.tracks()[1].occluded());
  EXPECT_EQ(m.tracks()[0].object_type(), "cup");
  // What Features decodes from it (recording_messages.hpp) is the same object.
  const auto back = from_message(m);
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back[1].slot, 2);
  EXPECT_EQ(back[1].centroid.centroid.x(), 300);
  EXPECT_EQ(back[0].box.box[2], 121);
}

TEST(PerceptionOutput, DetectionsAreTheSeenObjectsInTheOpticalFrame) {
  const auto h = header_at(33333333LL);
  const auto frame = frame_objects(1, {object(4, 100), object(6, 300, perception::LostReason::Occluded)});
  // Identity global transform: world = camera (X right, Y forward, Z up, mm).
  auto m = to_detection_array(frame, Eigen::Matrix4d::Identity(), h);
  EXPECT_EQ(stamp_ns(m.header()), stamp_ns(h));
  EXPECT_EQ(m.header().frame_id(), "camera_color_optical_frame");
  ASSERT_EQ(m.detections().size(), 1u) << "the occluded object has no box this frame";
  const auto& d = m.detections()[0];
  EXPECT_EQ(d.id(), "4");
  EXPECT_EQ(stamp_ns(d.header()), stamp_ns(h));
  ASSERT_EQ(d.results().size(), 1u);
  EXPECT_EQ(d.results()[0].hypothesis().class_id(), "cup");
  EXPECT_DOUBLE_EQ(d.results()[0].hypothesis().score(), 0.75);
  // Centroid (100, 2000, 300) mm camera -> optical (x right, y down, z forward) m.
  const auto& p = d.results()[0].pose().pose().position();
  EXPECT_NEAR(p.x(), 0.1, 1e-12);
  EXPECT_NEAR(p.y(), -0.3, 1e-12);
  EXPECT_NEAR(p.z(), 2.0, 1e-12);
  // Box centre (100, 2000, 325), size (0.1, 0.1, 0.15) along the world axes; the orientation
  // takes the world axes into the optical frame: world Z (up) is optical -y.
  EXPECT_NEAR(d.bbox().center().position().y(), -0.325, 1e-12);
  EXPECT_NEAR(d.bbox().size().x(), 0.1, 1e-12);
  EXPECT_NEAR(d.bbox().size().z(), 0.15, 1e-12);
  const auto& o = d.bbox().center().orientation();
  const Eigen::Quaterniond q(o.w(), o.x(), o.y(), o.z());
  EXPECT_NEAR(q.norm(), 1.0, 1e-12);
  EXPECT_TRUE((q * Eigen::Vector3d::UnitZ()).isApprox(-Eigen::Vector3d::UnitY(), 1e-12));
  EXPECT_TRUE((q * Eigen::Vector3d::UnitY()).isApprox(Eigen::Vector3d::UnitZ(), 1e-12));

  // A camera 1 m above the world origin: world z = camera Z + 1000.
  Eigen::Matrix4d camera_to_world = Eigen::Matrix4d::Identity();
  camera_to_world(2, 3) = 1000;
  m = to_detection_array(frame, camera_to_world.inverse(), h);
  EXPECT_NEAR(m.detections()[0].results()[0].pose().pose().position().y(), 0.7, 1e-12);
}
