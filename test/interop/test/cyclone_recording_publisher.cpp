// cyclone_recording_publisher DOMAIN NAMESPACE RECORDINGS READERS [--videos ID,ID] [--nan-video ID]
// A Cyclone DDS participant (no afford runtime, no Fast DDS: Cyclone's C API and the types its
// idlc made from our IDL) that plays the CAD-120-format recordings under RECORDINGS (what `afford
// simulate` writes, read with afford_streaming's DDS-free RecordingPlayer) into the RGB-D path as
// a camera driver and skeleton tracker would, on the ROS 2 topics of RecordingSource:
//   rt<NS>/skeleton                  afford_msgs/Skeleton          reliable, keep all
//   rt<NS>/object_tracks             afford_msgs/ObjectTrackArray  reliable, keep all (the
//                                    recording's own annotation tracks and centroids)
//   rt<NS>/video_end                 afford_msgs/TemporalSegment   reliable, keep all, per video
//   rt<NS>/camera/color/image_raw    sensor_msgs/Image rgb8        best effort (sensor data)
//   rt<NS>/camera/depth/image_raw    sensor_msgs/Image 16UC1, mm   best effort
// It starts once `skeleton` and `video_end` each have READERS matched readers and
// `object_tracks` one, plays every frame as fast as the readers take them (reliable writers
// block while the readers' history is full), waits for every sample to be acknowledged and
// exits 0 (1 when the readers never came, 2 on bad arguments or a Cyclone error).
// --videos plays those recordings, in that order (default: all, sorted by id).
// --nan-video ID first plays one extra video ID of three frames whose joints are NaN (a tracker
// that lost the person): the stages must drop those frames, count them and stay Active.
// Stamps: frame time from 1 s after the epoch (the stream time RecordingSource gives, from a
// fixed base), frame_id camera_color_optical_frame. Cyclone listens on loopback only.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <algorithm>
#include <limits>
#include <string>
#include <thread>
#include <vector>

#include <dds/dds.h>

#include "afford_streaming/recording_player.hpp"

extern "C" {
#include "cyclone/afford_msgs/msg/ObjectTrackArray.h"
#include "cyclone/afford_msgs/msg/Skeleton.h"
#include "cyclone/afford_msgs/msg/TemporalSegment.h"
#include "cyclone/sensor_msgs/msg/Image.h"
}

namespace {

constexpr const char* kFrameId = "camera_color_optical_frame";

char* text(const std::string& s) { return const_cast<char*>(s.c_str()); }

std_msgs_msg_dds__Header_ header_at(double seconds) {
  std_msgs_msg_dds__Header_ h{};
  const double t = 1.0 + seconds;
  h.stamp.sec = static_cast<int32_t>(std::floor(t));
  h.stamp.nanosec = static_cast<uint32_t>(std::llround((t - std::floor(t)) * 1e9) % 1000000000);
  h.frame_id = const_cast<char*>(kFrameId);
  return h;
}

class Writers {
 public:
  Writers(int domain, const std::string& ns) {
    participant_ = dds_create_participant(static_cast<dds_domainid_t>(domain), nullptr, nullptr);
    if (participant_ < 0) fail("participant", participant_);
    dds_qos_t* reliable = dds_create_qos();
    dds_qset_reliability(reliable, DDS_RELIABILITY_RELIABLE, DDS_SECS(30));
    dds_qset_history(reliable, DDS_HISTORY_KEEP_ALL, 0);
    dds_qos_t* sensor = dds_create_qos();
    dds_qset_reliability(sensor, DDS_RELIABILITY_BEST_EFFORT, 0);
    dds_qset_history(sensor, DDS_HISTORY_KEEP_LAST, 5);
    const std::string root = "rt" + (ns == "/" ? std::string() : ns) + "/";
    skeleton = writer(&afford_msgs_msg_dds__Skeleton__desc, root + "skeleton", reliable);
    tracks = writer(&afford_msgs_msg_dds__ObjectTrackArray__desc, root + "object_tracks", reliable);
    video_end = writer(&afford_msgs_msg_dds__TemporalSegment__desc, root + "video_end", reliable);
    color = writer(&sensor_msgs_msg_dds__Image__desc, root + "camera/color/image_raw", sensor);
    depth = writer(&sensor_msgs_msg_dds__Image__desc, root + "camera/depth/image_raw", sensor);
    dds_delete_qos(reliable);
    dds_delete_qos(sensor);
  }
  ~Writers() { dds_delete(participant_); }
  static int matched(dds_entity_t w) {
    dds_publication_matched_status_t st;
    dds_get_publication_matched_status(w, &st);
    return static_cast<int>(st.current_count);
  }
  void write(dds_entity_t w, const void* sample) {
    if (const dds_return_t rc = dds_write(w, sample); rc != DDS_RETCODE_OK) fail("write", rc);
  }
  void wait_for_acks() {
    for (dds_entity_t w : {skeleton, tracks, video_end}) dds_wait_for_acks(w, DDS_SECS(60));
  }
  dds_entity_t skeleton = 0, tracks = 0, video_end = 0, color = 0, depth = 0;

 private:
  [[noreturn]] static void fail(const char* what, dds_return_t rc) {
    std::fprintf(stderr, "cyclone_recording_publisher: %s failed: %s\n", what, dds_strretcode(rc));
    std::exit(2);
  }
  dds_entity_t writer(const dds_topic_descriptor_t* type, const std::string& name, const dds_qos_t* q) {
    const dds_entity_t t = dds_create_topic(participant_, type, name.c_str(), nullptr, nullptr);
    if (t < 0) fail(("topic " + name).c_str(), t);
    const dds_entity_t w = dds_create_writer(participant_, t, q, nullptr);
    if (w < 0) fail(("writer " + name).c_str(), w);
    return w;
  }
  dds_entity_t participant_ = 0;
};

afford_msgs_msg_dds__Skeleton_ skeleton_message(const afford::raw::SkeletonFrame& f, const std::string& video,
                                                double seconds) {
  afford_msgs_msg_dds__Skeleton_ m{};
  m.header = header_at(seconds);
  m.video_id = text(video);
  m.frame = static_cast<uint32_t>(f.frame);
  for (int j = 0; j < afford::raw::kNumJoints; ++j) {
    const auto& s = f.joints[j];
    m.position[j].x = s.position.x();
    m.position[j].y = s.position.y();
    m.position[j].z = s.position.z();
    m.position_confidence[j] = s.position_confidence;
    if (j < afford::raw::kNumOrientedJoints) {
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) m.orientation[j][r * 3 + c] = s.orientation(r, c);
      m.orientation_confidence[j] = s.orientation_confidence;
    }
  }
  return m;
}

// The strings and sequences point into `f` and `out`: keep both alive until written.
afford_msgs_msg_dds__ObjectTrackArray_ tracks_message(const afford::streaming::RecordedFrame& f, double seconds,
                                                      std::vector<afford_msgs_msg_dds__ObjectTrack_>& out) {
  out.clear();
  for (const auto& o : f.objects) {
    afford_msgs_msg_dds__ObjectTrack_ t{};
    t.track_id = static_cast<uint32_t>(o.slot);
    t.object_type = text(o.type);
    t.x1 = static_cast<int32_t>(std::lround(o.box.box[0]));
    t.y1 = static_cast<int32_t>(std::lround(o.box.box[1]));
    t.x2 = static_cast<int32_t>(std::lround(o.box.box[2]));
    t.y2 = static_cast<int32_t>(std::lround(o.box.box[3]));
    for (int i = 0; i < 6; ++i) t.sift_transform[i] = o.box.transform[i];
    t.centroid.x = o.centroid.centroid.x();
    t.centroid.y = o.centroid.centroid.y();
    t.centroid.z = o.centroid.centroid.z();
    t.num_points = static_cast<uint32_t>(o.centroid.points > 0 ? o.centroid.points : 0);
    t.occluded = o.centroid.occluded();
    t.frames_tracked = static_cast<uint32_t>(f.position);
    out.push_back(t);
  }
  afford_msgs_msg_dds__ObjectTrackArray_ m{};
  m.header = header_at(seconds);
  m.video_id = text(f.video_id);
  m.frame = static_cast<uint32_t>(f.frame);
  m.tracks._length = m.tracks._maximum = static_cast<uint32_t>(out.size());
  m.tracks._buffer = out.data();
  m.tracks._release = false;
  return m;
}

sensor_msgs_msg_dds__Image_ image_message(int width, int height, const char* encoding, int bytes_per_pixel,
                                          std::vector<uint8_t>& data, double seconds) {
  sensor_msgs_msg_dds__Image_ m{};
  m.header = header_at(seconds);
  m.width = static_cast<uint32_t>(width);
  m.height = static_cast<uint32_t>(height);
  m.encoding = const_cast<char*>(encoding);
  m.is_bigendian = 0;
  m.step = static_cast<uint32_t>(bytes_per_pixel * width);
  m.data._length = m.data._maximum = static_cast<uint32_t>(data.size());
  m.data._buffer = data.data();
  m.data._release = false;
  return m;
}

afford_msgs_msg_dds__TemporalSegment_ end_message(const std::string& video, int first, int last, double seconds) {
  afford_msgs_msg_dds__TemporalSegment_ m{};
  m.header = header_at(seconds);
  m.video_id = text(video);
  m.segmentation = const_cast<char*>("recording");
  m.index = 1;
  m.start_frame = static_cast<uint32_t>(first);
  m.end_frame = static_cast<uint32_t>(last);
  m.last_in_video = true;
  return m;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 5) {
    std::fprintf(stderr, "usage: %s DOMAIN NAMESPACE RECORDINGS READERS [--videos ID,ID] [--nan-video ID]\n", argv[0]);
    return 2;
  }
  const int domain = std::atoi(argv[1]);
  const std::string ns = argv[2];
  const std::string recordings = argv[3];
  const int readers = std::atoi(argv[4]);
  std::string nan_video;
  std::vector<std::string> videos;
  for (int i = 5; i + 1 < argc; i += 2) {
    const std::string option = argv[i], value = argv[i + 1];
    if (option == "--nan-video") {
      nan_video = value;
    } else if (option == "--videos") {
      for (size_t at = 0; at <= value.size();) {
        const size_t comma = std::min(value.find(',', at), value.size());
        if (comma > at) videos.push_back(value.substr(at, comma - at));
        at = comma + 1;
      }
    } else {
      std::fprintf(stderr, "cyclone_recording_publisher: unknown option %s\n", option.c_str());
      return 2;
    }
  }
  setenv("CYCLONEDDS_URI",
         "<CycloneDDS><Domain id=\"any\"><General><Interfaces><NetworkInterface name=\"lo\"/></Interfaces>"
         "<AllowMulticast>false</AllowMulticast></General><Discovery><ParticipantIndex>auto</ParticipantIndex>"
         "<MaxAutoParticipantIndex>40</MaxAutoParticipantIndex><Peers><Peer address=\"127.0.0.1\"/></Peers>"
         "</Discovery></Domain></CycloneDDS>",
         1);
  std::optional<afford::streaming::RecordingPlayer> player;
  try {
    player.emplace(recordings, videos);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "cyclone_recording_publisher: cannot play %s: %s\n", recordings.c_str(), e.what());
    return 2;
  }
  Writers w(domain, ns);
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  // The images are best effort: a sample written before its reader matched is gone, so wait
  // for the observer's image readers as well.
  while (Writers::matched(w.skeleton) < readers || Writers::matched(w.video_end) < readers ||
         Writers::matched(w.tracks) < 1 || Writers::matched(w.color) < 1 || Writers::matched(w.depth) < 1) {
    if (std::chrono::steady_clock::now() > until) {
      std::fprintf(stderr, "cyclone_recording_publisher: readers never matched (skeleton %d, video_end %d, "
                   "object_tracks %d, images %d / %d; wanted %d, %d, 1, 1 / 1)\n", Writers::matched(w.skeleton),
                   Writers::matched(w.video_end), Writers::matched(w.tracks), Writers::matched(w.color),
                   Writers::matched(w.depth), readers, readers);
      return 1;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  // Matching is not symmetric: our writer can see a reader before that reader has seen our
  // writer, and a volatile reader ignores samples from a writer it does not know yet.
  std::this_thread::sleep_for(std::chrono::seconds(2));

  if (!nan_video.empty()) {
    afford::raw::SkeletonFrame lost;
    for (auto& j : lost.joints) j.position.setConstant(std::numeric_limits<double>::quiet_NaN());
    for (int f = 1; f <= 3; ++f) {
      lost.frame = f;
      const auto m = skeleton_message(lost, nan_video, -1.0 + (f - 1) / 30.0);  // stamps before the stream's
      w.write(w.skeleton, &m);
    }
  }
  std::size_t frames = 0, images = 0, videos_played = 0;
  int first = 0;
  afford::streaming::RecordedFrame f;
  std::vector<afford_msgs_msg_dds__ObjectTrack_> tracks;
  std::vector<uint8_t> rgb, depth;
  while (player->next(f)) {
    if (f.first_in_video) first = f.frame;
    if (f.rgbd) {
      rgb = f.rgbd->rgb;
      depth.resize(f.rgbd->depth.size() * 2);
      for (std::size_t i = 0; i < f.rgbd->depth.size(); ++i) {  // little-endian 16UC1, as OpenNI
        depth[2 * i] = static_cast<uint8_t>(f.rgbd->depth[i] & 0xff);
        depth[2 * i + 1] = static_cast<uint8_t>(f.rgbd->depth[i] >> 8);
      }
      const auto c = image_message(f.rgbd->width, f.rgbd->height, "rgb8", 3, rgb, f.due_seconds);
      const auto d = image_message(f.rgbd->width, f.rgbd->height, "16UC1", 2, depth, f.due_seconds);
      // A pause after each image: a best-effort image is hundreds of UDP fragments (Cyclone and
      // Fast DDS share no shared memory), and a burst of two overflows a loaded receiver's
      // socket buffer, which loses the whole sample.
      w.write(w.color, &c);
      std::this_thread::sleep_for(std::chrono::milliseconds(15));
      w.write(w.depth, &d);
      std::this_thread::sleep_for(std::chrono::milliseconds(15));
      ++images;
    }
    const auto s = skeleton_message(*f.skeleton, f.video_id, f.due_seconds);
    w.write(w.skeleton, &s);
    const auto t = tracks_message(f, f.due_seconds, tracks);
    w.write(w.tracks, &t);
    ++frames;
    if (f.last_in_video) {
      const auto e = end_message(f.video_id, first, f.frame, f.due_seconds);
      w.write(w.video_end, &e);
      ++videos_played;
    }
  }
  w.wait_for_acks();
  std::printf("published %zu videos, %zu frames, %zu image pairs\n", videos_played, frames, images);
  std::fflush(stdout);
  return 0;
}
