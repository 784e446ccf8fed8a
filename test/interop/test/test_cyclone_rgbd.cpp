// A Cyclone DDS participant feeds the RGB-D path (domain 221). Simulated recordings (`afford
// simulate`, two activities, four subjects; thresholds and a small model of subjects 3, 4 and 5,
// made once per build folder with afford segment / featurize / train) of test subject 1 are
//   1. played by RecordingSource in `afford launch bringup/assist_rgbd_tracks.yaml` (segmentation
//      -> features -> labeling -> activity -> planner, and the summary scored against the
//      recordings' annotations, which ends the launch with status 0), namespace /rgbd_ref;
//   2. published by cyclone_recording_publisher (Cyclone's C API, idlc types; skeleton, object
//      tracks, video_end and the rgb8 / 16UC1 images) into launch/rgbd_stages.yaml (segmentation
//      -> features -> labeling with the same parameter file), namespace /rgbd_cyc, after a video
//      of NaN joints (a tracker that lost the person).
// Every video's final labels of run 2 equal run 1's, segment for segment (frames, sub-activity,
// affordances); the NaN frames are dropped, logged, and the stages stay Active; the images arrive
// under their ROS 2 names with the recording's pixels.
#include <afford_msgs/msg/LabelUpdate.h>
#include <afford_msgs/msg/LabelUpdatePubSubTypes.h>
#include <afford_msgs/msg/Skeleton.h>
#include <afford_msgs/msg/SkeletonPubSubTypes.h>
#include <sensor_msgs/msg/Image.h>
#include <sensor_msgs/msg/ImagePubSubTypes.h>

#include <map>
#include <mutex>
#include <thread>

#include "afford_raw/recording_folders.hpp"
#include "afford_runtime/node.hpp"
#include "pipeline_support.hpp"
#include "recorded_images.hpp"

using namespace afford;
using namespace afford::pipeline_testing;

namespace {

constexpr int kDomain = 221;
const fs::path kRepo = AFFORD_REPO_ROOT;

struct Prepared {
  fs::path sim, stumps, model;
  std::vector<std::string> test_videos;  // subject 1's
  std::string why_not;
};

// The recordings, thresholds and model (pipeline_support.hpp's sim_rgbd_fixture).
Prepared prepare() {
  const auto f = sim_rgbd_fixture(fs::path(AFFORD_TEST_MODEL_DIR) / "cyclone_rgbd");
  Prepared p{f.sim, f.stumps, f.model, {}, f.why_not};
  if (p.why_not.empty())
    for (const auto& e : raw::find_recordings(p.sim))
      if (e.label.subject == 1) p.test_videos.push_back(e.label.id);
  return p;
}

// One segment's final labels: its frames, sub-activity and per-object affordances.
struct FinalSegment {
  uint32_t start = 0, end = 0;
  int sub_activity = -1;
  std::vector<int> affordances;
  bool operator==(const FinalSegment& o) const {
    return start == o.start && end == o.end && sub_activity == o.sub_activity && affordances == o.affordances;
  }
};
struct VideoLabels {
  std::map<uint32_t, FinalSegment> segments;  // by 1-based index, the latest labels
  bool final = false;
};

// Every LabelUpdate of `labels` under a namespace, applied in order (one writer, reliable).
class LabelsCollector {
 public:
  LabelsCollector(runtime::Node& node, const std::string& topic) {
    runtime::SubscriptionOptions so;
    so.on_listener_thread = true;
    sub_ = node.create_subscription<afford_msgs::msg::LabelUpdate>(
        topic, runtime::QoS().keep_all().reliable(),
        std::function<void(const afford_msgs::msg::LabelUpdate&)>([this](const auto& u) {
          std::lock_guard<std::mutex> lock(m_);
          auto& v = videos_[u.video_id()];
          for (const auto& s : u.segments()) {
            FinalSegment f{s.segment().start_frame(), s.segment().end_frame(), s.sub_activity(), {}};
            for (const auto& o : s.objects()) f.affordances.push_back(o.affordance());
            v.segments[s.segment().index()] = f;
          }
          v.final = v.final || u.is_final();
        }), so);
  }
  std::size_t finals() {
    std::lock_guard<std::mutex> lock(m_);
    std::size_t n = 0;
    for (const auto& [id, v] : videos_) n += v.final;
    return n;
  }
  std::map<std::string, VideoLabels> videos() {
    std::lock_guard<std::mutex> lock(m_);
    return videos_;
  }

 private:
  std::mutex m_;
  std::map<std::string, VideoLabels> videos_;
  std::shared_ptr<runtime::Subscription<afford_msgs::msg::LabelUpdate>> sub_;
};

std::string video_list(const std::vector<std::string>& ids) {
  std::string s = "[";
  for (const auto& v : ids) s += (s.size() > 1 ? ", '" : "'") + v + "'";
  return s + "]";
}

std::string joined(const std::vector<std::string>& ids) {
  std::string s;
  for (const auto& v : ids) s += (s.empty() ? "" : ",") + v;
  return s;
}

}  // namespace

TEST(CycloneRgbd, ACycloneCameraAndTrackerGiveTheLabelsOfTheRecordingSource) {
  ASSERT_EQ(chdir(kRepo.c_str()), 0);  // the launch files name config/ relative to the repository root
  const Prepared p = prepare();
  ASSERT_TRUE(p.why_not.empty()) << p.why_not;
  ASSERT_FALSE(p.test_videos.empty());

  runtime::Context::Options co;
  co.domain_id = kDomain;
  auto ctx = runtime::Context::create(co);
  auto node = std::make_shared<runtime::Node>(ctx, "cyclone_rgbd_observer");
  LabelsCollector reference(*node, "/rgbd_ref/labels");
  LabelsCollector cyclone(*node, "/rgbd_cyc/labels");
  // The frame of each stamp (from the skeletons), and the images as they came.
  std::mutex m;
  std::map<std::pair<int32_t, uint32_t>, std::pair<std::string, uint32_t>> frame_at;
  std::vector<sensor_msgs::msg::Image> colors, depths;
  runtime::SubscriptionOptions so;
  so.on_listener_thread = true;
  auto skeletons = node->create_subscription<afford_msgs::msg::Skeleton>(
      "/rgbd_cyc/skeleton", runtime::QoS().keep_all().reliable(),
      std::function<void(const afford_msgs::msg::Skeleton&)>([&](const auto& s) {
        std::lock_guard<std::mutex> lock(m);
        frame_at[{s.header().stamp().sec(), s.header().stamp().nanosec()}] = {s.video_id(), s.frame()};
      }), so);
  auto color_sub = node->create_subscription<sensor_msgs::msg::Image>(
      "/rgbd_cyc/camera/color/image_raw", runtime::QoS::sensor_data(),
      std::function<void(const sensor_msgs::msg::Image&)>([&](const auto& i) {
        std::lock_guard<std::mutex> lock(m);
        colors.push_back(i);
      }), so);
  auto depth_sub = node->create_subscription<sensor_msgs::msg::Image>(
      "/rgbd_cyc/camera/depth/image_raw", runtime::QoS::sensor_data(),
      std::function<void(const sensor_msgs::msg::Image&)>([&](const auto& i) {
        std::lock_guard<std::mutex> lock(m);
        depths.push_back(i);
      }), so);

  // 1. The recording source, the whole launch file; it ends by itself with the scored summary.
  // A second report, started 8 s after the launch (an observer on another host that came up
  // late), gets every video too: the source waits for the readers of `features` it was told of
  // (features_readers: labeling, the launch's report and this one) before the first frame.
  {
    LaunchRun launch((kRepo / "bringup" / "assist_rgbd_tracks.yaml").string(),
                     {"recordings:=" + p.sim.string(), "stumps:=" + p.stumps.string(), "model:=" + p.model.string(),
                      "videos:=" + video_list(p.test_videos), "rate:=0", "namespace:=/rgbd_ref", "timeout:=120",
                      "features_readers:=3"},
                     kDomain);
    std::this_thread::sleep_for(8s);  // here the stream is over after ~5 s without the wait
    const fs::path late_log = fs::temp_directory_path() / ("late_report_" + std::to_string(getpid()) + ".log");
    const int late = run({AFFORD_BIN, "assist", "report", "--namespace", "/rgbd_ref", "--truth", p.sim.string(),
                          "--timeout", "120", "--domain", std::to_string(kDomain)},
                         late_log);
    const std::string late_out = slurp(late_log);
    fs::remove(late_log);
    EXPECT_EQ(late, 0) << late_out << "\n" << launch.output();
    EXPECT_NE(late_out.find("videos: " + std::to_string(p.test_videos.size()) + " (stream ended)"), std::string::npos)
        << late_out;
    ASSERT_TRUE(launch.wait(150s)) << launch.output();
    EXPECT_EQ(launch.status(), 0) << launch.output();
    EXPECT_NE(launch.output().find("videos: " + std::to_string(p.test_videos.size()) + " (stream ended)"),
              std::string::npos) << launch.output();
    ASSERT_TRUE(wait_until([&] { return reference.finals() == p.test_videos.size(); }, 10s)) << launch.output();
  }

  // 2. Cyclone publishes the same recordings into the stages, after a video of NaN joints.
  LaunchRun stages(std::string(AFFORD_INTEROP_LAUNCH_DIR) + "/rgbd_stages.yaml",
                   {"stumps:=" + p.stumps.string(), "calibration:=" + p.sim.string(), "model:=" + p.model.string(),
                    "namespace:=/rgbd_cyc", "config:=" + (kRepo / "config" / "assist_rgbd_tracks.yaml").string()},
                   kDomain);
  const fs::path publisher_log = fs::temp_directory_path() / ("cyclone_rgbd_" + std::to_string(getpid()) + ".log");
  const int published = run({CYCLONE_PUBLISHER_BIN, std::to_string(kDomain), "/rgbd_cyc", p.sim.string(), "2",
                             "--videos", joined(p.test_videos), "--nan-video", "nan_video"},
                            publisher_log);
  const std::string publisher_out = slurp(publisher_log);
  fs::remove(publisher_log);
  ASSERT_EQ(published, 0) << publisher_out << "\n" << stages.output();
  EXPECT_NE(publisher_out.find("published " + std::to_string(p.test_videos.size()) + " videos"), std::string::npos)
      << publisher_out;
  ASSERT_TRUE(wait_until([&] { return cyclone.finals() == p.test_videos.size(); }, 60s))
      << cyclone.finals() << " of " << p.test_videos.size() << " videos final\n" << stages.output();

  const auto want = reference.videos();
  const auto got = cyclone.videos();
  for (const auto& id : p.test_videos) {
    ASSERT_TRUE(want.count(id) && got.count(id)) << id;
    const auto& w = want.at(id).segments;
    const auto& g = got.at(id).segments;
    ASSERT_FALSE(w.empty()) << id;
    ASSERT_EQ(g.size(), w.size()) << id;
    for (const auto& [k, s] : w) {
      ASSERT_TRUE(g.count(k)) << id << " segment " << k;
      EXPECT_TRUE(g.at(k) == s) << id << " segment " << k << ": frames " << g.at(k).start << ".." << g.at(k).end
                                << " sub-activity " << g.at(k).sub_activity << " against frames " << s.start << ".."
                                << s.end << " sub-activity " << s.sub_activity;
    }
  }
  EXPECT_EQ(got.count("nan_video"), 0u);

  // The NaN frames: dropped and logged by segmentation and features; every stage still Active.
  const std::string log = stages.output();
  EXPECT_NE(log.find("video 'nan_video' frame 3"), std::string::npos) << log;
  EXPECT_NE(log.find("is not finite"), std::string::npos) << log;
  for (const std::string stage : {"segmentation", "features", "labeling"})
    EXPECT_EQ(lifecycle_state("/rgbd_cyc/" + stage, kDomain), "active [3]") << stage;

  // The images came under their ROS 2 names with the recording's pixels (best effort: at least
  // one of each; every one that came must be right).
  const auto expected = recorded_images(p.sim, p.test_videos).by_frame;
  std::lock_guard<std::mutex> lock(m);
  EXPECT_FALSE(colors.empty());
  EXPECT_FALSE(depths.empty());
  for (const auto* list : {&colors, &depths}) {
    for (const auto& i : *list) {
      const auto at = frame_at.find({i.header().stamp().sec(), i.header().stamp().nanosec()});
      ASSERT_NE(at, frame_at.end()) << "an image whose stamp no skeleton has";
      const auto e = expected.find(at->second);
      ASSERT_NE(e, expected.end()) << at->second.first << " frame " << at->second.second << " has no images";
      EXPECT_EQ(image_differs(i, e->second, list == &colors), "") << at->second.first << " frame " << at->second.second;
    }
  }
}
