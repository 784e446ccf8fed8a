// The RGB-D assistive pipeline (bringup/assist_rgbd.yaml, without its report process) played as
// fast as it goes (rate 0: the recording source paced on perception's object tracks), measured
// from outside: frames per second end to end, from the first skeleton frame received to the last
// video's final labels, against the paper's 16.0 fps (its whole pipeline: RGB-D, features,
// labeling) and the goal of 300 fps; the frames that went through perception with their images;
// the container's peak RSS.
#include "verbs/bench_pipeline_rgbd.hpp"

#include <afford_msgs/msg/LabelUpdatePubSubTypes.h>
#include <afford_msgs/msg/ObjectTrackArrayPubSubTypes.h>
#include <afford_msgs/msg/SkeletonPubSubTypes.h>
#include <std_msgs/msg/Bool.h>
#include <std_msgs/msg/BoolPubSubTypes.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <mutex>
#include <set>
#include <thread>

#include "verb_registry.hpp"
#include "verbs/pipeline_under_bench.hpp"

namespace afford::cli {

namespace rt = afford::runtime;
using Clock = std::chrono::steady_clock;

namespace bench_pipeline_rgbd_verb {

constexpr double kGoalFps = 300.0;

struct Run {
  std::mutex m;
  std::size_t skeletons = 0, tracks = 0, occluded_tracks = 0, track_messages_with_objects = 0;
  std::set<std::string> videos, final_videos;
  Clock::time_point first_skeleton = Clock::time_point::max(), last_final = Clock::time_point::min(),
                    last_message = Clock::now();
  bool ended = false;
  // --outputs: what the pipeline decided, to compare two builds' runs (sorted lines, no times).
  std::set<std::string> output_lines;
};

std::string track_lines(const afford_msgs::msg::ObjectTrackArray& m) {
  std::string out;
  for (const auto& t : m.tracks())
    out += "track " + m.video_id() + " " + std::to_string(m.frame()) + " " + std::to_string(t.track_id()) + " " +
           std::to_string(t.x1()) + " " + std::to_string(t.y1()) + " " + std::to_string(t.x2()) + " " +
           std::to_string(t.y2()) + (t.occluded() ? " occluded" : "") + "\n";
  return out;
}

std::string label_lines(const afford_msgs::msg::LabelUpdate& m) {
  std::string out;
  for (const auto& s : m.segments()) {
    out += "labels " + m.video_id() + " " + std::to_string(s.segment().start_frame()) + "-" +
           std::to_string(s.segment().end_frame()) + " sub_activity " + std::to_string(s.sub_activity());
    for (const auto& o : s.objects()) out += " " + std::to_string(o.track_id()) + ":" + std::to_string(o.affordance());
    out += "\n";
  }
  return out;
}

}  // namespace bench_pipeline_rgbd_verb
using namespace bench_pipeline_rgbd_verb;  // inside afford::cli only

void run_rgbd_pipeline_bench(const RgbdBenchOptions& o) {
  PipelineUnderBench bench(o.launch_file,
                           {{"model", o.model}, {"recordings", o.recordings}, {"detector", o.detector},
                            {"rate", std::to_string(o.rate)},
                            // labeling, and the bench's own skeleton reader (a process of its own, matched
                            // later than the container's): it counts every frame it measures
                            {"features_readers", "1"}, {"skeleton_readers", "4"}},
                           o.domain, "bench_pipeline_rgbd");
  auto& node = bench.observer();
  Run r;
  rt::SubscriptionOptions so;
  so.on_listener_thread = true;
  const auto reliable = rt::QoS().keep_all().reliable();
  using Skeleton = afford_msgs::msg::Skeleton;
  using Tracks = afford_msgs::msg::ObjectTrackArray;
  using Labels = afford_msgs::msg::LabelUpdate;
  auto skeleton = node.create_subscription<Skeleton>("skeleton", reliable, std::function<void(const Skeleton&)>(
      [&](const Skeleton& m) {
        std::lock_guard<std::mutex> lock(r.m);
        r.first_skeleton = std::min(r.first_skeleton, Clock::now());
        r.last_message = Clock::now();
        r.videos.insert(m.video_id());
        ++r.skeletons;
      }), so);
  auto tracks = node.create_subscription<Tracks>("object_tracks", reliable, std::function<void(const Tracks&)>(
      [&](const Tracks& m) {
        std::lock_guard<std::mutex> lock(r.m);
        r.last_message = Clock::now();
        ++r.tracks;
        if (!m.tracks().empty()) ++r.track_messages_with_objects;
        for (const auto& t : m.tracks()) r.occluded_tracks += t.occluded();
        if (!o.outputs.empty()) r.output_lines.insert(track_lines(m));
      }), so);
  auto labels = node.create_subscription<Labels>("labels", reliable, std::function<void(const Labels&)>(
      [&](const Labels& m) {
        std::lock_guard<std::mutex> lock(r.m);
        r.last_message = Clock::now();
        if (m.is_final() && r.final_videos.insert(m.video_id()).second) {
          r.last_final = Clock::now();
          if (!o.outputs.empty()) r.output_lines.insert(label_lines(m));
        }
      }), so);
  auto end = node.create_subscription<std_msgs::msg::Bool>(
      "stream_end", rt::QoS(1).transient_local(), std::function<void(const std_msgs::msg::Bool&)>(
          [&](const auto& m) {
            std::lock_guard<std::mutex> lock(r.m);
            r.ended = r.ended || m.data();
          }), so);

  const auto t0 = Clock::now();
  bench.start();
  bool complete = false;
  while (Clock::now() - t0 < std::chrono::duration<double>(o.timeout)) {
    {
      std::lock_guard<std::mutex> lock(r.m);
      complete = r.ended && !r.videos.empty() && r.final_videos.size() == r.videos.size();
      // A video whose final labels never come: 30 s of silence after the stream's end.
      if (complete || (r.ended && Clock::now() - r.last_message > std::chrono::seconds(30))) break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  const double rss = bench.container_peak_rss_mb();
  bench.stop();

  std::lock_guard<std::mutex> lock(r.m);
  const double seconds = r.last_final > r.first_skeleton
                             ? std::chrono::duration<double>(r.last_final - r.first_skeleton).count() : 0;
  const double fps = seconds > 0 ? static_cast<double>(r.skeletons) / seconds : 0;
  std::printf("afford bench pipeline (RGB-D): %s, recordings %s, rate %g%s, model %s, detector %s\n",
              o.launch_file.c_str(), o.recordings.c_str(), o.rate, o.rate == 0 ? " (as fast as it goes)" : "",
              o.model.c_str(), o.detector.empty() ? "none (tabletop + tracking)" : o.detector.c_str());
  std::printf("videos %zu (%zu with final labels), frames: %zu skeletons, %zu object-track messages (%zu with "
              "objects, %zu object-frames occluded or carried over), %s\n",
              r.videos.size(), r.final_videos.size(), r.skeletons, r.tracks, r.track_messages_with_objects,
              r.occluded_tracks, complete ? "stream complete" : "STREAM INCOMPLETE");
  std::printf("%-34s %.1f fps (%zu frames in %.2f s, first skeleton -> last final labels)\n",
              "end to end, RGB-D -> labels", fps, r.skeletons, seconds);
  std::printf("%-34s %.2f x the paper's %.1f fps (whole pipeline; other hardware and data)\n", "", fps / kPaperEndToEndFps,
              kPaperEndToEndFps);
  std::printf("%-34s %.2f x the goal of %.0f fps (%s)\n", "", fps / kGoalFps, kGoalFps, fps >= kGoalFps ? "met" : "NOT met");
  std::printf("%-34s %.1f MB\n", "container peak RSS (VmHWM)", rss);
  if (!o.outputs.empty()) {
    std::ofstream out(o.outputs);
    for (const auto& l : r.output_lines) out << l;
    if (!out) throw ExitError{1, "cannot write " + o.outputs};
    std::printf("%-34s %s (object tracks of every frame, final labels of every video)\n", "outputs written to", o.outputs.c_str());
  }
  if (!complete) throw ExitError{3, "the stream did not complete within the timeout"};
}

}  // namespace afford::cli
