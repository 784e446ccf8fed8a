// What the recorded-stream tests share: `afford bag record` as a child process stopped with
// SIGINT, `afford bag play` run to its end, a subscriber of the pipeline's outputs (labels,
// activity, assist) that keeps every message of every video in arrival order, the message-for-
// message comparison of two such runs, and a look into a bag's messages with afford_bag's reader.
// The launch helpers, the cheap real-features model and the process runners are
// test/pipeline's (pipeline_support.hpp).
#pragma once

#include <afford_msgs/msg/ActivityEstimate.h>
#include <afford_msgs/msg/ActivityEstimatePubSubTypes.h>
#include <afford_msgs/msg/AssistiveTask.h>
#include <afford_msgs/msg/AssistiveTaskPubSubTypes.h>
#include <afford_msgs/msg/LabelUpdate.h>
#include <afford_msgs/msg/LabelUpdatePubSubTypes.h>
#include <afford_msgs/msg/SegmentFeatures.h>
#include <afford_msgs/msg/SegmentFeaturesPubSubTypes.h>

#include <atomic>
#include <map>
#include <mutex>
#include <set>

#include "afford_bag/bag_reader.hpp"
#include "afford_bag_transport/player.hpp"
#include "afford_components/segment_messages.hpp"
#include "afford_mrf/labeling.hpp"
#include "afford_runtime/node.hpp"
#include "pipeline_support.hpp"

namespace afford::recorded_streams_testing {

using namespace afford::pipeline_testing;

// `base` with this process's id: a run's names never meet the endpoints that a run just before
// may have left in discovery (a participant that went without saying so stays there for its
// lease). In back-to-back runs a stages' lifecycle manager once failed its first change_state,
// likely sent to such a container of the same name.
inline std::string unique_ns(const std::string& base) { return base + "_" + std::to_string(getpid()); }

// `afford bag record TOPICS -o BAG` in ROS domain `domain` (the bag verbs take ROS_DOMAIN_ID).
inline std::unique_ptr<ChildProcess> start_recorder(const fs::path& bag, const std::vector<std::string>& topics, int domain) {
  setenv("ROS_DOMAIN_ID", std::to_string(domain).c_str(), 1);
  std::vector<std::string> argv{AFFORD_BIN, "bag", "record"};
  argv.insert(argv.end(), topics.begin(), topics.end());
  argv.insert(argv.end(), {"-o", bag.string(), "--polling-interval", "50"});
  return std::make_unique<ChildProcess>(argv, "record_" + bag.filename().string());
}

// `afford bag play BAG ARGS...` in ROS domain `domain`, to its end; the exit status, its output
// in `output`.
inline int play(const fs::path& bag, const std::vector<std::string>& args, int domain, std::string& output) {
  setenv("ROS_DOMAIN_ID", std::to_string(domain).c_str(), 1);
  std::vector<std::string> argv{AFFORD_BIN, "bag", "play", bag.string()};
  argv.insert(argv.end(), args.begin(), args.end());
  static std::atomic<int> plays{0};  // plays may run at once: each its own log
  const fs::path log = fs::temp_directory_path() /
                       ("afford_recorded_play_" + std::to_string(getpid()) + "_" + std::to_string(++plays) + ".log");
  const int rc = run(argv, log);
  output = slurp(log);
  fs::remove(log);
  return rc;
}

// afford_bag_transport's Player in this process, on its own participant (raw CDR writers cannot
// share one with this process's typed readers), kept until destroyed: the way to play "as fast as
// it goes" without losing the tail and without a bound on how long the readers may take. A
// reliable writer that goes with samples its slower reader has not yet acknowledged takes them
// along: before `afford bag play` waited for acknowledgements (--wait-for-all-acked), played by
// the CLI at rate 0 the real-features stages once got 6 of 17 segments and the RGB-D stages lost
// 8 to 12 of the second video's 17 segments.
class InProcessPlayer {
 public:
  explicit InProcessPlayer(int domain) {
    runtime::Context::Options co;
    co.domain_id = domain;
    session_.ctx = runtime::Context::create(co);
    session_.node = std::make_shared<runtime::Node>(session_.ctx, "recorded_streams_player");
  }
  // Plays `bag` to its end. First waits until this participant knows `readers` (DDS topic ->
  // how many): --wait-for-subscribers waits for one reader of each topic, and a sample written
  // before a second reader has matched is lost to it; writers made then match them at once. Then
  // starts paused and resumes a second later, so that the readers' side matches the new writers.
  bag_transport::PlayStats play(const fs::path& bag, bag_transport::PlayOptions o,
                                const std::map<std::string, std::size_t>& readers) {
    EXPECT_TRUE(wait_until([&] {
      for (const auto& [topic, n] : readers)
        if (session_.ctx->graph().count(topic, false) < n) return false;
      return true;
    }, 20s)) << "the readers of the played topics were not all discovered";
    o.start_paused = true;
    player_ = std::make_unique<bag_transport::Player>(session_, bag, o);
    std::thread resume([this] {
      std::this_thread::sleep_for(1s);
      player_->resume();
    });
    const auto stats = player_->play();
    resume.join();
    return stats;
  }

 private:
  introspection::Session session_;
  std::unique_ptr<bag_transport::Player> player_;
};

// The CLI's summary line for these statistics ("played N messages[, M refused]").
inline std::string describe(const bag_transport::PlayStats& s) {
  return "played " + std::to_string(s.published) + " messages" +
         (s.refused ? ", " + std::to_string(s.refused) + " refused" : "");
}

// A QoS override file for `afford bag play` (--qos-profile-overrides-path): every named topic
// reliable, volatile, keep_all, as the pipeline's sources offer them. The player's default for a
// recorded reliable topic is rosbag2's keep_last(10), which lets a writer that plays faster than
// the reader takes overwrite samples the reader has not acknowledged.
inline fs::path keep_all_overrides(const fs::path& file, const std::vector<std::string>& topics) {
  std::ofstream out(file);
  for (const auto& t : topics) out << t << ": {history: keep_all, reliability: reliable, durability: volatile}\n";
  return file;
}

// Per topic, the CDR payloads of a bag in its order (afford_bag's reader, not the DDS side).
inline std::map<std::string, std::vector<std::vector<uint8_t>>> bag_messages(const fs::path& bag,
                                                                            std::vector<std::string>* problems = nullptr) {
  afford::bag::BagReader reader(bag);
  std::map<std::string, std::vector<std::vector<uint8_t>>> out;
  afford::bag::BagMessage m;
  while (reader.read_next(m)) out[m.topic].push_back(m.data);
  if (problems) *problems = reader.problems();
  return out;
}

// One CDR payload (encapsulation header included) decoded with the generated type support.
template <class PubSubType, class T>
bool decode(const std::vector<uint8_t>& cdr, T& out) {
  PubSubType type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<uint32_t>(cdr.size()));
  std::copy(cdr.begin(), cdr.end(), payload.data);
  payload.length = static_cast<uint32_t>(cdr.size());
  return type.deserialize(&payload, &out);
}

// Every output of the pipeline under one namespace, per video in arrival order (one writer per
// topic, reliable: the order is the stage's). Subscriptions are made at construction.
class PipelineOutputs {
 public:
  struct Video {
    std::vector<afford_msgs::msg::LabelUpdate> labels;
    std::vector<afford_msgs::msg::ActivityEstimate> activity;
    std::vector<afford_msgs::msg::AssistiveTask> plans;
    bool final_labels() const { return !labels.empty() && labels.back().is_final(); }
    bool final_activity() const { return !activity.empty() && activity.back().is_final(); }
    bool final_plan() const { return !plans.empty() && plans.back().is_final(); }
    bool complete() const { return final_labels() && final_activity() && final_plan(); }
  };

  PipelineOutputs(runtime::Node& node, const std::string& ns) {
    runtime::SubscriptionOptions so;
    so.on_listener_thread = true;
    const auto qos = runtime::QoS().keep_all().reliable();
    labels_ = node.create_subscription<afford_msgs::msg::LabelUpdate>(
        ns + "/labels", qos, std::function<void(const afford_msgs::msg::LabelUpdate&)>([this](const auto& m) {
          std::lock_guard<std::mutex> lock(m_);
          videos_[m.video_id()].labels.push_back(m);
        }), so);
    activity_ = node.create_subscription<afford_msgs::msg::ActivityEstimate>(
        ns + "/activity", qos, std::function<void(const afford_msgs::msg::ActivityEstimate&)>([this](const auto& m) {
          std::lock_guard<std::mutex> lock(m_);
          videos_[m.video_id()].activity.push_back(m);
        }), so);
    plans_ = node.create_subscription<afford_msgs::msg::AssistiveTask>(
        ns + "/assist", qos, std::function<void(const afford_msgs::msg::AssistiveTask&)>([this](const auto& m) {
          std::lock_guard<std::mutex> lock(m_);
          videos_[m.video_id()].plans.push_back(m);
        }), so);
  }
  // The three writers of the pipeline's stages are matched (its outputs will reach us).
  bool matched() const {
    return labels_->publisher_count() > 0 && activity_->publisher_count() > 0 && plans_->publisher_count() > 0;
  }
  // Every video in `ids` has its final labels, activity and plan.
  bool complete(const std::vector<std::string>& ids) {
    std::lock_guard<std::mutex> lock(m_);
    for (const auto& id : ids)
      if (!videos_.count(id) || !videos_.at(id).complete()) return false;
    return true;
  }
  std::map<std::string, Video> videos() {
    std::lock_guard<std::mutex> lock(m_);
    return videos_;
  }
  std::string progress(const std::vector<std::string>& ids) {
    std::lock_guard<std::mutex> lock(m_);
    std::ostringstream s;
    for (const auto& id : ids) {
      const auto at = videos_.find(id);
      s << id << ": ";
      if (at == videos_.end()) s << "nothing; ";
      else s << at->second.labels.size() << " labels" << (at->second.final_labels() ? " (final)" : "") << ", "
             << at->second.activity.size() << " activity" << (at->second.final_activity() ? " (final)" : "") << ", "
             << at->second.plans.size() << " plans" << (at->second.final_plan() ? " (final)" : "") << "; ";
    }
    return s.str();
  }

 private:
  std::mutex m_;
  std::map<std::string, Video> videos_;
  std::shared_ptr<runtime::Subscription<afford_msgs::msg::LabelUpdate>> labels_;
  std::shared_ptr<runtime::Subscription<afford_msgs::msg::ActivityEstimate>> activity_;
  std::shared_ptr<runtime::Subscription<afford_msgs::msg::AssistiveTask>> plans_;
};

// Every segment-features message on `topic`, in arrival order (the live run's, to compare with the
// bag's: the recorder must have written exactly what was published).
class FeaturesCollector {
 public:
  FeaturesCollector(runtime::Node& node, const std::string& topic) {
    runtime::SubscriptionOptions so;
    so.on_listener_thread = true;
    sub_ = node.create_subscription<afford_msgs::msg::SegmentFeatures>(
        topic, runtime::QoS().keep_all().reliable(),
        std::function<void(const afford_msgs::msg::SegmentFeatures&)>([this](const auto& f) {
          std::lock_guard<std::mutex> lock(m_);
          got_.push_back(f);
        }), so);
  }
  std::vector<afford_msgs::msg::SegmentFeatures> got() {
    std::lock_guard<std::mutex> lock(m_);
    return got_;
  }

 private:
  std::mutex m_;
  std::vector<afford_msgs::msg::SegmentFeatures> got_;
  std::shared_ptr<runtime::Subscription<afford_msgs::msg::SegmentFeatures>> sub_;
};

// A label update without what is measured rather than computed (its wall times): everything else
// (stamps included: they are the triggering segment's) must be the same when the inputs are.
inline afford_msgs::msg::LabelUpdate without_timings(afford_msgs::msg::LabelUpdate u) {
  u.inference_ms(0);
  u.latency_ms(0);
  return u;
}

// Two runs of the same inputs, message for message: per video, the same sequence of label
// updates, activity estimates and plans (every field but the label updates' wall times).
inline void expect_same_outputs(const std::map<std::string, PipelineOutputs::Video>& want,
                                const std::map<std::string, PipelineOutputs::Video>& got,
                                const std::vector<std::string>& ids, const std::string& what) {
  for (const auto& id : ids) {
    ASSERT_TRUE(want.count(id)) << what << ": the reference run has nothing of video " << id;
    ASSERT_TRUE(got.count(id)) << what << ": nothing of video " << id;
    const auto& w = want.at(id);
    const auto& g = got.at(id);
    ASSERT_EQ(g.labels.size(), w.labels.size()) << what << ": label updates of " << id;
    for (std::size_t k = 0; k < w.labels.size(); ++k)
      EXPECT_TRUE(without_timings(g.labels[k]) == without_timings(w.labels[k]))
          << what << ": video " << id << " label update " << k + 1 << " (segment " << g.labels[k].new_segment()
          << " against " << w.labels[k].new_segment() << ") differs";
    ASSERT_EQ(g.activity.size(), w.activity.size()) << what << ": activity estimates of " << id;
    for (std::size_t k = 0; k < w.activity.size(); ++k)
      EXPECT_TRUE(g.activity[k] == w.activity[k]) << what << ": video " << id << " activity estimate " << k + 1
                                                  << " (activity " << int(g.activity[k].activity()) << " against "
                                                  << int(w.activity[k].activity()) << ") differs";
    ASSERT_EQ(g.plans.size(), w.plans.size()) << what << ": plans of " << id;
    for (std::size_t k = 0; k < w.plans.size(); ++k)
      EXPECT_TRUE(g.plans[k] == w.plans[k]) << what << ": video " << id << " plan " << k + 1 << " (task "
                                            << int(g.plans[k].task()) << " '" << g.plans[k].reason() << "' against "
                                            << int(w.plans[k].task()) << " '" << w.plans[k].reason() << "') differs";
  }
}

// Per segment (0-based), the labels a video's updates leave: the latest of each segment, as
// offline labeling numbers them (afford_components::label_from_wire).
inline mrf::Labeling held_labels(const PipelineOutputs::Video& v) {
  mrf::Labeling h;
  for (const auto& u : v.labels) {
    h.sub_activity.resize(u.segments_observed(), -2);
    h.affordance.resize(u.segments_observed());
    for (const auto& s : u.segments()) {
      const auto k = s.segment().index() - 1;
      if (k >= h.sub_activity.size()) continue;  // leaves the sizes unequal: the comparison fails
      h.sub_activity[k] = afford_components::label_from_wire(s.sub_activity());
      h.affordance[k].clear();
      for (const auto& o : s.objects()) h.affordance[k].push_back(afford_components::label_from_wire(o.affordance()));
    }
  }
  return h;
}

// The player's summary line ("played N messages[, M refused]") of its output, or "".
inline std::string played_line(const std::string& output) {
  const auto at = output.rfind("played ");
  return at == std::string::npos ? "" : output.substr(at, output.find('\n', at) - at);
}

// Seconds since `t0`.
inline double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

inline std::string video_list(const std::vector<std::string>& ids) {
  std::string s = "[";
  for (const auto& v : ids) s += (s.size() > 1 ? ", '" : "'") + v + "'";
  return s + "]";
}

}  // namespace afford::recorded_streams_testing
