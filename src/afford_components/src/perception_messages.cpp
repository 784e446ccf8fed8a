#include "afford_components/perception_messages.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include <Eigen/Geometry>

#include "afford_raw/camera.hpp"

namespace afford_components {

namespace perception = afford::perception;
namespace raw = afford::raw;

namespace {

void check_image(const sensor_msgs::msg::Image& m, const std::string& name, const std::string& encoding,
                 std::size_t bytes_per_pixel) {
  const std::string what = name + " image";
  if (m.encoding() != encoding)
    throw std::invalid_argument(what + ": encoding '" + m.encoding() + "', expected " + encoding);
  if (m.width() != raw::kImageWidth || m.height() != raw::kImageHeight)
    throw std::invalid_argument(what + ": " + std::to_string(m.width()) + "x" + std::to_string(m.height()) +
                                ", the camera model is " + std::to_string(raw::kImageWidth) + "x" +
                                std::to_string(raw::kImageHeight));
  if (m.step() < m.width() * bytes_per_pixel)
    throw std::invalid_argument(what + ": step " + std::to_string(m.step()) + " is shorter than a row (" +
                                std::to_string(m.width() * bytes_per_pixel) + " bytes)");
  if (m.data().size() < static_cast<std::size_t>(m.step()) * m.height())
    throw std::invalid_argument(what + ": " + std::to_string(m.data().size()) + " bytes of data, step x height is " +
                                std::to_string(static_cast<std::size_t>(m.step()) * m.height()));
}

afford_msgs::msg::ObjectTrack to_track(const perception::TrackedObject& o, int slot) {
  afford_msgs::msg::ObjectTrack t;
  const auto& d = o.detection;
  t.track_id(static_cast<uint32_t>(slot));
  t.object_type(d.object_type);
  t.x1(static_cast<int32_t>(std::lround(d.image_box.x1)));
  t.y1(static_cast<int32_t>(std::lround(d.image_box.y1)));
  t.x2(static_cast<int32_t>(std::lround(d.image_box.x2)));
  t.y2(static_cast<int32_t>(std::lround(d.image_box.y2)));
  // An annotation's SIFT transform relates a box to the previous frame's; perception has none.
  for (auto& v : t.sift_transform()) v = 0;
  t.centroid().x(d.centroid.x());
  t.centroid().y(d.centroid.y());
  t.centroid().z(d.centroid.z());
  t.num_points(static_cast<uint32_t>(std::max(0, d.num_points)));
  t.occluded(o.lost != perception::LostReason::None);
  t.frames_tracked(static_cast<uint32_t>(std::max(0, o.frames_tracked)));
  return t;
}

}  // namespace

raw::RgbdFrame rgbd_from_images(const sensor_msgs::msg::Image& color, const sensor_msgs::msg::Image& depth, int frame) {
  check_image(color, "colour", "rgb8", 3);
  check_image(depth, "depth", "16UC1", 2);
  raw::RgbdFrame f;
  f.frame = frame;
  f.resize(static_cast<int>(color.width()), static_cast<int>(color.height()));
  const std::size_t w = color.width(), h = color.height();
  for (std::size_t v = 0; v < h; ++v)
    std::copy_n(color.data().begin() + static_cast<std::ptrdiff_t>(v * color.step()), 3 * w,
                f.rgb.begin() + static_cast<std::ptrdiff_t>(3 * w * v));
  const bool big = depth.is_bigendian() != 0;
  constexpr bool host_little = __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__;
  for (std::size_t v = 0; v < h; ++v) {
    const uint8_t* row = depth.data().data() + v * depth.step();
    uint16_t* out = f.depth.data() + w * v;
    if (host_little && !big) {
      std::memcpy(out, row, 2 * w);   // the host's order already
      continue;
    }
    for (std::size_t u = 0; u < w; ++u) {
      const uint8_t a = row[2 * u], b = row[2 * u + 1];
      out[u] = big ? static_cast<uint16_t>(a << 8 | b) : static_cast<uint16_t>(b << 8 | a);
    }
  }
  return f;
}

int64_t stamp_ns(const std_msgs::msg::Header& header) {
  return static_cast<int64_t>(header.stamp().sec()) * 1000000000 + header.stamp().nanosec();
}

// --- FramePairer ------------------------------------------------------------------------------

void FramePairer::add_image(std::map<Key, sensor_msgs::msg::Image>& into, const sensor_msgs::msg::Image& m) {
  const Key key{stamp_ns(m.header()), m.header().frame_id()};
  auto& newest = &into == &colors_ ? newest_color_ : newest_depth_;
  if (auto [it, fresh] = newest.emplace(key.frame_id, key.stamp); !fresh) it->second = std::max(it->second, key.stamp);
  for (auto& w : frames_)
    if (!(w.key < key) && !(key < w.key)) {
      (&into == &colors_ ? w.frame.color : w.frame.depth) = m;
      return;
    }
  into[key] = m;
  while (into.size() > max_unpaired_) {
    into.erase(into.begin());
    ++images_without_skeleton_;
  }
}

void FramePairer::add_color(const sensor_msgs::msg::Image& m) { add_image(colors_, m); }
void FramePairer::add_depth(const sensor_msgs::msg::Image& m) { add_image(depths_, m); }

void FramePairer::attach(Waiting& w) {
  if (auto c = colors_.find(w.key); c != colors_.end()) {
    w.frame.color = std::move(c->second);
    colors_.erase(c);
  }
  if (auto d = depths_.find(w.key); d != depths_.end()) {
    w.frame.depth = std::move(d->second);
    depths_.erase(d);
  }
}

void FramePairer::add_skeleton(const afford_msgs::msg::Skeleton& m, Clock::time_point now) {
  Waiting w;
  w.frame.video_id = m.video_id();
  w.frame.frame = static_cast<int>(m.frame());
  w.frame.header = m.header();
  w.frame.skeleton = m;
  w.key = {stamp_ns(m.header()), m.header().frame_id()};
  w.since = now;
  attach(w);
  frames_.push_back(std::move(w));
  // Images older than the oldest waiting skeleton will never find theirs (each topic comes in
  // order): count them now rather than when the buffer overflows.
  const Key& oldest = frames_.front().key;
  for (auto* images : {&colors_, &depths_})
    while (!images->empty() && images->begin()->first < oldest) {
      images->erase(images->begin());
      ++images_without_skeleton_;
    }
}

bool FramePairer::lost(const std::map<std::string, int64_t>& newest, const Key& key) const {
  const auto it = newest.find(key.frame_id);
  return it != newest.end() && it->second > key.stamp;
}

PairedFrame FramePairer::release(Waiting& w) {
  PairedFrame f = std::move(w.frame);
  if (!f.color && !f.depth) f.missing = "colour and depth";
  else if (!f.color) f.missing = "colour";
  else if (!f.depth) f.missing = "depth";
  return f;
}

std::vector<PairedFrame> FramePairer::take(Clock::time_point now) {
  std::vector<PairedFrame> out;
  while (!frames_.empty()) {
    auto& w = frames_.front();
    const bool complete = w.frame.color && w.frame.depth;
    // Each topic comes in order: an image of a later stamp means this frame's will not come.
    const bool known_lost = (w.frame.color || lost(newest_color_, w.key)) && (w.frame.depth || lost(newest_depth_, w.key));
    const bool overtaken = static_cast<int>(frames_.size()) > wait_frames_;
    if (!complete && !known_lost && !overtaken && now - w.since < wait_) break;
    out.push_back(release(w));
    frames_.pop_front();
  }
  return out;
}

std::vector<PairedFrame> FramePairer::take_all() {
  std::vector<PairedFrame> out;
  for (auto& w : frames_) out.push_back(release(w));
  frames_.clear();
  return out;
}

std::vector<PairedFrame> FramePairer::take_video(const std::string& video_id) {
  std::vector<PairedFrame> out;
  std::deque<Waiting> keep;
  for (auto& w : frames_) {
    if (w.frame.video_id == video_id) out.push_back(release(w));
    else keep.push_back(std::move(w));
  }
  frames_ = std::move(keep);
  return out;
}

// --- TrackSlots -------------------------------------------------------------------------------

void TrackSlots::start(const perception::FrameObjects& frame) {
  std::vector<perception::TrackedObject> first = frame.objects;
  std::sort(first.begin(), first.end(), [](const auto& a, const auto& b) { return a.track_id < b.track_id; });
  track_ids_.clear();
  last_.clear();
  for (const auto& o : first) {
    if (!track_ids_.empty() && track_ids_.back() == o.track_id) continue;   // a repeated id: once
    track_ids_.push_back(o.track_id);
    last_.push_back(o);
  }
  started_ = true;
}

std::vector<perception::TrackedObject> TrackSlots::assign(const perception::FrameObjects& frame) {
  if (!started_) start(frame);
  std::vector<bool> seen(track_ids_.size(), false);
  for (const auto& o : frame.objects) {
    const auto it = std::find(track_ids_.begin(), track_ids_.end(), o.track_id);
    if (it == track_ids_.end()) {
      unslotted_.insert(o.track_id);
      continue;
    }
    const auto k = static_cast<std::size_t>(it - track_ids_.begin());
    if (seen[k]) continue;
    seen[k] = true;
    last_[k] = o;
  }
  std::vector<perception::TrackedObject> out = last_;
  for (std::size_t k = 0; k < out.size(); ++k) {
    out[k].detection.frame = frame.frame;
    if (!seen[k]) {
      out[k].lost = perception::LostReason::Occluded;
      ++out[k].frames_tracked;
      last_[k] = out[k];
    }
  }
  return out;
}

std::vector<perception::TrackedObject> TrackSlots::carry_over(int frame) {
  for (auto& o : last_) {
    o.detection.frame = frame;
    if (o.lost == perception::LostReason::None) o.lost = perception::LostReason::NoDepth;
    ++o.frames_tracked;
  }
  return last_;
}

// --- messages ---------------------------------------------------------------------------------

afford_msgs::msg::ObjectTrackArray to_track_array(const std::vector<perception::TrackedObject>& slotted,
                                                  const std::string& video_id, int frame,
                                                  const std_msgs::msg::Header& header) {
  afford_msgs::msg::ObjectTrackArray m;
  m.header(header);
  m.video_id(video_id);
  m.frame(static_cast<uint32_t>(frame));
  for (std::size_t k = 0; k < slotted.size(); ++k) m.tracks().push_back(to_track(slotted[k], static_cast<int>(k) + 1));
  return m;
}

vision_msgs::msg::Detection3DArray to_detection_array(const perception::FrameObjects& frame,
                                                      const Eigen::Matrix4d& world_to_camera,
                                                      const std_msgs::msg::Header& header) {
  // Camera (X right, Y forward, Z up) -> optical (x right, y down, z forward); mm -> m.
  Eigen::Matrix3d optical_from_camera;
  optical_from_camera << 1, 0, 0, 0, 0, -1, 0, 1, 0;
  const Eigen::Matrix3d rotation = optical_from_camera * world_to_camera.topLeftCorner<3, 3>();
  const auto to_optical_m = [&](const Eigen::Vector3d& world_mm) -> Eigen::Vector3d {
    const Eigen::Vector3d camera = world_to_camera.topLeftCorner<3, 3>() * world_mm + world_to_camera.topRightCorner<3, 1>();
    return optical_from_camera * camera / 1000.0;
  };
  // The box's orientation: its world axes seen from the optical frame (the rotation part of a
  // global transform is orthonormal up to calibration noise; the quaternion is normalised).
  const Eigen::Quaterniond q = Eigen::Quaterniond(rotation).normalized();
  vision_msgs::msg::Detection3DArray out;
  out.header(header);
  for (const auto& o : frame.objects) {
    if (o.lost != perception::LostReason::None) continue;   // no box this frame
    const auto& d = o.detection;
    vision_msgs::msg::Detection3D det;
    det.header(header);
    det.id(std::to_string(o.track_id));
    vision_msgs::msg::ObjectHypothesisWithPose h;
    h.hypothesis().class_id(d.object_type);
    h.hypothesis().score(d.score);
    const Eigen::Vector3d c = to_optical_m(d.centroid);
    h.pose().pose().position().x(c.x());
    h.pose().pose().position().y(c.y());
    h.pose().pose().position().z(c.z());
    det.results().push_back(h);
    const Eigen::Vector3d centre = to_optical_m((d.world_box.min + d.world_box.max) / 2);
    det.bbox().center().position().x(centre.x());
    det.bbox().center().position().y(centre.y());
    det.bbox().center().position().z(centre.z());
    det.bbox().center().orientation().x(q.x());
    det.bbox().center().orientation().y(q.y());
    det.bbox().center().orientation().z(q.z());
    det.bbox().center().orientation().w(q.w());
    const Eigen::Vector3d size = (d.world_box.max - d.world_box.min).cwiseAbs() / 1000.0;
    det.bbox().size().x(size.x());
    det.bbox().size().y(size.y());
    det.bbox().size().z(size.z());
    out.detections().push_back(std::move(det));
  }
  return out;
}

}  // namespace afford_components
