#include "afford_components/perception.hpp"

#include <Eigen/LU>  // Matrix4d::inverse()

#include <afford_msgs/msg/ObjectTrackArrayPubSubTypes.h>
#include <afford_msgs/msg/SkeletonPubSubTypes.h>
#include <afford_msgs/msg/TemporalSegmentPubSubTypes.h>
#include <sensor_msgs/msg/CameraInfoPubSubTypes.h>
#include <sensor_msgs/msg/ImagePubSubTypes.h>
#include <vision_msgs/msg/Detection3DArrayPubSubTypes.h>

#include <filesystem>

#include "afford_components/recording_messages.hpp"
#include "afford_composition/component.hpp"
#include "afford_perception/detector.hpp"
#include "afford_raw/camera.hpp"
#include "afford_raw/global_transform.hpp"

namespace afford_components {

namespace fs = std::filesystem;
namespace perception = afford::perception;
using afford::runtime::QoS;
using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

namespace {

std::shared_ptr<const perception::DetectorModel> load_detector(const fs::path& model) {
  return std::make_shared<const perception::DetectorModel>(perception::DetectorModel::load(model));
}

}  // namespace

Perception::Perception(std::shared_ptr<afford::runtime::Context> ctx, const afford::runtime::NodeOptions& o)
    : PipelineComponent(std::move(ctx), "perception", o) {
  declare_parameter<std::string>("detector_model", "");
  declare_parameter<std::string>("calibration_folder", "");
  declare_parameter<int64_t>("detection_interval", 10);
  declare_parameter<int64_t>("max_delay_frames", 30);
  declare_parameter<bool>("use_detection", true);
  declare_parameter<bool>("use_tracking", true);
  declare_parameter<std::string>("tracker", "fast");
  declare_parameter<int64_t>("image_wait_frames", 5);
  declare_parameter<double>("image_wait", 0.5);
  declare_parameter<double>("video_timeout", 10.0);
  declare_parameter<int64_t>("image_queue_depth", 5);
  tracks_pub_ = create_lifecycle_publisher<afford_msgs::msg::ObjectTrackArray>("object_tracks", QoS().keep_all().reliable());
  detections_pub_ = create_lifecycle_publisher<vision_msgs::msg::Detection3DArray>("detections_3d", QoS(100).reliable());
}

Perception::~Perception() { release_while_active(); }

PerceptionCounts Perception::counts() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return counts_;
}

Perception::CallbackReturn Perception::on_configure(const State&) {
  perception::PerceiverOptions o;
  o.detection_interval = static_cast<int>(get_parameter_as<int64_t>("detection_interval"));
  o.max_delay_frames = static_cast<int>(get_parameter_as<int64_t>("max_delay_frames"));
  o.use_detection = get_parameter_as<bool>("use_detection");
  o.use_tracking = get_parameter_as<bool>("use_tracking");
  // The published objects are fixed at the video's first perceived frame (TrackSlots): an object
  // the Perceiver would start later could not be published, only counted as a drop.
  o.track_new_objects = false;
  const std::string tracker = get_parameter_as<std::string>("tracker");
  if (tracker == "fast") o.tracker = perception::TrackerOptions::fast();
  else if (tracker != "paper") return refuse("tracker '" + tracker + "' is neither \"fast\" nor \"paper\"");
  if (o.detection_interval < 1) return refuse("detection_interval " + std::to_string(o.detection_interval) + " must be >= 1");
  if (o.max_delay_frames < 0) return refuse("max_delay_frames " + std::to_string(o.max_delay_frames) + " must be >= 0");
  const auto wait_frames = get_parameter_as<int64_t>("image_wait_frames");
  const double wait = get_parameter_as<double>("image_wait");
  video_timeout_ = get_parameter_as<double>("video_timeout");
  image_queue_depth_ = get_parameter_as<int64_t>("image_queue_depth");
  if (image_queue_depth_ < 1) return refuse("image_queue_depth " + std::to_string(image_queue_depth_) + " must be >= 1");
  if (wait_frames < 0 || wait < 0 || video_timeout_ < 0)
    return refuse("image_wait_frames, image_wait and video_timeout must be >= 0");
  const fs::path model = get_parameter_as<std::string>("detector_model");
  const fs::path calibration = get_parameter_as<std::string>("calibration_folder");
  try {
    detector_.reset();
    if (!model.empty()) {
      if (!fs::exists(model)) throw std::invalid_argument("detector_model " + model.string() + ": no such file");
      detector_ = load_detector(model);
    } else if (o.use_detection) {
      get_logger().warn("no detector_model: tabletop segmentation and tracking only");
    }
    transforms_.clear();
    if (!calibration.empty()) transforms_ = afford::raw::read_global_transforms(calibration);
  } catch (const std::exception& e) {
    return refuse(std::string("cannot configure perception: ") + e.what());
  }
  options_ = o;
  std::lock_guard<std::mutex> lock(mutex_);
  pairer_.emplace(static_cast<int>(wait_frames),
                  std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(wait)));
  get_logger().info(std::string("perception: ") + (detector_ ? "detectors of " + model.string() : "no detectors") +
                    ", detection every " + std::to_string(o.detection_interval) + " frames, delay " +
                    std::to_string(o.max_delay_frames) + " frames, tracking " + (o.use_tracking ? tracker + " tracker" : "off") +
                    ", " + std::to_string(transforms_.size()) + " global transforms");
  return CallbackReturn::SUCCESS;
}

Perception::CallbackReturn Perception::on_activate(const State&) {
  // Subscribed only while Active, so that a source waiting for subscribers of `skeleton` starts
  // only when frames will be perceived.
  subscribe_while_active<afford_msgs::msg::Skeleton>(
      "skeleton", QoS().keep_all().reliable(), [this](const auto& m) { on_skeleton(m); });
  // Best effort, as the camera publishes; the reader's queue is ours: deeper than the camera's 5
  // when a paced source may run ahead of a frame being perceived.
  const auto images = QoS::sensor_data().keep_last(static_cast<std::size_t>(image_queue_depth_));
  subscribe_while_active<sensor_msgs::msg::Image>("camera/color/image_raw", images,
                                                  [this](const auto& m) { on_color(m); });
  subscribe_while_active<sensor_msgs::msg::Image>("camera/depth/image_raw", images,
                                                  [this](const auto& m) { on_depth(m); });
  subscribe_while_active<sensor_msgs::msg::CameraInfo>("camera/color/camera_info", QoS::sensor_data(),
                                                       [this](const auto& m) { on_camera_info(m); });
  subscribe_while_active<afford_msgs::msg::TemporalSegment>("video_end", QoS().keep_all().reliable(),
                                                            [this](const auto& m) { on_video_end(m); });
  run_while_active(50ms, [this] { on_timer(); });
  return CallbackReturn::SUCCESS;
}

Perception::CallbackReturn Perception::on_cleanup(const State&) {
  std::lock_guard<std::mutex> lock(mutex_);
  videos_.clear();
  finished_.clear();
  early_ends_.clear();
  pairer_.reset();
  detector_.reset();
  counts_ = {};
  images_without_skeleton_seen_ = 0;
  return CallbackReturn::SUCCESS;
}

void Perception::drop(const std::string& problem, const std::string& what) {
  count_drop(counts_.dropped, problem, what);
}

bool Perception::take_input() {
  if (active() && pairer_) return true;
  ++counts_.inactive;
  return false;
}

void Perception::on_skeleton(const afford_msgs::msg::Skeleton& m) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!take_input()) return;
  const std::string where = "skeleton of video '" + m.video_id() + "' frame " + std::to_string(m.frame());
  if (m.video_id().empty()) return drop("malformed", where + ": empty video id");
  if (m.frame() == 0) return drop("malformed", where + ": frames are 1-based");
  if (finished_.count(m.video_id())) return drop("after_end", where + ": the video is finished");
  const bool new_video = !videos_.count(m.video_id());
  Video& v = video(m.video_id());
  if (static_cast<int>(m.frame()) <= v.last_frame)
    return drop("out_of_order", where + ": frame " + std::to_string(v.last_frame) + " came already");
  v.last_frame = static_cast<int>(m.frame());
  v.last_seen = Clock::now();
  ++counts_.frames_in;
  if (new_video) {
    // Without video_end, a video is over when frames of another one come (as Features decides):
    // its last skeleton is the one seen last. It finishes once that frame is out of the pairer
    // (process()), not at once: its last frames' images may still be on their way (best effort,
    // behind this reliable skeleton), and would be given up.
    for (auto& [id, other] : videos_)
      if (id != m.video_id() && !other.end_frame) other.end_frame = other.last_frame;
  }
  pairer_->add_skeleton(m);
  process(pairer_->take());
}

void Perception::on_color(const sensor_msgs::msg::Image& m) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!take_input()) return;
  pairer_->add_color(m);
  process(pairer_->take());
}

void Perception::on_depth(const sensor_msgs::msg::Image& m) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!take_input()) return;
  pairer_->add_depth(m);
  process(pairer_->take());
}

void Perception::on_camera_info(const sensor_msgs::msg::CameraInfo& m) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!take_input()) return;
  // The perceiver back-projects with the Kinect model of afford_raw/camera.hpp; a camera of
  // another size cannot be perceived (its images are refused one by one as well).
  if (m.width() != afford::raw::kImageWidth || m.height() != afford::raw::kImageHeight)
    drop("bad_camera_info", "camera_info " + std::to_string(m.width()) + "x" + std::to_string(m.height()) +
                                ": the camera model is 640x480");
}

void Perception::on_video_end(const afford_msgs::msg::TemporalSegment& m) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!take_input() || finished_.count(m.video_id())) return;
  const auto it = videos_.find(m.video_id());
  if (it == videos_.end()) {
    early_ends_[m.video_id()] = static_cast<int>(m.end_frame());
    return;
  }
  it->second.end_frame = static_cast<int>(m.end_frame());
  process({});
}

void Perception::on_timer() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!pairer_) return;
  process(pairer_->take());   // frames whose images are overdue
  if (video_timeout_ <= 0) return;
  const auto now = Clock::now();
  std::vector<std::string> idle;
  for (const auto& [id, v] : videos_)
    if (now - v.last_seen > std::chrono::duration<double>(video_timeout_)) idle.push_back(id);
  for (const auto& id : idle) {
    drop("video_timeout", "video " + id + ": no frame for " + std::to_string(video_timeout_) + " s, finished without its end");
    finish(id, "timeout");
  }
}

Perception::Video& Perception::video(const std::string& id) {
  auto it = videos_.find(id);
  if (it != videos_.end()) return it->second;
  Video v;
  Eigen::Matrix4d camera_to_world = Eigen::Matrix4d::Identity();
  if (const auto t = transforms_.find(id); t != transforms_.end()) camera_to_world = t->second;
  else if (!transforms_.empty()) get_logger().warn("video " + id + ": no global transform in the calibration folder: identity");
  v.world_to_camera = camera_to_world.inverse();
  v.perceiver = std::make_unique<perception::Perceiver>(options_, detector_, camera_to_world);
  v.last_seen = Clock::now();
  if (const auto e = early_ends_.find(id); e != early_ends_.end()) {
    v.end_frame = e->second;
    early_ends_.erase(e);
  }
  return videos_.emplace(id, std::move(v)).first->second;
}

void Perception::process(std::vector<PairedFrame> frames) {
  for (const auto& f : frames) perceive(f);
  if (const auto lost = pairer_->images_without_skeleton(); lost > images_without_skeleton_seen_) {
    for (auto n = images_without_skeleton_seen_; n < lost; ++n) counts_.dropped.add("image_without_skeleton");
    get_logger().warn(std::to_string(lost - images_without_skeleton_seen_) +
                      " image(s) dropped: no skeleton of their stamp came");
    images_without_skeleton_seen_ = lost;
  }
  std::vector<std::string> ended;
  for (auto& [id, v] : videos_) {
    publish_ready(id, v, false);
    if (v.end_frame && v.taken >= *v.end_frame) ended.push_back(id);
  }
  for (const auto& id : ended) finish(id, "its last frame is in");
}

void Perception::perceive(const PairedFrame& f) {
  const auto it = videos_.find(f.video_id);
  if (it == videos_.end()) return;   // finished while the frame waited
  Video& v = it->second;
  v.taken = std::max(v.taken, f.frame);
  ++counts_.frames_paired;
  const std::string where = "video " + f.video_id + " frame " + std::to_string(f.frame);
  Video::Pending p{f.frame, f.header, false};
  if (!f.missing.empty()) {
    const std::string problem = f.missing == "colour" ? "depth_without_color"
                              : f.missing == "depth"  ? "color_without_depth" : "no_images";
    drop(problem, where + ": no " + f.missing + " image: objects carried over");
    v.order.push_back(p);
    return;
  }
  afford::raw::RgbdFrame rgbd;
  try {
    rgbd = rgbd_from_images(*f.color, *f.depth, f.frame);
  } catch (const std::exception& e) {
    drop("bad_image", where + ": " + e.what() + ": objects carried over");
    v.order.push_back(p);
    return;
  }
  std::optional<afford::raw::SkeletonFrame> skeleton;
  try {
    skeleton = from_message(*f.skeleton);
  } catch (const std::exception& e) {
    drop("bad_skeleton", where + ": " + e.what() + ": perceived without the skeleton");
  }
  try {
    for (auto& out : v.perceiver->push(std::move(rgbd), skeleton ? &*skeleton : nullptr)) v.output[out.frame] = std::move(out);
    p.perceived = true;
    ++counts_.frames_perceived;
    // The timeout counts from when the video last had our attention: a frame that took long to
    // perceive (a loaded machine) must not make the next one look overdue.
    v.last_seen = Clock::now();
  } catch (const std::exception& e) {
    drop("perceiver_error", where + ": " + e.what() + ": objects carried over");
  }
  v.order.push_back(p);
}

void Perception::start_slots(Video& v, bool ending) {
  // The slots come from the first perceived frame with objects (the perceiver reports none until
  // it has found the table), so that a late start does not leave the video without objects; the
  // frames before it wait, at most kSlotWaitFrames of them (a paced source must not stall).
  constexpr std::size_t kSlotWaitFrames = 10;
  for (const auto& [frame, objects] : v.output)
    if (!objects.objects.empty()) return v.slots.start(objects);
  if (ending || v.output.size() >= kSlotWaitFrames) v.slots.start({});
}

void Perception::publish_ready(const std::string& id, Video& v, bool ending) {
  if (!v.slots.started()) start_slots(v, ending);
  while (!v.order.empty()) {
    const auto& p = v.order.front();
    const auto unslotted_before = v.slots.unslotted().size();
    std::vector<perception::TrackedObject> slotted;
    const auto out = v.output.find(p.frame);
    if (p.perceived && out != v.output.end() && v.slots.started()) {
      slotted = v.slots.assign(out->second);
      detections_pub_->publish(to_detection_array(out->second, v.world_to_camera, p.header));
      v.output.erase(out);
    } else if (p.perceived && out != v.output.end()) {
      break;   // slots not known yet
    } else if (p.perceived && !ending) {
      break;   // the perceiver has not made it final yet
    } else if (!v.slots.started()) {
      break;   // no objects known yet to carry over: wait for them
    } else {
      if (p.perceived) drop("perceiver_lost_frame", "video " + id + " frame " + std::to_string(p.frame) +
                                                        ": the perceiver gave nothing for it: objects carried over");
      slotted = v.slots.carry_over(p.frame);
    }
    auto tracks = to_track_array(slotted, id, p.frame, p.header);
    tracks_pub_->publish(tracks);
    ++counts_.frames_published;
    if (v.slots.unslotted().size() > unslotted_before)
      drop("new_track", "video " + id + " frame " + std::to_string(p.frame) + ": a track started after the first frame (" +
                            std::to_string(v.slots.unslotted().size()) + " so far) is not published: the video's objects are fixed at its first frame");
    v.order.pop_front();
  }
}

void Perception::finish(const std::string& id, const std::string& why) {
  const auto it = videos_.find(id);
  if (it == videos_.end()) return;
  for (const auto& f : pairer_->take_video(id)) perceive(f);
  Video& v = it->second;
  try {
    for (auto& out : v.perceiver->finish()) v.output[out.frame] = std::move(out);
  } catch (const std::exception& e) {
    drop("perceiver_error", "video " + id + ": finishing: " + e.what());
  }
  publish_ready(id, v, true);
  get_logger().info("video " + id + " finished (" + why + "): " + std::to_string(v.taken) + " frames, " +
                    std::to_string(v.slots.size()) + " objects");
  videos_.erase(it);
  finished_.insert(id);
  ++counts_.videos_finished;
}

}  // namespace afford_components

AFFORD_COMPONENT_REGISTER_NODE(afford_components::Perception)
