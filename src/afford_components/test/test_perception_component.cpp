// The Perception component through real DDS (domains 200-201) on RGB-D the simulator renders in
// the test: object tracks for every skeleton frame, in frame order, with the video's object slots
// fixed and the image's header, vision_msgs/Detection3DArray for the frames seen; bad input (an
// image of the wrong encoding or size, a depth without colour, NaN joints, a skeleton out of
// order, a bad camera_info, a video that never ends) dropped or handled, counted, and the
// component stays Active; configure refuses what it cannot run.
#include <afford_msgs/msg/LabelUpdatePubSubTypes.h>
#include <afford_msgs/msg/ObjectTrackArrayPubSubTypes.h>
#include <afford_msgs/msg/SegmentFeaturesPubSubTypes.h>
#include <afford_msgs/msg/SkeletonPubSubTypes.h>
#include <afford_msgs/msg/TemporalSegmentPubSubTypes.h>
#include <sensor_msgs/msg/CameraInfoPubSubTypes.h>
#include <sensor_msgs/msg/ImagePubSubTypes.h>
#include <vision_msgs/msg/Detection3DArrayPubSubTypes.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <random>

#include "afford_components/features.hpp"
#include "afford_components/labeling.hpp"
#include "afford_components/perception.hpp"
#include "afford_components/recording_messages.hpp"
#include "afford_components/recording_source.hpp"
#include "afford_components/segmentation.hpp"
#include "afford_dataset/mat_file.hpp"
#include "afford_features/pipeline.hpp"
#include "afford_learning/model/model_file.hpp"
#include "afford_mrf/feature_map.hpp"
#include "afford_raw/object_track.hpp"
#include "afford_raw/recording_folders.hpp"
#include "afford_segmentation/segment_recordings.hpp"
#include "afford_streaming/recording_player.hpp"
#include "rgbd_harness.hpp"

using namespace afford;
using namespace rgbd_test;
using afford_components::Perception;

namespace {

constexpr int kFrames = 12;

struct Frames {
  std::vector<raw::SkeletonFrame> skeletons;
  std::vector<raw::RgbdFrame> images;
};

// The first kFrames frames of one simulated video, with their rendered RGB-D.
Frames simulated_frames(const fs::path& folder) {
  streaming::RecordingPlayer player(folder);
  Frames out;
  streaming::RecordedFrame f;
  while (static_cast<int>(out.images.size()) < kFrames && player.next(f)) {
    if (!f.rgbd) break;
    out.skeletons.push_back(*f.skeleton);
    out.images.push_back(*f.rgbd);
  }
  return out;
}

std_msgs::msg::Header header_of(int frame) {
  builtin_interfaces::msg::Time t;
  t.sec(1000 + frame / 30);
  t.nanosec(static_cast<uint32_t>((frame % 30) * 33333333));
  return afford_components::make_header(t, "camera_color_optical_frame");
}

// A collector that plays frames into the component by hand and keeps what comes out.
struct Harness : Bench {
  std::shared_ptr<Perception> perception;
  Inbox<afford_msgs::msg::ObjectTrackArray> tracks;
  Inbox<vision_msgs::msg::Detection3DArray> detections;
  std::shared_ptr<runtime::Publisher<afford_msgs::msg::Skeleton>> skeletons;
  std::shared_ptr<runtime::Publisher<sensor_msgs::msg::Image>> colors, depths;
  std::shared_ptr<runtime::Publisher<sensor_msgs::msg::CameraInfo>> infos;
  std::shared_ptr<runtime::Publisher<afford_msgs::msg::TemporalSegment>> ends;

  Harness(int domain, runtime::ParameterOverrides params) : Bench(domain) {
    perception = add<Perception>(std::move(params));
    tracks.listen(*collector, "object_tracks", runtime::QoS().keep_all().reliable());
    detections.listen(*collector, "detections_3d", runtime::QoS(100).reliable());
    skeletons = collector->create_publisher<afford_msgs::msg::Skeleton>("skeleton", runtime::QoS().keep_all().reliable());
    colors = collector->create_publisher<sensor_msgs::msg::Image>("camera/color/image_raw", runtime::QoS::sensor_data());
    depths = collector->create_publisher<sensor_msgs::msg::Image>("camera/depth/image_raw", runtime::QoS::sensor_data());
    infos = collector->create_publisher<sensor_msgs::msg::CameraInfo>("camera/color/camera_info", runtime::QoS::sensor_data());
    ends = collector->create_publisher<afford_msgs::msg::TemporalSegment>("video_end", runtime::QoS().keep_all().reliable());
    spin();
  }
  bool start() {
    if (perception->configure().id != lifecycle::state::kInactive) return false;
    if (perception->activate().id != lifecycle::state::kActive) return false;
    return wait_for([&] {
      return skeletons->subscription_count() == 1 && colors->subscription_count() == 1 &&
             depths->subscription_count() == 1 && infos->subscription_count() == 1 && ends->subscription_count() == 1 &&
             tracks.sub->publisher_count() == 1 && detections.sub->publisher_count() == 1;
    }, 10s);
  }
  void end_video(const std::string& id, int last) {
    afford_msgs::msg::TemporalSegment m;
    m.video_id(id);
    m.segmentation("recording");
    m.index(1);
    m.start_frame(1);
    m.end_frame(static_cast<uint32_t>(last));
    m.last_in_video(true);
    ends->publish(m);
  }
};

}  // namespace

TEST(Perception, TracksEveryFrameAndSurvivesBadInput) {
  const auto folder = simulate("perception_component", {0}, kFrames);
  const auto frames = simulated_frames(folder);
  ASSERT_EQ(static_cast<int>(frames.images.size()), kFrames);
  Harness h(200, {{"video_timeout", 2.0}, {"image_wait", 0.3}, {"max_delay_frames", int64_t{4}},
                  {"detection_interval", int64_t{3}}});
  ASSERT_TRUE(h.start());

  raw::RgbdFrame small;
  small.resize(320, 240);
  const auto play = [&](const std::string& video, int f, std::size_t paired_before) {
    const auto header = header_of(f);
    auto skeleton = afford_components::to_message(frames.skeletons[f - 1], video);
    skeleton.frame(static_cast<uint32_t>(f));
    skeleton.header(header);
    if (video == "V" && f == 8) skeleton.position()[raw::kLeftHand].x(std::nan(""));   // NaN joint
    auto color = afford_components::color_image(frames.images[f - 1]);
    auto depth = afford_components::depth_image(frames.images[f - 1]);
    auto info = afford_components::kinect_camera_info(raw::kImageWidth, raw::kImageHeight);
    if (video == "V" && f == 4) color.encoding("bgr8");                            // wrong encoding
    if (video == "V" && f == 10) {                                                 // wrong size
      color = afford_components::color_image(small);
      depth = afford_components::depth_image(small);
      info = afford_components::kinect_camera_info(320, 240);
    }
    color.header(header);
    depth.header(header);
    info.header(header);
    h.skeletons->publish(skeleton);
    if (!(video == "V" && f == 6)) h.colors->publish(color);                        // depth without colour
    h.depths->publish(depth);
    h.infos->publish(info);
    // One frame at a time: the camera topics are best effort, keep 5.
    return wait_for([&] { return h.perception->counts().frames_paired > paired_before; }, 10s);
  };
  for (int f = 1; f <= kFrames; ++f) ASSERT_TRUE(play("V", f, static_cast<std::size_t>(f - 1))) << "frame " << f;
  h.skeletons->publish([&] {   // frame 3 again: out of order
    auto m = afford_components::to_message(frames.skeletons[2], "V");
    m.frame(3);
    m.header(header_of(3));
    return m;
  }());
  h.end_video("V", kFrames);
  ASSERT_TRUE(wait_for([&] { return h.perception->counts().videos_finished == 1; }, 20s));
  ASSERT_TRUE(wait_for([&] { return h.tracks.size() == static_cast<std::size_t>(kFrames); }, 10s)) << h.tracks.size();

  const auto n = h.perception->counts();
  EXPECT_EQ(n.frames_in, static_cast<std::size_t>(kFrames));
  EXPECT_EQ(n.frames_perceived, static_cast<std::size_t>(kFrames - 3));   // 4, 6 and 10 without usable images
  EXPECT_EQ(n.frames_published, static_cast<std::size_t>(kFrames));
  EXPECT_EQ(n.dropped.at("bad_image"), 2u);             // bgr8, 320x240
  EXPECT_EQ(n.dropped.at("depth_without_color"), 1u);
  EXPECT_EQ(n.dropped.at("bad_skeleton"), 1u);          // NaN: perceived without the skeleton
  EXPECT_EQ(n.dropped.at("bad_camera_info"), 1u);
  EXPECT_EQ(n.dropped.at("out_of_order"), 1u);
  EXPECT_EQ(h.perception->get_current_state().id, lifecycle::state::kActive);

  std::lock_guard<std::mutex> lock(h.tracks.mutex);
  const std::size_t slots = h.tracks.got[0].first.tracks().size();
  EXPECT_GT(slots, 0u) << "the simulated table's objects";
  for (int f = 1; f <= kFrames; ++f) {
    const auto& m = h.tracks.got[f - 1].first;
    EXPECT_EQ(m.video_id(), "V");
    EXPECT_EQ(m.frame(), static_cast<uint32_t>(f)) << "frame order";
    EXPECT_EQ(afford_components::stamp_ns(m.header()), afford_components::stamp_ns(header_of(f)));
    ASSERT_EQ(m.tracks().size(), slots) << "frame " << f << ": a video keeps its slots";
    for (std::size_t k = 0; k < slots; ++k) {
      EXPECT_EQ(m.tracks()[k].track_id(), k + 1);
      if (f == 4 || f == 6 || f == 10) {
        EXPECT_TRUE(m.tracks()[k].occluded()) << "frame " << f << ": carried over";
      }
    }
  }
  // What Features reads back is well formed.
  for (const auto& [m, at] : h.tracks.got) EXPECT_NO_THROW(afford_components::from_message(m));
  {
    std::lock_guard<std::mutex> dl(h.detections.mutex);
    EXPECT_EQ(h.detections.got.size(), static_cast<std::size_t>(kFrames - 3));
    for (const auto& [d, at] : h.detections.got)
      for (const auto& det : d.detections()) {
        EXPECT_FALSE(det.id().empty());
        EXPECT_EQ(det.header().frame_id(), "camera_color_optical_frame");
        EXPECT_GT(det.bbox().size().x(), 0.0);
      }
  }
}

// A source plays videos back to back: the next video's first skeleton (reliable) may overtake
// the last images (best effort) and the video_end of the one before. That video finishes once
// its last frame is out of the pairer, with those images, not at once without them.
TEST(Perception, AVideoOvertakenByTheNextOnesFirstSkeletonKeepsItsLastImages) {
  const auto folder = simulate("perception_overtaken", {0}, 5);
  const auto frames = simulated_frames(folder);
  ASSERT_EQ(frames.images.size(), 5u);
  // Domain 201 again (AVideoThatNeverEnds..., run after this one in the same process).
  Harness h(201, {{"video_timeout", 30.0}, {"image_wait", 20.0}, {"image_wait_frames", int64_t{100}},
                  {"max_delay_frames", int64_t{2}}});
  ASSERT_TRUE(h.start());
  const auto images_of = [&](int f) {
    auto color = afford_components::color_image(frames.images[f - 1]);
    auto depth = afford_components::depth_image(frames.images[f - 1]);
    color.header(header_of(f));
    depth.header(header_of(f));
    return std::make_pair(color, depth);
  };
  const auto skeleton_of = [&](const std::string& video, int f, int stamp_frame) {
    auto m = afford_components::to_message(frames.skeletons[f - 1], video);
    m.frame(static_cast<uint32_t>(f));
    m.header(header_of(stamp_frame));
    return m;
  };
  for (int f = 1; f <= 4; ++f) {
    h.skeletons->publish(skeleton_of("A", f, f));
    const auto [color, depth] = images_of(f);
    h.colors->publish(color);
    h.depths->publish(depth);
    ASSERT_TRUE(wait_for([&] { return h.perception->counts().frames_paired == static_cast<std::size_t>(f); }, 10s));
  }
  h.skeletons->publish(skeleton_of("A", 5, 5));
  h.skeletons->publish(skeleton_of("B", 1, 100));   // before A's last images
  std::this_thread::sleep_for(300ms);
  EXPECT_EQ(h.perception->counts().videos_finished, 0u) << "A waits for its last frame's images";
  const auto [color, depth] = images_of(5);
  h.colors->publish(color);
  h.depths->publish(depth);
  ASSERT_TRUE(wait_for([&] { return h.perception->counts().videos_finished == 1; }, 10s));
  const auto n = h.perception->counts();
  EXPECT_EQ(n.frames_perceived, 5u) << "every frame of A with its images";
  EXPECT_EQ(n.dropped.count("color_without_depth") + n.dropped.count("depth_without_color") + n.dropped.count("no_images"), 0u);
  ASSERT_TRUE(wait_for([&] { return h.tracks.size() == 5u; }, 10s)) << h.tracks.size();
  std::lock_guard<std::mutex> lock(h.tracks.mutex);
  for (const auto& [m, at] : h.tracks.got) EXPECT_EQ(m.video_id(), "A");
}

TEST(Perception, AVideoThatNeverEndsIsFinishedAfterTheTimeout) {
  const auto folder = simulate("perception_timeout", {0}, 5);
  const auto frames = simulated_frames(folder);
  ASSERT_EQ(frames.images.size(), 5u);
  Harness h(201, {{"video_timeout", 1.0}, {"max_delay_frames", int64_t{30}}});
  ASSERT_TRUE(h.start());
  for (int f = 1; f <= 5; ++f) {
    auto skeleton = afford_components::to_message(frames.skeletons[f - 1], "W");
    skeleton.frame(static_cast<uint32_t>(f));
    skeleton.header(header_of(f));
    auto color = afford_components::color_image(frames.images[f - 1]);
    auto depth = afford_components::depth_image(frames.images[f - 1]);
    color.header(header_of(f));
    depth.header(header_of(f));
    h.skeletons->publish(skeleton);
    h.colors->publish(color);
    h.depths->publish(depth);
    ASSERT_TRUE(wait_for([&] { return h.perception->counts().frames_paired == static_cast<std::size_t>(f); }, 10s));
  }
  // Within the delay bound nothing is final yet; without video_end the timeout finishes the video.
  ASSERT_TRUE(wait_for([&] { return h.perception->counts().videos_finished == 1; }, 10s));
  ASSERT_TRUE(wait_for([&] { return h.tracks.size() == 5u; }, 5s)) << h.tracks.size();
  const auto n = h.perception->counts();
  EXPECT_EQ(n.dropped.at("video_timeout"), 1u);
  EXPECT_EQ(h.perception->get_current_state().id, lifecycle::state::kActive);
  // Frames of a finished video are refused, counted.
  auto late = afford_components::to_message(frames.skeletons[0], "W");
  late.frame(6);
  late.header(header_of(6));
  h.skeletons->publish(late);
  ASSERT_TRUE(wait_for([&] { return h.perception->counts().dropped.count("after_end") == 1; }, 5s));
}

TEST(Perception, ConfigureRefusesBadParameters) {
  Bench b(202);
  auto bad_interval = b.add<Perception>({{"detection_interval", int64_t{0}}});
  auto missing_model = b.add<Perception>({{"detector_model", std::string("/nonexistent/detector.model")}});
  auto missing_calibration = b.add<Perception>({{"calibration_folder", std::string("/nonexistent/recordings")}});
  auto unknown_tracker = b.add<Perception>({{"tracker", std::string("kalman")}});
  b.spin();
  EXPECT_EQ(bad_interval->configure().id, lifecycle::state::kUnconfigured);
  EXPECT_EQ(missing_model->configure().id, lifecycle::state::kUnconfigured);
  EXPECT_EQ(missing_calibration->configure().id, lifecycle::state::kUnconfigured);
  EXPECT_EQ(unknown_tracker->configure().id, lifecycle::state::kUnconfigured);
}

// The RGB-D path end to end in one executor, as bringup/assist_rgbd.yaml runs it: RecordingSource
// (paced on perception's tracks, its own tracks off) -> Perception -> Segmentation -> Features ->
// Labeling, on a simulated recording with RGB-D in every frame. Every frame gets its tracks, in
// order, as many as the recording has objects, each following one object (its box overlaps the
// simulator's true box by >= 40 % on most of the frames the object is seen), and every segment
// its labels; the model's weights are random (labels come out, their accuracy is not this
// test's). Perception that cuts the table into more regions than objects (the person's arms, a
// surface seen at a grazing angle) fails here: Features drops every frame with more objects than
// the layout holds, and the track count and overlap checks fail first.
TEST(Perception, RecordingToLabelsThroughPerception) {
  const auto folder = simulate("perception_pipeline", {0, 1}, 100000);
  segmentation::SegmentOptions so;
  so.method = segmentation::Method::Uniform;
  segmentation::segment_recordings(folder, folder / "seg", so);
  features::FeaturizeOptions fo;
  fo.test_subject = 1;
  features::featurize(folder, folder / "seg", folder / "feat", fo);
  const auto offline = dataset::read_features(folder / "feat");
  learning::MrfModel model;
  model.layout = offline.layout;
  model.options = mrf::ModelOptions::full();
  model.segmentation = "uniform";
  std::mt19937 rng(5);
  std::normal_distribution<double> g;
  model.w.resize(mrf::FeatureMap(model.layout, model.options).dimension());
  for (auto& x : model.w) x = g(rng);
  learning::save_model(model, folder / "random.model");

  streaming::RecordingPlayer player(folder);
  ASSERT_FALSE(player.recordings().empty());
  const auto& video = player.recordings().front();
  const std::size_t frames = video.skeleton.frames.size();

  Bench b(203);
  auto source = b.add<afford_components::RecordingSource>(
      {{"recordings_folder", folder.string()}, {"videos", std::vector<std::string>{video.id}}, {"rate", 0.0},
       {"wait_for_subscribers", int64_t{3}}, {"publish_object_tracks", false}, {"pace_topic", "object_tracks"},
       {"max_frames_ahead", int64_t{48}}});
  auto perception = b.add<Perception>({{"calibration_folder", folder.string()}, {"image_queue_depth", int64_t{64}}});
  auto segmenter = b.add<afford_components::Segmentation>({{"method", "uniform"}});
  auto featurizer = b.add<afford_components::Features>(
      {{"stumps_folder", (folder / "feat").string()}, {"calibration_folder", folder.string()}});
  auto labeling = b.add<afford_components::Labeling>({{"model", (folder / "random.model").string()}});
  Inbox<afford_msgs::msg::ObjectTrackArray> tracks;
  tracks.listen(*b.collector, "object_tracks", runtime::QoS().keep_all().reliable());
  Inbox<afford_msgs::msg::LabelUpdate> labels;
  labels.listen(*b.collector, "labels", runtime::QoS().keep_all().reliable());
  b.spin();
  for (auto* n : std::vector<lifecycle::LifecycleNode*>{labeling.get(), featurizer.get(), segmenter.get(), perception.get()}) {
    ASSERT_EQ(n->configure().id, lifecycle::state::kInactive);
    ASSERT_EQ(n->activate().id, lifecycle::state::kActive);
  }
  std::this_thread::sleep_for(1s);   // every reader matched before the first frame
  ASSERT_EQ(source->configure().id, lifecycle::state::kInactive);
  ASSERT_EQ(source->activate().id, lifecycle::state::kActive);
  const auto final_labels = [&] {
    std::lock_guard<std::mutex> lock(labels.mutex);
    for (const auto& [m, at] : labels.got)
      if (m.is_final()) return true;
    return false;
  };
  ASSERT_TRUE(wait_for(final_labels, 240s))
      << "tracks " << tracks.size() << " of " << frames << ", perceived " << perception->counts().frames_perceived
      << ", perception dropped " << perception->counts().dropped_total() << ", features frames "
      << featurizer->counts().frames << " dropped " << featurizer->counts().dropped_total() << ", labels "
      << labels.size();
  const auto n = perception->counts();
  EXPECT_EQ(n.frames_in, frames);
  EXPECT_EQ(n.frames_perceived, frames) << "paced: no image lost";
  EXPECT_EQ(n.dropped_total(), 0u);
  ASSERT_EQ(tracks.size(), frames);
  {
    std::lock_guard<std::mutex> lock(tracks.mutex);
    for (std::size_t k = 0; k < frames; ++k) {
      EXPECT_EQ(tracks.got[k].first.frame(), static_cast<uint32_t>(video.skeleton.frames[k].frame));
      EXPECT_EQ(tracks.got[k].first.tracks().size(), tracks.got[0].first.tracks().size());
    }
    ASSERT_EQ(tracks.got[0].first.tracks().size(), video.objects.size()) << "perception's tracks are the recording's objects";
    // Each true object is followed by one track: the slot overlapping it at IoU >= 0.4 on the
    // most frames, on more than half of the frames it is visible in, and no slot twice.
    auto iou = [](const std::array<double, 4>& a, const afford_msgs::msg::ObjectTrack& b) {
      const double ix = std::min(a[2], double(b.x2())) - std::max(a[0], double(b.x1())) + 1;
      const double iy = std::min(a[3], double(b.y2())) - std::max(a[1], double(b.y1())) + 1;
      if (ix <= 0 || iy <= 0) return 0.0;
      const double area_a = (a[2] - a[0] + 1) * (a[3] - a[1] + 1), area_b = double(b.x2() - b.x1() + 1) * (b.y2() - b.y1() + 1);
      return ix * iy / (area_a + area_b - ix * iy);
    };
    fs::path video_folder;
    for (const auto& e : raw::find_recordings(folder))
      if (e.label.id == video.id) video_folder = e.folder;
    ASSERT_FALSE(video_folder.empty());
    std::vector<bool> taken(video.objects.size(), false);
    for (std::size_t k = 0; k < video.objects.size(); ++k) {
      const auto truth = raw::read_object_track(raw::truth_track_path(video_folder, video.id, static_cast<int>(k) + 1));
      std::map<int, std::array<double, 4>> visible;
      for (const auto& f : truth.frames)
        if (f.box[2] > f.box[0]) visible[f.frame] = f.box;
      ASSERT_FALSE(visible.empty()) << "object " << k + 1 << " is never visible";
      std::vector<int> hits(video.objects.size(), 0);
      for (const auto& [m, at] : tracks.got) {
        const auto it = visible.find(static_cast<int>(m.frame()));
        if (it == visible.end()) continue;
        for (std::size_t slot = 0; slot < std::min(m.tracks().size(), hits.size()); ++slot)
          if (iou(it->second, m.tracks()[slot]) >= 0.4) ++hits[slot];
      }
      const auto best = static_cast<std::size_t>(std::max_element(hits.begin(), hits.end()) - hits.begin());
      EXPECT_GT(2 * hits[best], static_cast<int>(visible.size()))
          << "object " << k + 1 << ": best track at IoU >= 0.4 on " << hits[best] << " of " << visible.size() << " frames";
      EXPECT_FALSE(taken[best]) << "object " << k + 1 << " follows the track of another object";
      taken[best] = true;
    }
  }
  EXPECT_EQ(featurizer->counts().dropped_total(), 0u);
  EXPECT_EQ(featurizer->counts().videos_finished, 1u);
  EXPECT_GT(labeling->counts().segments_labeled, 0u);
  EXPECT_EQ(labeling->counts().dropped_total(), 0u);
  fs::remove_all(folder);
}
