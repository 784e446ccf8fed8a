// `afford assist report`: the summary of one run of the assistive pipeline. Subscribes `features`
// (the ground truth they carry), `labels`, `activity`, `assist` and `stream_end` (relative names,
// under --namespace), and once the stream is over (stream_end, every video's last segment and
// final plan, and --settle seconds without new features; or --grace seconds after stream_end, or
// --timeout) prints per video the true and
// estimated activity, the task planned (whether it acts and why) and the labeling accuracy of the
// stream (causal: each segment's first label; final: after its last segment), then totals
// (afford_assist/stream_report.hpp). --truth RECORDINGS scores against a recording tree's own
// annotations instead of the truth the features carry (the RGB-D path's features carry none:
// afford_assist/recording_truth.hpp labels each streamed segment from its frames). Exit status 0 when every video was complete, 3 when the
// report had to be printed without (listed under "incomplete"), 1 on an error.
#include <afford_msgs/msg/ActivityEstimatePubSubTypes.h>
#include <afford_msgs/msg/AssistiveTaskPubSubTypes.h>
#include <afford_msgs/msg/LabelUpdatePubSubTypes.h>
#include <afford_msgs/msg/SegmentFeaturesPubSubTypes.h>
#include <std_msgs/msg/Bool.h>
#include <std_msgs/msg/BoolPubSubTypes.h>

#include <chrono>
#include <iostream>
#include <mutex>
#include <optional>
#include <thread>

#include "afford_assist/msg_conversions.hpp"
#include "afford_assist/recording_truth.hpp"
#include "afford_runtime/graph.hpp"
#include "afford_runtime/node.hpp"
#include "verb_registry.hpp"
#include "verbs/guarded.hpp"

namespace assist_report_verb {

namespace rt = afford::runtime;
namespace assist = afford::assist;
using Clock = std::chrono::steady_clock;

struct Options {
  std::string name_space = "/";
  double timeout = 0;   // s, 0 = none
  double grace = 30;    // s after stream_end
  double settle = 1.0;  // s without new features before the stream counts as complete
  int domain = -1;
  std::string truth;    // recording tree whose annotations are the truth; "" = the features'
};

// Collects the run under one mutex (the callbacks run on Fast DDS's listener threads).
class Collector {
 public:
  template <class F>
  void add(const std::string& topic, F&& f) {
    std::lock_guard<std::mutex> lock(m_);
    try {
      f(score_);
    } catch (const std::exception& e) {
      const std::string line = topic + ": " + e.what();
      std::cerr << "[assist report] dropped: " << line << std::endl;
      score_.add_rejected(line);
    }
  }
  // Complete, with at least one video, and no features came for `settle` (stream_end may
  // overtake the segments: they travel on another topic, and a late-matched reader gets the
  // features by reliable repair while the transient-local stream_end comes at once).
  bool complete(Clock::duration settle) {
    std::lock_guard<std::mutex> lock(m_);
    return score_.complete() && score_.videos() > 0 && Clock::now() - last_features_ >= settle;
  }
  void features_arrived() {
    std::lock_guard<std::mutex> lock(m_);
    last_features_ = Clock::now();
  }
  bool ended() {
    std::lock_guard<std::mutex> lock(m_);
    return score_.stream_ended();
  }
  assist::StreamReport report() {
    std::lock_guard<std::mutex> lock(m_);
    return score_.report();
  }

 private:
  std::mutex m_;
  assist::StreamScore score_;
  Clock::time_point last_features_ = Clock::now();
};

int run(const Options& o) {
  rt::Context::Options co;
  co.domain_id = o.domain;
  co.install_signal_handlers = true;  // SIGINT (the launch stopping): print what there is
  std::optional<assist::RecordingTruth> truth;
  if (!o.truth.empty()) truth.emplace(o.truth);
  auto ctx = rt::Context::create(co);
  rt::NodeOptions no;
  no.name_space = o.name_space;
  no.start_parameter_services = false;
  auto node = std::make_shared<rt::Node>(ctx, "assist_report", no);
  Collector c;
  rt::SubscriptionOptions so;
  so.on_listener_thread = true;
  const auto qos = rt::QoS(1000);
  auto labels = node->create_subscription<afford_msgs::msg::LabelUpdate>(
      "labels", qos,
          [&](const auto& m) { c.add("labels", [&](auto& s) { s.add_labels(assist::view_of(m)); }); }, so);
  auto activity = node->create_subscription<afford_msgs::msg::ActivityEstimate>(
      "activity", qos,
          [&](const auto& m) { c.add("activity", [&](auto& s) { s.add_activity(assist::view_of(m)); }); }, so);
  auto plans = node->create_subscription<afford_msgs::msg::AssistiveTask>(
      "assist", qos,
          [&](const auto& m) { c.add("assist", [&](auto& s) { s.add_plan(assist::view_of(m)); }); }, so);
  auto end = node->create_subscription<std_msgs::msg::Bool>(
      "stream_end", rt::QoS(1).transient_local(),
          [&](const auto& m) { if (m.data()) c.add("stream_end", [](auto& s) { s.end_stream(); }); }, so);
  // The features subscription comes last, once this participant has matched every other writer
  // and discovered the features writer: the feature source starts the stream when it sees this
  // reader, and a volatile reader that matched a writer only after the writer had matched it
  // (and sent) would never get those samples. Created now, it matches the known writer at once.
  const std::string features_dds = "rt" + node->resolve_name("features");
  const auto gate_start = Clock::now();
  while (!(labels->publisher_count() > 0 && activity->publisher_count() > 0 && plans->publisher_count() > 0 &&
           end->publisher_count() > 0 && ctx->graph().count(features_dds, true) > 0)) {
    if (!ctx->ok() || (o.timeout > 0 && Clock::now() - gate_start > std::chrono::duration<double>(o.timeout)))
      throw std::runtime_error("the pipeline's writers (labels, activity, assist, stream_end, features) "
                               "did not all appear");
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  auto features = node->create_subscription<afford_msgs::msg::SegmentFeatures>(
      "features", qos,
          [&](const auto& m) {
            c.features_arrived();
            c.add("features", [&](auto& s) {
              auto t = assist::truth_of(m);
              if (truth) truth->fill(t, static_cast<int>(m.segment().start_frame()), static_cast<int>(m.segment().end_frame()));
              s.add_truth(t);
            });
          }, so);
  std::cerr << "[assist report] listening on " << features->topic_name() << ", " << labels->topic_name()
            << ", " << activity->topic_name() << ", " << plans->topic_name() << ", " << end->topic_name()
            << std::endl;

  const auto start = Clock::now();
  auto ended_at = Clock::time_point::max();
  std::string why_stopped;
  while (true) {
    if (c.complete(std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(o.settle)))) break;
    const auto now = Clock::now();
    if (ended_at == Clock::time_point::max() && c.ended()) ended_at = now;
    if (now - ended_at > std::chrono::duration<double>(o.grace)) {
      why_stopped = "stream_end came " + std::to_string(o.grace) + " s ago and the stream is still incomplete";
      break;
    }
    if (o.timeout > 0 && now - start > std::chrono::duration<double>(o.timeout)) {
      why_stopped = "timeout of " + std::to_string(o.timeout) + " s";
      break;
    }
    if (!ctx->ok()) {
      why_stopped = "interrupted";
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  const auto r = c.report();
  assist::write_report(std::cout, r);
  std::cout.flush();
  if (!why_stopped.empty()) std::cerr << "[assist report] report incomplete: " << why_stopped << std::endl;
  const double s = std::chrono::duration<double>(Clock::now() - start).count();
  std::cerr << "[assist report] done after " << s << " s" << std::endl;
  return why_stopped.empty() && r.incomplete.empty() ? 0 : 3;
}

void add_assist(CLI::App& root) {
  auto* assist_cmd = root.add_subcommand("assist", "The assistive pipeline (bringup/assist.yaml)");
  assist_cmd->require_subcommand(1);
  auto* report = assist_cmd->add_subcommand(
      "report", "Score a pipeline run from its topics (features, labels, activity, assist, "
                "stream_end) and print it per video once the stream is over");
  auto o = std::make_shared<Options>();
  report->add_option("--namespace", o->name_space, "Namespace of the pipeline's topics (default /)");
  report->add_option("--timeout", o->timeout, "Give up after this many seconds (0 = never, default)");
  report->add_option("--grace", o->grace,
                     "Seconds to wait after stream_end for the last plans (default 30)");
  report->add_option("--settle", o->settle,
                     "Seconds without new features before a finished stream counts as complete "
                     "(default 1: stream_end can overtake the last segments)");
  report->add_option("--domain", o->domain, "ROS_DOMAIN_ID (default: inherited)");
  report->add_option("--truth", o->truth,
                     "Recording tree (afford simulate OUT) whose annotations are the truth, each "
                     "segment labeled from its frames (for the RGB-D path, whose features carry none)");
  report->callback([o] {
    afford::cli::guarded([&] {
      const int code = run(*o);
      if (code != 0) throw afford::cli::ExitError{code, ""};
    });
  });
}

AFFORD_REGISTER_VERB("assist", add_assist);

}  // namespace assist_report_verb
