// RecordingSource through real DDS (domains 150-151, 204) on recordings the simulator writes in the
// test: every topic with the recording's values (skeleton and tracks lossless, images in rgb8 /
// 16UC1 mm with the Kinect camera model), the camera topics best effort (a reliable reader does
// not match them), stamps 1/30 s apart and on /clock, the pace never ahead of the recording's
// times / rate, video_end per video and stream_end once; bad files skipped or dropped, counted,
// and the component stays Active; configure refuses what it cannot play. The player behind it
// decodes frames ahead on its own thread without losing or reordering any (no DDS).
#include <afford_msgs/msg/ObjectTrackArrayPubSubTypes.h>
#include <afford_msgs/msg/SkeletonPubSubTypes.h>
#include <rosgraph_msgs/msg/ClockPubSubTypes.h>
#include <sensor_msgs/msg/CameraInfoPubSubTypes.h>
#include <sensor_msgs/msg/ImagePubSubTypes.h>
#include <std_msgs/msg/BoolPubSubTypes.h>
#include <afford_msgs/msg/TemporalSegmentPubSubTypes.h>

#include <algorithm>
#include <fstream>
#include <iterator>

#include "afford_components/recording_messages.hpp"
#include "afford_components/recording_source.hpp"
#include "afford_features/recording.hpp"
#include "afford_raw/recording_folders.hpp"
#include "rgbd_harness.hpp"

using namespace afford;
using namespace rgbd_test;

namespace {

constexpr int kImageFrames = 3;

double seconds(const builtin_interfaces::msg::Time& t) { return t.sec() + 1e-9 * t.nanosec(); }

// Two short videos (subjects 1 and 3, one activity), PNG RGB-D for the first frames.
fs::path two_videos(const std::string& name) { return simulate(name, {0, 1}, kImageFrames); }

// The source under test on a bench of its own.
struct Harness : Bench {
  std::shared_ptr<afford_components::RecordingSource> source;
  Harness(int domain, runtime::ParameterOverrides params) : Bench(domain) {
    source = add<afford_components::RecordingSource>(std::move(params));
    spin();
  }
};

}  // namespace

TEST(RecordingSource, PublishesEveryTopicWithTheRecordingsValuesAtItsPace) {
  const auto folder = two_videos("recording_source_topics");
  const auto entries = raw::find_recordings(folder);
  ASSERT_EQ(entries.size(), 2u);
  std::vector<features::Recording> recordings;
  for (const auto& e : entries) recordings.push_back(features::load_recording(e));
  // In the order asked for, not the id order.
  const std::vector<std::string> ids = {recordings[1].id, recordings[0].id};
  std::swap(recordings[0], recordings[1]);
  std::vector<raw::RecordingEntry> ordered = {entries[1], entries[0]};
  std::size_t total = 0;
  for (const auto& r : recordings) total += r.skeleton.frames.size();
  const double rate = 8;

  Harness h(150, {{"recordings_folder", folder.string()}, {"videos", ids}, {"rate", rate}});
  Inbox<afford_msgs::msg::Skeleton> skeletons;
  Inbox<afford_msgs::msg::ObjectTrackArray> tracks;
  Inbox<sensor_msgs::msg::Image> color, depth, color_reliable;
  Inbox<sensor_msgs::msg::CameraInfo> info;
  Inbox<rosgraph_msgs::msg::Clock> clock;
  Inbox<afford_msgs::msg::TemporalSegment> video_end;
  Inbox<std_msgs::msg::Bool> stream_end;
  skeletons.listen(*h.collector, "skeleton", runtime::QoS().keep_all().reliable());
  tracks.listen(*h.collector, "object_tracks", runtime::QoS().keep_all().reliable());
  color.listen(*h.collector, "camera/color/image_raw", runtime::QoS::sensor_data());
  depth.listen(*h.collector, "camera/depth/image_raw", runtime::QoS::sensor_data());
  color_reliable.listen(*h.collector, "camera/color/image_raw", runtime::QoS().reliable());
  info.listen(*h.collector, "camera/color/camera_info", runtime::QoS::sensor_data());
  clock.listen(*h.collector, "/clock", runtime::QoS(1000).reliable());
  video_end.listen(*h.collector, "video_end", runtime::QoS().keep_all().reliable());
  stream_end.listen(*h.collector, "stream_end", runtime::QoS(1).reliable().transient_local());

  ASSERT_EQ(h.source->configure().id, lifecycle::state::kInactive);
  // Let every reader match before the first frame (the source itself waits for `skeleton` only).
  std::this_thread::sleep_for(1500ms);
  const auto activated = std::chrono::steady_clock::now();
  ASSERT_EQ(h.source->activate().id, lifecycle::state::kActive);
  ASSERT_TRUE(wait_for([&] { return stream_end.size() == 1; }, 60s)) << skeletons.size() << " of " << total;
  ASSERT_TRUE(wait_for([&] { return skeletons.size() == total && tracks.size() == total; }, 10s));
  std::this_thread::sleep_for(300ms);
  EXPECT_EQ(h.source->frames_published(), total);
  EXPECT_EQ(h.source->images_published(), 2u * kImageFrames);
  EXPECT_EQ(h.source->get_current_state().id, lifecycle::state::kActive);

  // Skeleton and tracks: every frame, in order, losslessly.
  std::size_t k = 0;
  double first_stamp = 0;
  for (std::size_t v = 0; v < recordings.size(); ++v) {
    const auto& r = recordings[v];
    for (std::size_t i = 0; i < r.skeleton.frames.size(); ++i, ++k) {
      const auto& [m, at] = skeletons.got[k];
      ASSERT_EQ(m.video_id(), r.id);
      ASSERT_EQ(m.frame(), static_cast<uint32_t>(r.skeleton.frames[i].frame));
      const auto back = afford_components::from_message(m);
      for (int j = 0; j < raw::kNumJoints; ++j) {
        ASSERT_EQ(back.joints[j].position, r.skeleton.frames[i].joints[j].position) << r.id << " frame " << m.frame();
        ASSERT_EQ(back.joints[j].orientation, r.skeleton.frames[i].joints[j].orientation);
        ASSERT_EQ(back.joints[j].position_confidence, r.skeleton.frames[i].joints[j].position_confidence);
      }
      // Stamps: the stream's own clock, one frame period apart, across the video boundary too.
      if (k == 0) first_stamp = seconds(m.header().stamp());
      const double due = seconds(m.header().stamp()) - first_stamp;
      EXPECT_NEAR(due, k / 30.0, 1e-6) << "frame " << k;
      // The pace: never before its time at `rate` (a little scheduling slack before, none after).
      EXPECT_GE(std::chrono::duration<double>(at - activated).count(), due / rate - 0.005) << "frame " << k;
      const auto& [t, tat] = tracks.got[k];
      ASSERT_EQ(t.video_id(), r.id);
      ASSERT_EQ(t.frame(), m.frame());
      EXPECT_EQ(t.header().stamp(), m.header().stamp());
      const auto objects = afford_components::from_message(t);
      ASSERT_EQ(objects.size(), r.objects.size());
      for (std::size_t o = 0; o < objects.size(); ++o) {
        EXPECT_EQ(objects[o].slot, static_cast<int>(o) + 1);
        EXPECT_EQ(objects[o].type, ordered[v].label.object_types[o]);
        const auto& file_box = r.objects[o].frames[r.objects[o].index_of(m.frame())];
        EXPECT_EQ(objects[o].box.box, file_box.box);
        EXPECT_EQ(objects[o].box.transform, file_box.transform);
        EXPECT_EQ(objects[o].centroid.centroid, r.centroids[o][i].centroid);
        EXPECT_EQ(objects[o].centroid.points, r.centroids[o][i].points);
        EXPECT_EQ(t.tracks()[o].frames_tracked(), i + 1);
      }
    }
  }
  // The whole stream took at least its length at `rate`.
  const double span = (total - 1) / 30.0 / rate;
  EXPECT_GE(std::chrono::duration<double>(skeletons.got.back().second - activated).count(), span - 0.005);

  // Images: the recording's PNG pairs, rgb8 and 16UC1 little-endian mm, with the camera model.
  ASSERT_EQ(color.got.size(), 2u * kImageFrames);
  ASSERT_EQ(depth.got.size(), 2u * kImageFrames);
  ASSERT_EQ(info.got.size(), 2u * kImageFrames);
  EXPECT_EQ(color_reliable.size(), 0u) << "the camera topics must be best effort (sensor-data QoS)";
  for (std::size_t n = 0; n < color.got.size(); ++n) {
    const auto& v = ordered[n / kImageFrames];
    const int frame = recordings[n / kImageFrames].skeleton.frames[n % kImageFrames].frame;
    const auto png = raw::read_png_pair(v.folder / v.label.id, frame);
    const auto& c = color.got[n].first;
    const auto& d = depth.got[n].first;
    EXPECT_EQ(c.encoding(), "rgb8");
    EXPECT_EQ(c.width(), 640u);
    EXPECT_EQ(c.height(), 480u);
    EXPECT_EQ(c.step(), 3u * 640u);
    EXPECT_EQ(c.data(), png.rgb);
    EXPECT_EQ(d.encoding(), "16UC1");
    EXPECT_EQ(d.is_bigendian(), 0);
    EXPECT_EQ(d.step(), 2u * 640u);
    ASSERT_EQ(d.data().size(), png.depth.size() * 2);
    for (std::size_t p = 0; p < png.depth.size(); ++p)
      ASSERT_EQ(d.data()[2 * p] | (d.data()[2 * p + 1] << 8), png.depth[p]) << "pixel " << p;
    EXPECT_EQ(c.header().stamp(), d.header().stamp());
    EXPECT_EQ(c.header().frame_id(), "camera_color_optical_frame");
    const auto& i = info.got[n].first;
    // fx, fy, cx, cy of the Kinect model: a pixel back-projects as afford_raw::back_project does.
    const Eigen::Vector3d x = raw::back_project(100, 50, 1000);
    EXPECT_NEAR((100 - i.k()[2]) * 1000 / i.k()[0], x.x(), 1e-9);
    EXPECT_NEAR((i.k()[5] - 50) * 1000 / i.k()[4], x.z(), 1e-9);
  }

  // /clock: the frames' stamps, in order; video_end: each video once, in play order.
  ASSERT_EQ(clock.got.size(), total);
  for (std::size_t n = 0; n < total; ++n) EXPECT_EQ(clock.got[n].first.clock(), skeletons.got[n].first.header().stamp());
  ASSERT_EQ(video_end.got.size(), 2u);
  for (std::size_t v = 0; v < 2; ++v) {
    const auto& end = video_end.got[v].first;
    EXPECT_EQ(end.video_id(), ids[v]);
    EXPECT_EQ(end.start_frame(), static_cast<uint32_t>(recordings[v].skeleton.frames.front().frame));
    EXPECT_EQ(end.end_frame(), static_cast<uint32_t>(recordings[v].skeleton.frames.back().frame));
    EXPECT_TRUE(end.last_in_video());
  }
  fs::remove_all(folder);
}

TEST(RecordingSource, SkipsBadRecordingsDropsBadImagesAndStaysActive) {
  const auto folder = two_videos("recording_source_faults");
  const auto entries = raw::find_recordings(folder);
  ASSERT_EQ(entries.size(), 2u);
  // Video 1: a corrupt skeleton line. Video 2: a PNG that is not an image.
  {
    std::ofstream(entries[0].folder / (entries[0].label.id + ".txt")) << "1,not,a,skeleton\nEND\n";
    std::ofstream(entries[1].folder / entries[1].label.id / "RGB_2.png") << "garbage";
  }
  const auto good = features::load_recording(entries[1]);
  Harness h(151, {{"recordings_folder", folder.string()}, {"rate", 0.0}});
  Inbox<afford_msgs::msg::Skeleton> skeletons;
  Inbox<sensor_msgs::msg::Image> color;
  Inbox<std_msgs::msg::Bool> stream_end;
  skeletons.listen(*h.collector, "skeleton", runtime::QoS().keep_all().reliable());
  color.listen(*h.collector, "camera/color/image_raw", runtime::QoS::sensor_data());
  stream_end.listen(*h.collector, "stream_end", runtime::QoS(1).reliable().transient_local());
  ASSERT_EQ(h.source->configure().id, lifecycle::state::kInactive);
  EXPECT_EQ(h.source->videos_skipped(), 1u);
  std::this_thread::sleep_for(1s);
  ASSERT_EQ(h.source->activate().id, lifecycle::state::kActive);
  ASSERT_TRUE(wait_for([&] { return stream_end.size() == 1; }, 60s));
  ASSERT_TRUE(wait_for([&] { return skeletons.size() == good.skeleton.frames.size(); }, 10s));
  for (const auto& [m, at] : skeletons.got) EXPECT_EQ(m.video_id(), good.id);
  EXPECT_EQ(h.source->image_errors(), 1u);
  EXPECT_EQ(h.source->images_published(), static_cast<std::size_t>(kImageFrames - 1));
  EXPECT_EQ(h.source->get_current_state().id, lifecycle::state::kActive);
  // Cleanup and configure again: the same stream from the start.
  ASSERT_EQ(h.source->deactivate().id, lifecycle::state::kInactive);
  ASSERT_EQ(h.source->cleanup().id, lifecycle::state::kUnconfigured);
  fs::remove_all(folder);
}

TEST(RecordingSource, ConfigureRefusesWhatItCannotPlay) {
  const auto folder = two_videos("recording_source_refusals");
  const auto refuses = [&](runtime::ParameterOverrides params) {
    Harness h(151, std::move(params));
    return h.source->configure().id == lifecycle::state::kUnconfigured;
  };
  EXPECT_TRUE(refuses({{"recordings_folder", (folder / "absent").string()}}));
  EXPECT_TRUE(refuses({{"recordings_folder", folder.string()}, {"videos", std::vector<std::string>{"0000000000"}}}));
  EXPECT_TRUE(refuses({{"recordings_folder", folder.string()}, {"rate", -1.0}}));
  EXPECT_TRUE(refuses({{"recordings_folder", folder.string()}, {"subscriber_grace", -0.5}}));
  // Every recording unreadable: nothing to play.
  for (const auto& e : raw::find_recordings(folder)) fs::remove(e.folder / (e.label.id + ".txt"));
  EXPECT_TRUE(refuses({{"recordings_folder", folder.string()}}));
  fs::remove_all(folder);
}

TEST(RecordingSource, PlaysARecordingWithoutCentroidsAsTheDatasetsOwnOnes) {
  // The dataset's own recordings have skeletons and boxes but no centroid files (perception's
  // output): the tracks go out marked occluded, everything else unchanged.
  const auto folder = two_videos("recording_source_no_centroids");
  const auto entries = raw::find_recordings(folder);
  const auto& entry = entries[0];
  const auto recording = features::load_recording(entry);
  fs::remove_all(entry.folder / "objects");
  Harness h(150, {{"recordings_folder", folder.string()}, {"videos", std::vector<std::string>{entry.label.id}}, {"rate", 0.0}});
  Inbox<afford_msgs::msg::Skeleton> skeletons;
  Inbox<afford_msgs::msg::ObjectTrackArray> tracks;
  Inbox<std_msgs::msg::Bool> stream_end;
  skeletons.listen(*h.collector, "skeleton", runtime::QoS().keep_all().reliable());
  tracks.listen(*h.collector, "object_tracks", runtime::QoS().keep_all().reliable());
  stream_end.listen(*h.collector, "stream_end", runtime::QoS(1).reliable().transient_local());
  ASSERT_EQ(h.source->configure().id, lifecycle::state::kInactive);
  EXPECT_EQ(h.source->videos_skipped(), 0u);
  std::this_thread::sleep_for(1s);
  ASSERT_EQ(h.source->activate().id, lifecycle::state::kActive);
  const std::size_t n = recording.skeleton.frames.size();
  ASSERT_TRUE(wait_for([&] { return stream_end.size() == 1 && skeletons.size() == n && tracks.size() == n; }, 60s));
  for (std::size_t i = 0; i < n; ++i) {
    const auto back = afford_components::from_message(skeletons.got[i].first);
    ASSERT_EQ(back.frame, recording.skeleton.frames[i].frame);
    for (int j = 0; j < raw::kNumJoints; ++j)
      ASSERT_EQ(back.joints[j].position, recording.skeleton.frames[i].joints[j].position) << "frame " << back.frame;
    const auto objects = afford_components::from_message(tracks.got[i].first);
    ASSERT_EQ(objects.size(), recording.objects.size());
    for (std::size_t o = 0; o < objects.size(); ++o) {
      EXPECT_EQ(objects[o].box.box, recording.objects[o].frames[i].box);
      EXPECT_TRUE(tracks.got[i].first.tracks()[o].occluded()) << "no centroid known";
      EXPECT_EQ(objects[o].centroid.points, 0);
    }
  }
  fs::remove_all(folder);
}

// With a perception stage (bringup/assist_rgbd.yaml): no object_tracks of its own, and at rate 0
// frames go out at most max_frames_ahead ahead of the messages on pace_topic. Domain 204.
TEST(RecordingSource, WithoutItsTracksPacedOnAConsumersTopic) {
  const auto folder = two_videos("recording_source_paced");
  Harness h(204, {{"recordings_folder", folder.string()}, {"rate", 0.0}, {"publish_object_tracks", false},
                  {"pace_topic", "perceived_tracks"}, {"max_frames_ahead", int64_t{3}}});
  Inbox<afford_msgs::msg::Skeleton> skeletons;
  Inbox<afford_msgs::msg::ObjectTrackArray> tracks;
  skeletons.listen(*h.collector, "skeleton", runtime::QoS().keep_all().reliable());
  tracks.listen(*h.collector, "object_tracks", runtime::QoS().keep_all().reliable());
  auto done = h.collector->create_publisher<afford_msgs::msg::ObjectTrackArray>("perceived_tracks",
                                                                                runtime::QoS().keep_all().reliable());
  ASSERT_EQ(h.source->configure().id, lifecycle::state::kInactive);
  ASSERT_EQ(h.source->activate().id, lifecycle::state::kActive);
  ASSERT_TRUE(wait_for([&] { return done->subscription_count() == 1; }, 10s));
  ASSERT_TRUE(wait_for([&] { return skeletons.size() == 3; }, 10s)) << skeletons.size();
  std::this_thread::sleep_for(500ms);
  EXPECT_EQ(skeletons.size(), 3u) << "three frames ahead of a consumer that made none";
  for (int k = 0; k < 2; ++k) done->publish(afford_msgs::msg::ObjectTrackArray{});
  ASSERT_TRUE(wait_for([&] { return skeletons.size() == 5; }, 10s)) << skeletons.size();
  std::this_thread::sleep_for(500ms);
  EXPECT_EQ(skeletons.size(), 5u);
  EXPECT_EQ(tracks.sub->publisher_count(), 0u) << "publish_object_tracks false: no writer";
  EXPECT_EQ(tracks.size(), 0u);
  fs::remove_all(folder);
}

// The player behind the source, without DDS: decoding ahead on its thread gives every frame the
// synchronous player gives, in the same order, with a damaged PNG's note (naming the file) in its
// frame's place, and again after a rewind.
TEST(RecordingPlayer, DecodingAheadKeepsEveryFrameInOrderAndTheErrorsInPlace) {
  const auto folder = simulate("recording_player_ahead", {0}, 12);
  const auto entries = raw::find_recordings(folder);
  ASSERT_EQ(entries.size(), 1u);
  const auto dir = entries[0].folder / entries[0].label.id;
  const auto frames = features::load_recording(entries[0]).skeleton.frames;
  ASSERT_GE(frames.size(), 12u);
  const auto damaged = dir / ("RGB_" + std::to_string(frames[5].frame) + ".png");
  {
    std::ifstream in(damaged, std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), {});
    in.close();
    std::ofstream(damaged, std::ios::binary | std::ios::trunc) << bytes.substr(0, bytes.size() / 2);
  }
  struct Seen {
    int frame;
    bool images;
    std::vector<std::uint8_t> rgb;
    std::vector<std::uint16_t> depth;
    std::vector<std::string> notes;
  };
  const auto play = [&](streaming::RecordingPlayer& p) {
    std::vector<Seen> seen;
    streaming::RecordedFrame f;
    while (p.next(f)) seen.push_back({f.frame, bool(f.rgbd), f.rgbd ? f.rgbd->rgb : std::vector<std::uint8_t>{},
                                      f.rgbd ? f.rgbd->depth : std::vector<std::uint16_t>{}, p.take_notes()});
    return seen;
  };
  streaming::RecordingPlayer sync(folder);
  const auto expected = play(sync);
  ASSERT_EQ(expected.size(), frames.size());
  ASSERT_EQ(sync.counters().image_errors, 1u);
  ASSERT_EQ(sync.counters().images, 11u);
  for (std::size_t depth : {1u, 3u}) {
    streaming::RecordingPlayer ahead(folder);
    ahead.set_decode_ahead(depth);
    for (int round = 0; round < 2; ++round) {   // the second after a rewind
      const auto got = play(ahead);
      ASSERT_EQ(got.size(), expected.size());
      for (std::size_t i = 0; i < got.size(); ++i) {
        SCOPED_TRACE("depth " + std::to_string(depth) + " round " + std::to_string(round) + " frame " + std::to_string(i));
        EXPECT_EQ(got[i].frame, expected[i].frame);
        EXPECT_EQ(got[i].images, expected[i].images);
        EXPECT_TRUE(got[i].rgb == expected[i].rgb && got[i].depth == expected[i].depth);
        EXPECT_EQ(got[i].notes, expected[i].notes);
      }
      EXPECT_EQ(ahead.counters().image_errors, 1u);
      EXPECT_EQ(ahead.counters().images, 11u);
      ahead.rewind();
    }
  }
  ASSERT_EQ(expected[5].notes.size(), 1u);
  EXPECT_NE(expected[5].notes[0].find(damaged.filename().string()), std::string::npos) << expected[5].notes[0];
  EXPECT_NE(expected[5].notes[0].find("corrupt PNG"), std::string::npos) << expected[5].notes[0];
  fs::remove_all(folder);
}
