// `afford bench pipeline`: the assistive pipeline (bringup/assist.yaml, without its report
// process) on the real features of one held-out subject, measured from outside: per segment, the
// latency from the features' publication (DDS source timestamp) to the receipt of its first
// labels and of its plan (p50/p99/max against the 10 ms goal), the peak RSS of the container
// (VmHWM, against the 300 MB goal), the labeling stage's inference rate in video frames per second
// beside the paper's, and the run's accuracy (afford_assist/stream_report.hpp). The paper's
// 16.0 fps end to end is on RGB-D with feature computation; this path replays precomputed
// features, so it is not comparable: the RGB-D figure is `--recordings DIR` (bench_pipeline_rgbd.cpp).
#include <afford_msgs/msg/ActivityEstimatePubSubTypes.h>
#include <afford_msgs/msg/AssistiveTaskPubSubTypes.h>
#include <afford_msgs/msg/LabelUpdatePubSubTypes.h>
#include <afford_msgs/msg/SegmentFeaturesPubSubTypes.h>
#include <std_msgs/msg/Bool.h>
#include <std_msgs/msg/BoolPubSubTypes.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <mutex>
#include <thread>

#include "afford_assist/msg_conversions.hpp"
#include "afford_assist/segment_latency.hpp"
#include "verb_registry.hpp"
#include "verbs/bench.hpp"
#include "verbs/bench_pipeline_rgbd.hpp"
#include "verbs/pipeline_under_bench.hpp"

namespace bench_pipeline_verb {

using afford::cli::kPaperEndToEndFps;

namespace rt = afford::runtime;
namespace assist = afford::assist;
using Clock = std::chrono::steady_clock;

constexpr double kLatencyGoalMs = 10.0;
constexpr double kRssGoalMb = 300.0;
constexpr double kPaperInferenceFps = 74.9;  // paper: MIP inference, 2.93 GHz CPU

struct Options {
  std::string launch_file = "bringup/assist.yaml";
  std::string model;
  std::string data = "../shared/cad120";
  double rate = 10;
  int subject = 1;
  int domain = -1;
  double timeout = 1800;
};

struct Run {
  std::mutex m;
  assist::StreamScore score;
  assist::SegmentLatency latency;
  std::map<std::pair<std::string, int>, int> frames;  // per segment
  double inference_ms = 0;
  long inferred_frames = 0;
  long rejected = 0;
  Clock::time_point last_features = Clock::now();
  template <class F>
  void add(F&& f) {
    std::lock_guard<std::mutex> lock(m);
    try {
      f();
    } catch (const std::exception& e) {
      ++rejected;
      std::cerr << "[bench pipeline] dropped: " << e.what() << std::endl;
    }
  }
};

void print_ratio(const char* what, const assist::Percentiles& p) {
  std::printf("%-30s n = %4zu  p50 %8.3f ms  p99 %8.3f ms  max %8.3f ms  p99/goal %.3f (goal p99 < %.0f ms)\n",
              what, p.count, p.p50_ms, p.p99_ms, p.max_ms, p.p99_ms / kLatencyGoalMs, kLatencyGoalMs);
}

void run(const Options& o) {
  afford::cli::PipelineUnderBench bench(
      o.launch_file, {{"model", o.model}, {"subject", std::to_string(o.subject)}, {"data", o.data},
                      {"rate", std::to_string(o.rate)}},
      o.domain, "bench_pipeline");
  auto& node = bench.observer();
  Run r;
  rt::SubscriptionOptions so;
  so.on_listener_thread = true;
  const auto qos = rt::QoS(1000);
  using Features = afford_msgs::msg::SegmentFeatures;
  using Labels = afford_msgs::msg::LabelUpdate;
  using Task = afford_msgs::msg::AssistiveTask;
  auto features = node.create_subscription<Features>("features", qos,
      [&](const Features& m, const rt::MessageInfo& info) {
        r.add([&] {
          r.last_features = Clock::now();
          const auto& s = m.segment();
          r.latency.published(s.video_id(), static_cast<int>(s.index()), info.source_timestamp_ns);
          r.frames[{s.video_id(), static_cast<int>(s.index())}] =
              static_cast<int>(s.end_frame()) - static_cast<int>(s.start_frame()) + 1;
          r.score.add_truth(assist::truth_of(m));
        });
      }, so);
  auto labels = node.create_subscription<Labels>("labels", qos,
      [&](const Labels& m, const rt::MessageInfo& info) {
        r.add([&] {
          r.latency.labeled(m.video_id(), static_cast<int>(m.new_segment()), info.received_timestamp_ns);
          r.inference_ms += m.inference_ms();
          const auto f = r.frames.find({m.video_id(), static_cast<int>(m.new_segment())});
          if (f != r.frames.end()) r.inferred_frames += f->second;
          r.score.add_labels(assist::view_of(m));
        });
      }, so);
  auto tasks = node.create_subscription<Task>("assist", qos,
      [&](const Task& m, const rt::MessageInfo& info) {
        r.add([&] {
          r.latency.planned(m.video_id(), static_cast<int>(m.segments_observed()), info.received_timestamp_ns);
          r.score.add_plan(assist::view_of(m));
        });
      }, so);
  auto activity = node.create_subscription<afford_msgs::msg::ActivityEstimate>(
      "activity", qos,
          [&](const auto& m) { r.add([&] { r.score.add_activity(assist::view_of(m)); }); }, so);
  auto end = node.create_subscription<std_msgs::msg::Bool>(
      "stream_end", rt::QoS(1).transient_local(),
          [&](const auto& m) { if (m.data()) r.add([&] { r.score.end_stream(); }); }, so);

  const auto t0 = Clock::now();
  bench.start();
  bool complete = false;
  auto ended_at = Clock::time_point::max();
  while (Clock::now() - t0 < std::chrono::duration<double>(o.timeout)) {
    {
      std::lock_guard<std::mutex> lock(r.m);
      // stream_end may overtake the last segments (another topic): 1 s without new features.
      complete = r.score.complete() && r.score.videos() > 0 && Clock::now() - r.last_features > std::chrono::seconds(1);
      if (r.score.stream_ended() && ended_at == Clock::time_point::max()) ended_at = Clock::now();
    }
    if (complete || Clock::now() - ended_at > std::chrono::seconds(30)) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  const double wall_s = std::chrono::duration<double>(Clock::now() - t0).count();
  const double rss = bench.container_peak_rss_mb();
  bench.stop();

  std::lock_guard<std::mutex> lock(r.m);
  const auto report = r.score.report();
  std::printf("afford bench pipeline: %s, subject %d, rate %g x the recording's pace, model %s\n",
              o.launch_file.c_str(), o.subject, o.rate, o.model.c_str());
  std::printf("videos %zu, segments published %zu, %s, wall %.1f s (launch to last plan)\n",
              report.videos.size(), r.latency.segments_published(),
              complete ? "stream complete" : "STREAM INCOMPLETE", wall_s);
  print_ratio("segment published -> labels", assist::percentiles(r.latency.to_labels_ms()));
  print_ratio("segment published -> plan", assist::percentiles(r.latency.to_plan_ms()));
  std::printf("%-30s %.1f MB  peak/goal %.3f (goal <= %.0f MB)\n", "container peak RSS (VmHWM)", rss,
              rss / kRssGoalMb, kRssGoalMb);
  if (r.inference_ms > 0) {
    const double fps = static_cast<double>(r.inferred_frames) / (r.inference_ms / 1000.0);
    std::printf("%-30s %.1f video frames per second of MAP inference (%ld frames, %.1f ms)  /paper %.2f "
                "(paper: %.1f fps, MIP on whole videos, 2.93 GHz CPU)\n",
                "labeling inference rate", fps, r.inferred_frames, r.inference_ms, fps / kPaperInferenceFps,
                kPaperInferenceFps);
  }
  std::printf("end to end on RGB-D: not measured here. The paper's %.1f fps includes computing the features "
              "from RGB-D frames; this pipeline replays precomputed features, so its rates are not "
              "comparable; the RGB-D figure: afford bench pipeline --recordings DIR.\n", kPaperEndToEndFps);
  std::printf("accuracy of the run: activity %ld/%ld, sub-activity causal %.1f %% final %.1f %%, affordance "
              "causal %.1f %% final %.1f %%; inputs rejected: %ld\n",
              report.activity.correct, report.activity.total, 100 * report.sub_activity_causal.value(),
              100 * report.sub_activity_final.value(), 100 * report.affordance_causal.value(),
              100 * report.affordance_final.value(), r.rejected);
  if (!complete) throw afford::cli::ExitError{3, "the stream did not complete within the timeout"};
}

void add_bench_pipeline(CLI::App& root) {
  auto* cmd = afford::cli::bench_command(root)->add_subcommand(
      "pipeline", "The assistive pipeline (bringup/assist.yaml) on one subject's real features: "
                  "per-segment latency to labels and plan (goal p99 < 10 ms), container peak RSS "
                  "(goal <= 300 MB), inference rate against the paper");
  auto o = std::make_shared<Options>();
  cmd->add_option("--model", o->model, "Model file (afford train ... --fold K)")->required();
  cmd->add_option("--subject", o->subject, "Held-out subject whose videos are replayed (1, 3, 4, 5)")
      ->capture_default_str();
  cmd->add_option("--launch", o->launch_file, "Launch file")->capture_default_str();
  cmd->add_option("--data", o->data, "CAD-120 folder (features, folds, annotations)")->capture_default_str();
  cmd->add_option("--rate", o->rate,
                  "Times the recording's pace (0 = as fast as taken: then latency is mostly queueing)")
      ->capture_default_str();
  cmd->add_option("--domain", o->domain, "ROS_DOMAIN_ID (default: inherited)");
  cmd->add_option("--timeout", o->timeout, "Give up after this many seconds")->capture_default_str();
  // The RGB-D path instead: bringup/assist_rgbd.yaml on a recordings folder, frames per second
  // end to end (bench_pipeline_rgbd.cpp).
  auto rgbd = std::make_shared<afford::cli::RgbdBenchOptions>();
  cmd->add_option("--recordings", rgbd->recordings,
                  "RGB-D path: play this recordings folder (afford simulate OUT --rgbd png) through "
                  "bringup/assist_rgbd.yaml and measure frames per second end to end");
  cmd->add_option("--detector", rgbd->detector, "RGB-D path: detector file for the perception stage");
  cmd->add_option("--outputs", rgbd->outputs,
                  "RGB-D path: write every frame's object tracks and every video's final labels to this "
                  "file (sorted lines), to compare the outputs of two builds");
  auto* rate_option = cmd->get_option("--rate");
  cmd->callback([o, rgbd, rate_option] {
    try {
      if (!rgbd->recordings.empty()) {
        rgbd->model = o->model;
        rgbd->rate = rate_option->count() > 0 ? o->rate : 0;   // as fast as it goes unless --rate is given
        rgbd->domain = o->domain;
        rgbd->timeout = o->timeout;
        if (o->launch_file != "bringup/assist.yaml") rgbd->launch_file = o->launch_file;
        return afford::cli::run_rgbd_pipeline_bench(*rgbd);
      }
      run(*o);
    } catch (const afford::cli::ExitError&) {
      throw;
    } catch (const std::exception& e) {
      throw afford::cli::ExitError{1, std::string("bench pipeline: ") + e.what()};
    }
  });
}

AFFORD_REGISTER_VERB("bench pipeline", add_bench_pipeline);

}  // namespace bench_pipeline_verb
