#include "afford_components/segmentation.hpp"

#include <afford_msgs/msg/SkeletonPubSubTypes.h>
#include <afford_msgs/msg/TemporalSegmentPubSubTypes.h>

#include "afford_components/recording_messages.hpp"
#include "afford_composition/component.hpp"

namespace afford_components {

using afford::runtime::QoS;
namespace seg = afford::segmentation;

Segmentation::Segmentation(std::shared_ptr<afford::runtime::Context> ctx, const afford::runtime::NodeOptions& o)
    : PipelineComponent(std::move(ctx), "segmentation", o) {
  declare_parameter<std::string>("method", "graph");
  declare_parameter<int64_t>("graph_method", 1);
  declare_parameter<double>("k", 500.0);
  declare_parameter<std::string>("filter", "median");
  declare_parameter<std::string>("distance", "euclidean");
  declare_parameter<bool>("drop_last_frame", false);
  declare_parameter<bool>("float_weights", false);
  declare_parameter<int64_t>("max_segment_length", 50);
  declare_parameter<int64_t>("uniform_size", 20);
  declare_parameter<int64_t>("uniform_offset", 0);
  declare_parameter<int64_t>("min_length", 4);
  declare_parameter<int64_t>("max_lookahead", 300);
  pub_ = create_lifecycle_publisher<afford_msgs::msg::TemporalSegment>("segments", QoS().keep_all().reliable());
}

SegmentationCounts Segmentation::counts() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return counts_;
}

Segmentation::CallbackReturn Segmentation::on_configure(const State&) {
  seg::OnlineOptions o;
  const auto method = get_parameter_as<std::string>("method");
  const auto filter = get_parameter_as<std::string>("filter");
  const auto distance = get_parameter_as<std::string>("distance");
  if (method != "graph" && method != "uniform") return refuse("method '" + method + "': graph or uniform");
  o.graph = method == "graph";
  auto& g = o.graph_options;
  g.method = static_cast<int>(get_parameter_as<int64_t>("graph_method"));
  g.k = get_parameter_as<double>("k");
  if (filter == "median") g.filter = seg::Filter::Median;
  else if (filter == "none") g.filter = seg::Filter::None;
  else if (filter == "sequential_minimum") g.filter = seg::Filter::SequentialMinimum;
  else return refuse("filter '" + filter + "': median, none or sequential_minimum");
  if (distance == "euclidean") g.distance = seg::Distance::Euclidean;
  else if (distance == "squared") g.distance = seg::Distance::Squared;
  else return refuse("distance '" + distance + "': euclidean or squared");
  g.drop_last_frame = get_parameter_as<bool>("drop_last_frame");
  g.float_weights = get_parameter_as<bool>("float_weights");
  g.max_segment_length = static_cast<int>(get_parameter_as<int64_t>("max_segment_length"));
  o.uniform_size = static_cast<int>(get_parameter_as<int64_t>("uniform_size"));
  o.uniform_offset = static_cast<int>(get_parameter_as<int64_t>("uniform_offset"));
  o.min_length = static_cast<int>(get_parameter_as<int64_t>("min_length"));
  o.max_lookahead = static_cast<int>(get_parameter_as<int64_t>("max_lookahead"));
  try {
    seg::OnlineSegmenter check(o);   // refuses what offline refuses
  } catch (const std::exception& e) {
    return refuse(std::string("bad segmentation parameters: ") + e.what());
  }
  options_ = o;
  name_ = seg::segmentation_name(o);
  get_logger().info("online segmentation " + name_ + ", look-ahead bound " + std::to_string(o.max_lookahead) + " frames");
  return CallbackReturn::SUCCESS;
}

Segmentation::CallbackReturn Segmentation::on_activate(const State&) {
  // Subscribed only while Active: a source waiting for subscribers starts only when segments
  // will be made.
  subscribe_while_active<afford_msgs::msg::Skeleton>(
      "skeleton", QoS().keep_all().reliable(), [this](const afford_msgs::msg::Skeleton& m) { on_skeleton(m); });
  subscribe_while_active<afford_msgs::msg::TemporalSegment>(
      "video_end", QoS().keep_all().reliable(), [this](const afford_msgs::msg::TemporalSegment& m) { on_video_end(m); });
  return CallbackReturn::SUCCESS;
}

Segmentation::CallbackReturn Segmentation::on_cleanup(const State&) {
  std::lock_guard<std::mutex> lock(mutex_);
  videos_.clear();
  early_ends_.clear();
  finished_.clear();
  counts_ = {};
  return CallbackReturn::SUCCESS;
}

void Segmentation::on_skeleton(const afford_msgs::msg::Skeleton& m) {
  std::lock_guard<std::mutex> lock(mutex_);
  const std::string where = "video '" + m.video_id() + "' frame " + std::to_string(m.frame());
  if (!active()) {
    ++counts_.inactive;
    return;
  }
  if (m.video_id().empty()) return count_drop(counts_.dropped, "malformed", where + ": empty video id");
  if (finished_.count(m.video_id())) return count_drop(counts_.dropped, "after_end", where + ": the video is already finished");
  afford::raw::SkeletonFrame frame;
  try {
    frame = from_message(m);
  } catch (const std::exception& e) {
    return count_drop(counts_.dropped, "malformed", where + ": " + e.what());
  }
  auto it = videos_.find(m.video_id());
  if (it == videos_.end()) {
    it = videos_.emplace(m.video_id(), Video{seg::OnlineSegmenter(options_), {}, {}, 0}).first;
    if (const auto e = early_ends_.find(m.video_id()); e != early_ends_.end()) {
      it->second.end_frame = e->second;
      early_ends_.erase(e);
    }
  }
  auto& v = it->second;
  std::vector<seg::OnlineSegment> out;
  try {
    out = v.segmenter.push(frame);
  } catch (const std::exception& e) {
    return count_drop(counts_.dropped, "out_of_order", where + ": " + e.what());
  }
  ++counts_.frames;
  v.last_seen = counts_.frames;
  v.stamps[frame.frame] = {m.header().stamp(), m.header().frame_id()};
  publish(m.video_id(), v, out);
  if (v.end_frame && frame.frame >= static_cast<int>(*v.end_frame)) finish(m.video_id());
  finish_forgotten(m.video_id());
}

void Segmentation::on_video_end(const afford_msgs::msg::TemporalSegment& m) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (finished_.count(m.video_id())) return;
  const auto it = videos_.find(m.video_id());
  if (it == videos_.end()) {
    early_ends_[m.video_id()] = m.end_frame();   // its frames are still on their way
    return;
  }
  it->second.end_frame = m.end_frame();
  if (it->second.segmenter.last_frame() >= static_cast<int>(m.end_frame())) finish(m.video_id());
}

void Segmentation::finish(const std::string& id) {
  auto& v = videos_.at(id);
  const auto out = v.segmenter.finish();
  publish(id, v, out);
  counts_.forced_cuts += static_cast<std::size_t>(v.segmenter.forced_cuts());
  if (v.segmenter.forced_cuts() > 0)
    get_logger().warn("video " + id + ": " + std::to_string(v.segmenter.forced_cuts()) +
                      " cuts forced by the look-ahead bound (its segments may differ from offline)");
  ++counts_.videos_finished;
  get_logger().info("video " + id + ": " + std::to_string(v.segmenter.frames()) + " frames segmented");
  finished_.insert(id);
  videos_.erase(id);
}

void Segmentation::finish_forgotten(const std::string& playing) {
  if (options_.max_lookahead <= 0) return;
  std::vector<std::string> forgotten;
  for (const auto& [id, v] : videos_)
    if (id != playing && counts_.frames - v.last_seen > static_cast<std::size_t>(options_.max_lookahead)) forgotten.push_back(id);
  for (const auto& id : forgotten) {
    get_logger().warn("video " + id + ": no video_end and " + std::to_string(options_.max_lookahead) +
                      " frames of other videos since its last frame: finished as it stands");
    ++counts_.videos_without_end;
    finish(id);
  }
}

void Segmentation::publish(const std::string& id, Video& v, const std::vector<seg::OnlineSegment>& segments) {
  for (const auto& s : segments) {
    afford_msgs::msg::TemporalSegment m;
    const auto stamp = v.stamps.find(s.frames.back());
    if (stamp != v.stamps.end()) m.header(make_header(stamp->second.first, stamp->second.second));
    m.video_id(id);
    m.segmentation(name_);
    m.index(static_cast<uint32_t>(s.index));
    m.start_frame(static_cast<uint32_t>(s.frames.front()));
    m.end_frame(static_cast<uint32_t>(s.frames.back()));
    for (int f : s.sampled) m.sampled_frames().push_back(static_cast<uint32_t>(f));
    m.last_in_video(s.last_in_video);
    pub_->publish(m);
    ++counts_.segments;
    v.stamps.erase(v.stamps.begin(), v.stamps.upper_bound(s.frames.back()));
  }
}

}  // namespace afford_components

AFFORD_COMPONENT_REGISTER_NODE(afford_components::Segmentation)
