#include "afford_components/recording_messages.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <set>
#include <stdexcept>

#include "afford_raw/camera.hpp"

namespace afford_components {

namespace raw = afford::raw;

namespace {

constexpr bool kHostLittleEndian = __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__;

void require_finite(double v, const std::string& field) {
  if (!std::isfinite(v)) throw std::invalid_argument(field + " is not finite");
}

}  // namespace

std_msgs::msg::Header make_header(const builtin_interfaces::msg::Time& stamp, const std::string& frame_id) {
  std_msgs::msg::Header h;
  h.stamp(stamp);
  h.frame_id(frame_id);
  return h;
}

afford_msgs::msg::Skeleton to_message(const raw::SkeletonFrame& f, const std::string& video_id) {
  afford_msgs::msg::Skeleton m;
  m.video_id(video_id);
  m.frame(static_cast<uint32_t>(f.frame));
  for (int j = 0; j < raw::kNumJoints; ++j) {
    const auto& s = f.joints[j];
    m.position()[j].x(s.position.x());
    m.position()[j].y(s.position.y());
    m.position()[j].z(s.position.z());
    m.position_confidence()[j] = s.position_confidence;
    if (j < raw::kNumOrientedJoints) {
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) m.orientation()[j][r * 3 + c] = s.orientation(r, c);
      m.orientation_confidence()[j] = s.orientation_confidence;
    }
  }
  return m;
}

raw::SkeletonFrame from_message(const afford_msgs::msg::Skeleton& m) {
  if (m.frame() == 0) throw std::invalid_argument("frame is 0 (frames are 1-based)");
  raw::SkeletonFrame f;
  f.frame = static_cast<int>(m.frame());
  for (int j = 0; j < raw::kNumJoints; ++j) {
    const std::string joint(raw::joint_name(j));
    auto& s = f.joints[j];
    const auto& p = m.position()[j];
    s.position = {p.x(), p.y(), p.z()};
    for (int a = 0; a < 3; ++a) require_finite(s.position[a], "position of " + joint);
    s.position_confidence = m.position_confidence()[j];
    require_finite(s.position_confidence, "position_confidence of " + joint);
    if (j < raw::kNumOrientedJoints) {
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) {
          s.orientation(r, c) = m.orientation()[j][r * 3 + c];
          require_finite(s.orientation(r, c), "orientation of " + joint);
        }
      s.orientation_confidence = m.orientation_confidence()[j];
      require_finite(s.orientation_confidence, "orientation_confidence of " + joint);
    }
  }
  return f;
}

afford_msgs::msg::ObjectTrackArray to_message(const std::vector<afford::streaming::RecordedObject>& objects,
                                              const std::string& video_id, int frame, int frames_tracked) {
  afford_msgs::msg::ObjectTrackArray m;
  m.video_id(video_id);
  m.frame(static_cast<uint32_t>(frame));
  for (const auto& o : objects) {
    afford_msgs::msg::ObjectTrack t;
    t.track_id(static_cast<uint32_t>(o.slot));
    t.object_type(o.type);
    // The annotation boxes are whole pixels; rounding keeps them so.
    t.x1(static_cast<int32_t>(std::lround(o.box.box[0])));
    t.y1(static_cast<int32_t>(std::lround(o.box.box[1])));
    t.x2(static_cast<int32_t>(std::lround(o.box.box[2])));
    t.y2(static_cast<int32_t>(std::lround(o.box.box[3])));
    for (int i = 0; i < 6; ++i) t.sift_transform()[i] = o.box.transform[i];
    t.centroid().x(o.centroid.centroid.x());
    t.centroid().y(o.centroid.centroid.y());
    t.centroid().z(o.centroid.centroid.z());
    t.num_points(static_cast<uint32_t>(std::max(0, o.centroid.points)));
    t.occluded(o.centroid.occluded());
    t.frames_tracked(static_cast<uint32_t>(frames_tracked));
    m.tracks().push_back(std::move(t));
  }
  return m;
}

std::vector<TrackedObject> from_message(const afford_msgs::msg::ObjectTrackArray& m) {
  if (m.frame() == 0) throw std::invalid_argument("frame is 0 (frames are 1-based)");
  std::vector<TrackedObject> out;
  std::set<uint32_t> seen;
  for (const auto& t : m.tracks()) {
    const std::string name = "track " + std::to_string(t.track_id());
    if (t.track_id() == 0) throw std::invalid_argument("track_id 0 (track ids are 1-based)");
    if (!seen.insert(t.track_id()).second) throw std::invalid_argument(name + " appears twice");
    TrackedObject o;
    o.slot = static_cast<int>(t.track_id());
    o.type = t.object_type();
    o.box.frame = o.centroid.frame = static_cast<int>(m.frame());
    o.box.object_id = o.slot;
    o.box.box = {double(t.x1()), double(t.y1()), double(t.x2()), double(t.y2())};
    for (int i = 0; i < 6; ++i) {
      o.box.transform[i] = t.sift_transform()[i];
      require_finite(o.box.transform[i], name + " sift_transform");
    }
    o.centroid.centroid = {t.centroid().x(), t.centroid().y(), t.centroid().z()};
    for (int a = 0; a < 3; ++a) require_finite(o.centroid.centroid[a], name + " centroid");
    o.centroid.points = static_cast<int>(t.num_points());
    out.push_back(std::move(o));
  }
  return out;
}

namespace {

sensor_msgs::msg::Image color_header_of(const raw::RgbdFrame& f) {
  sensor_msgs::msg::Image m;
  m.width(static_cast<uint32_t>(f.width));
  m.height(static_cast<uint32_t>(f.height));
  m.encoding("rgb8");
  m.is_bigendian(0);
  m.step(static_cast<uint32_t>(3 * f.width));
  return m;
}

}  // namespace

sensor_msgs::msg::Image color_image(const raw::RgbdFrame& f) {
  auto m = color_header_of(f);
  m.data() = f.rgb;
  return m;
}

sensor_msgs::msg::Image color_image(raw::RgbdFrame&& f) {
  auto m = color_header_of(f);
  m.data() = std::move(f.rgb);   // a camera driver's frame goes out without a copy
  return m;
}

sensor_msgs::msg::Image depth_image(const raw::RgbdFrame& f) {
  sensor_msgs::msg::Image m;
  m.width(static_cast<uint32_t>(f.width));
  m.height(static_cast<uint32_t>(f.height));
  m.encoding("16UC1");
  m.is_bigendian(0);
  m.step(static_cast<uint32_t>(2 * f.width));
  auto& d = m.data();
  d.resize(f.depth.size() * 2);
  if constexpr (kHostLittleEndian) {
    std::memcpy(d.data(), f.depth.data(), d.size());   // already the message's byte order
  } else {
    for (std::size_t i = 0; i < f.depth.size(); ++i) {
      d[2 * i] = static_cast<uint8_t>(f.depth[i] & 0xff);
      d[2 * i + 1] = static_cast<uint8_t>(f.depth[i] >> 8);
    }
  }
  return m;
}

sensor_msgs::msg::CameraInfo kinect_camera_info(int width, int height) {
  // afford_raw/camera.hpp's model: X = (u - 320) d 1.1147/640, Z = (240 - v) d 0.8336/480, no
  // distortion; scaled with the image for other sizes.
  const double fx = 1.0 / raw::kScaleX * width / raw::kImageWidth;
  const double fy = 1.0 / raw::kScaleZ * height / raw::kImageHeight;
  const double cx = width / 2.0, cy = height / 2.0;
  sensor_msgs::msg::CameraInfo m;
  m.width(static_cast<uint32_t>(width));
  m.height(static_cast<uint32_t>(height));
  m.distortion_model("plumb_bob");
  m.d() = std::vector<double>(5, 0.0);
  m.k() = {fx, 0, cx, 0, fy, cy, 0, 0, 1};
  m.r() = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  m.p() = {fx, 0, cx, 0, 0, fy, cy, 0, 0, 0, 1, 0};
  return m;
}

}  // namespace afford_components
