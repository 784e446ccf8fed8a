#include "afford_components/features.hpp"

#include <afford_msgs/msg/ObjectTrackArrayPubSubTypes.h>
#include <afford_msgs/msg/SegmentFeaturesPubSubTypes.h>
#include <afford_msgs/msg/SkeletonPubSubTypes.h>
#include <afford_msgs/msg/TemporalSegmentPubSubTypes.h>

#include <algorithm>
#include <filesystem>

#include "afford_components/segment_messages.hpp"
#include "afford_composition/component.hpp"
#include "afford_dataset/body_units.hpp"
#include "afford_dataset/hand_frame.hpp"
#include "afford_learning/model/model_folder.hpp"
#include "afford_raw/global_transform.hpp"

namespace afford_components {

namespace fs = std::filesystem;
namespace ft = afford::features;
using afford::runtime::QoS;

Features::Features(std::shared_ptr<afford::runtime::Context> ctx, const afford::runtime::NodeOptions& o)
    : PipelineComponent(std::move(ctx), "features", o) {
  declare_parameter<std::string>("stumps_folder", "");
  declare_parameter<std::string>("calibration_folder", "");
  declare_parameter<int64_t>("max_video_frames", 54000);
  declare_parameter<bool>("canonical_hand", ft::FeatureOptions{}.canonical_hand);
  declare_parameter<bool>("canonical_body", ft::FeatureOptions{}.canonical_body);
  pub_ = create_lifecycle_publisher<afford_msgs::msg::SegmentFeatures>("features", QoS().keep_all().reliable());
}

FeaturesCounts Features::counts() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return counts_;
}

Features::CallbackReturn Features::on_configure(const State&) {
  const fs::path stumps = get_parameter_as<std::string>("stumps_folder");
  const fs::path calibration = get_parameter_as<std::string>("calibration_folder");
  max_video_frames_ = get_parameter_as<int64_t>("max_video_frames");
  try {
    options_.canonical_hand = get_parameter_as<bool>("canonical_hand");
    options_.canonical_body = get_parameter_as<bool>("canonical_body");
    if (stumps.empty()) throw std::invalid_argument("stumps_folder is not set (the binStumps*.txt beside the model)");
    stumps_ = ft::read_bin_stumps(stumps);
    layout_ = {};
    // The thresholds say how many raw features each block has; they must fit the layout's bits.
    layout_.sub_activity_node = static_cast<int>(stumps_.skeleton.size()) * ft::kBins;
    const auto check = [&](std::size_t rows, int bits, const std::string& block) {
      if (static_cast<int>(rows) * ft::kBins != bits)
        throw std::invalid_argument(stumps.string() + ": " + std::to_string(rows) + " " + block + " thresholds, the layout has " +
                                    std::to_string(bits / ft::kBins));
    };
    check(stumps_.object.size(), layout_.object_node, "object");
    check(stumps_.object_object.size(), layout_.object_object, "object-object");
    check(stumps_.object_skeleton.size(), layout_.object_sub_activity, "object-sub-activity");
    check(stumps_.temporal_object.size(), layout_.temporal_object, "temporal object");
    check(stumps_.temporal_skeleton.size(), layout_.temporal_sub_activity, "temporal sub-activity");
    if (stumps_.skeleton.size() != static_cast<std::size_t>(ft::kSkeletonRaw) &&
        stumps_.skeleton.size() != static_cast<std::size_t>(ft::kSkeletonRawWithPose))
      throw std::invalid_argument(stumps.string() + ": " + std::to_string(stumps_.skeleton.size()) + " sub-activity thresholds, expected " +
                                  std::to_string(ft::kSkeletonRaw) + " or " + std::to_string(ft::kSkeletonRawWithPose));
    check_recorded_frame(stumps);
    transforms_.clear();
    if (!calibration.empty()) transforms_ = afford::raw::read_global_transforms(calibration);
  } catch (const std::exception& e) {
    return refuse(std::string("cannot configure the features: ") + e.what());
  }
  get_logger().info("features with the thresholds of " + stumps.string() + ", " + std::to_string(transforms_.size()) +
                    " calibrated videos");
  return CallbackReturn::SUCCESS;
}

void Features::check_recorded_frame(const fs::path& stumps) const {
  // What the thresholds were computed in: a model folder's manifest (loaded, with its checksums,
  // once), or a features folder's hand_frame.txt and body_units.txt. Unknown refuses nothing.
  const bool model_folder = fs::exists(stumps / afford::learning::kManifestFile);
  std::optional<bool> hand, body;
  if (model_folder) {
    const auto folder = afford::learning::load_model_folder(stumps);
    hand = afford::learning::canonical_hand(folder);
    body = afford::learning::canonical_body(folder);
  } else {
    hand = afford::dataset::read_hand_frame(stumps);
    body = afford::dataset::read_body_units(stumps);
  }
  const auto check = [&](const char* parameter, std::optional<bool> recorded, bool computed,
                         std::string (*meaning)(std::optional<bool>), const char* other) {
    if (!recorded || *recorded == computed) return;
    const std::string word = parameter;
    throw std::invalid_argument(
        stumps.string() + ": its " + (model_folder ? "model was trained on" : "thresholds are of") + " features with " +
        word + ": " + afford::dataset::hand_frame_word(recorded) + " (" + meaning(recorded) + "), this component would compute " +
        word + ": " + afford::dataset::hand_frame_word(computed) + " (" + meaning(computed) + "); set the parameter " + word +
        " to " + (*recorded ? "true" : "false") + " or use a model of " + other);
  };
  check("canonical_hand", hand, options_.canonical_hand, afford::dataset::hand_frame_meaning, "this frame");
  check("canonical_body", body, options_.canonical_body, afford::dataset::body_units_meaning, "these units");
}

Features::CallbackReturn Features::on_activate(const State&) {
  const auto qos = QoS().keep_all().reliable();
  subscribe_while_active<afford_msgs::msg::Skeleton>(
      "skeleton", qos, [this](const afford_msgs::msg::Skeleton& m) { on_skeleton(m); });
  subscribe_while_active<afford_msgs::msg::ObjectTrackArray>(
      "object_tracks", qos, [this](const afford_msgs::msg::ObjectTrackArray& m) { on_tracks(m); });
  subscribe_while_active<afford_msgs::msg::TemporalSegment>(
      "segments", qos, [this](const afford_msgs::msg::TemporalSegment& m) { on_segment(m); });
  subscribe_while_active<afford_msgs::msg::TemporalSegment>(
      "video_end", qos, [this](const afford_msgs::msg::TemporalSegment& m) { on_video_end(m); });
  return CallbackReturn::SUCCESS;
}

Features::CallbackReturn Features::on_cleanup(const State&) {
  std::lock_guard<std::mutex> lock(mutex_);
  videos_.clear();
  finished_.clear();
  counts_ = {};
  return CallbackReturn::SUCCESS;
}

void Features::on_skeleton(const afford_msgs::msg::Skeleton& m) {
  std::lock_guard<std::mutex> lock(mutex_);
  const std::string where = "skeleton of video '" + m.video_id() + "' frame " + std::to_string(m.frame());
  if (m.video_id().empty()) return count_drop(counts_.dropped, "malformed", where + ": empty video id");
  if (finished_.count(m.video_id())) return count_drop(counts_.dropped, "after_end", where + ": the video is over");
  afford::raw::SkeletonFrame f;
  try {
    f = from_message(m);
  } catch (const std::exception& e) {
    return count_drop(counts_.dropped, "malformed", where + ": " + e.what());
  }
  auto& v = video(m.video_id());
  end_earlier_videos(v, false);
  v.skeletons[f.frame] = f;
  pair_frames(m.video_id(), v);
}

void Features::on_tracks(const afford_msgs::msg::ObjectTrackArray& m) {
  std::lock_guard<std::mutex> lock(mutex_);
  const std::string where = "tracks of video '" + m.video_id() + "' frame " + std::to_string(m.frame());
  if (m.video_id().empty()) return count_drop(counts_.dropped, "malformed", where + ": empty video id");
  if (finished_.count(m.video_id())) return count_drop(counts_.dropped, "after_end", where + ": the video is over");
  std::vector<TrackedObject> objects;
  try {
    objects = from_message(m);
  } catch (const std::exception& e) {
    return count_drop(counts_.dropped, "malformed", where + ": " + e.what());
  }
  std::sort(objects.begin(), objects.end(), [](const auto& a, const auto& b) { return a.slot < b.slot; });
  for (std::size_t k = 0; k < objects.size(); ++k)
    if (objects[k].slot != static_cast<int>(k) + 1)
      return count_drop(counts_.dropped, "malformed", where + ": track ids must be the object slots 1.." + std::to_string(objects.size()));
  auto& v = video(m.video_id());
  end_earlier_videos(v, true);
  v.tracks[static_cast<int>(m.frame())] = std::move(objects);
  pair_frames(m.video_id(), v);
}

Features::Video& Features::video(const std::string& id) {
  auto [it, added] = videos_.try_emplace(id);
  if (added) it->second.arrival = arrivals_++;
  return it->second;
}

void Features::end_earlier_videos(const Video& current, bool from_tracks) {
  // Frames of another video end the videos before it. The skeleton runs ahead of the tracks (the
  // tracker holds frames back until they are final), so a skeleton ends only a video whose end
  // no video_end said: one with an end frame waits for its last tracks, or for the tracks of the
  // next video (each topic comes in frame order: its own will not come any more).
  std::vector<std::string> over;
  for (const auto& [id, v] : videos_)
    if (v.arrival < current.arrival && !v.over && (from_tracks || !v.end_frame)) over.push_back(id);
  for (const auto& id : over) {
    const auto it = videos_.find(id);
    if (it == videos_.end()) continue;   // finished by an earlier one's last segment
    it->second.over = true;
    compute_ready(id, it->second);
  }
}

void Features::pair_frames(const std::string& id, Video& v) {
  // Each topic arrives in frame order, so a frame older than the other topic's oldest waiting one
  // has lost its partner for good.
  while (!v.skeletons.empty() && !v.tracks.empty()) {
    auto s = v.skeletons.begin();
    auto t = v.tracks.begin();
    const std::string where = "video " + id + " frame ";
    if (s->first < t->first) {
      count_drop(counts_.dropped, "unpaired", where + std::to_string(s->first) + ": skeleton without object tracks");
      v.skeletons.erase(s);
      continue;
    }
    if (t->first < s->first) {
      count_drop(counts_.dropped, "unpaired", where + std::to_string(t->first) + ": object tracks without skeleton");
      v.tracks.erase(t);
      continue;
    }
    const int frame = s->first;
    std::vector<afford::raw::ObjectFrame> boxes;
    std::vector<afford::raw::ObjectCentroid> centroids;
    for (const auto& o : t->second) {
      boxes.push_back(o.box);
      centroids.push_back(o.centroid);
    }
    try {
      if (!v.features) {
        const auto tr = transforms_.find(id);
        if (tr == transforms_.end() && !transforms_.empty())
          get_logger().warn("video " + id + ": no global transform in the calibration folder: identity");
        Eigen::Matrix4d transform = Eigen::Matrix4d::Identity();
        if (tr != transforms_.end()) transform = tr->second;
        v.features.emplace(id, static_cast<int>(boxes.size()), transform, stumps_, options_);
        for (const auto& o : t->second) v.object_types.push_back(o.type);
        v.done.id = id;
        v.done.num_objects = static_cast<int>(boxes.size());
      }
      if (static_cast<int>(boxes.size()) > layout_.max_objects)
        throw std::invalid_argument(std::to_string(boxes.size()) + " objects, the layout holds " + std::to_string(layout_.max_objects));
      if (v.features->frames() >= max_video_frames_)
        throw std::length_error("more than max_video_frames " + std::to_string(max_video_frames_) + " frames");
      v.features->add_frame(s->second, boxes, centroids);
      v.last_paired = frame;
      ++counts_.frames;
    } catch (const std::length_error& e) {
      count_drop(counts_.dropped, "too_long", where + std::to_string(frame) + ": " + e.what());
    } catch (const std::exception& e) {
      count_drop(counts_.dropped, "malformed", where + std::to_string(frame) + ": " + e.what());
    }
    v.skeletons.erase(s);
    v.tracks.erase(t);
  }
  if (v.end_frame && v.last_paired >= *v.end_frame) v.over = true;
  compute_ready(id, v);
}

void Features::on_video_end(const afford_msgs::msg::TemporalSegment& m) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (finished_.count(m.video_id())) return;
  auto& v = video(m.video_id());
  v.end_frame = static_cast<int>(m.end_frame());
  if (v.last_paired >= *v.end_frame) v.over = true;
  compute_ready(m.video_id(), v);
}

void Features::on_segment(const afford_msgs::msg::TemporalSegment& m) {
  std::lock_guard<std::mutex> lock(mutex_);
  const std::string where = "segment " + std::to_string(m.index()) + " of video '" + m.video_id() + "'";
  if (m.video_id().empty()) return count_drop(counts_.dropped, "malformed", where + ": empty video id");
  if (finished_.count(m.video_id())) return count_drop(counts_.dropped, "after_end", where + ": the video's last segment is done");
  if (m.sampled_frames().empty()) return count_drop(counts_.dropped, "malformed", where + ": no sampled frame");
  auto& v = video(m.video_id());
  const uint32_t expected = v.next_index + static_cast<uint32_t>(v.segments.size());
  if (m.index() != expected) return count_drop(counts_.dropped, "out_of_order", where + ": expected segment " + std::to_string(expected));
  v.segments.push_back(m);
  compute_ready(m.video_id(), v);
}

void Features::compute_ready(const std::string& id, Video& v) {
  while (!v.segments.empty() && v.features) {
    const auto& m = v.segments.front();
    const std::vector<int> sampled(m.sampled_frames().begin(), m.sampled_frames().end());
    const bool arrived = v.features->has_frames(sampled);
    // The occlusion features cover the whole video: its last segment waits for every frame.
    if (!arrived || (m.last_in_video() && !v.over)) {
      if (!arrived && v.last_paired > sampled.back()) {
        count_drop(counts_.dropped, "frames_missing", "segment " + std::to_string(m.index()) + " of video " + id + ": a sampled frame never arrived");
        ++v.next_index;
        v.segments.pop_front();
        continue;
      }
      return;
    }
    std::optional<afford_msgs::msg::SegmentFeatures> message;
    try {
      auto out = v.features->next_segment(sampled);
      v.done.segments.push_back(std::move(out.segment));
      if (out.link) v.done.temporal.push_back(std::move(*out.link));
      else if (!v.done.temporal.empty() || v.done.segments.size() > 1)
        throw std::logic_error("a later segment without its temporal link");
      if (m.last_in_video()) v.done.occlusion = v.features->occlusion();
      afford::streaming::PlannedSegment planned;
      planned.index = static_cast<int>(v.done.segments.size()) - 1;
      planned.start_frame = static_cast<int>(m.start_frame());
      planned.end_frame = static_cast<int>(m.end_frame());
      planned.frames_known = true;
      planned.last_in_video = m.last_in_video();
      SegmentContext context;
      context.segmentation = m.segmentation();
      context.object_types = v.object_types;
      context.stamp = m.header().stamp();
      message = to_message(v.done, planned, layout_, context);
      message->segment().sampled_frames(m.sampled_frames());
    } catch (const std::exception& e) {
      count_drop(counts_.dropped, "malformed", "segment " + std::to_string(m.index()) + " of video " + id + ": " + e.what());
    }
    const bool last = m.last_in_video();
    ++v.next_index;
    v.segments.pop_front();
    if (message) {
      pub_->publish(*message);
      ++counts_.segments;
    }
    if (last) {
      ++counts_.videos_finished;
      const std::string key = id;   // `id` may be the key of the entry erased
      get_logger().info("video " + key + ": " + std::to_string(v.done.segments.size()) + " segments featurized");
      finished_.insert(key);
      videos_.erase(key);
      return;
    }
  }
}

}  // namespace afford_components

AFFORD_COMPONENT_REGISTER_NODE(afford_components::Features)
