#include "afford_perception/perceive_video.hpp"

#include <algorithm>
#include <cmath>

#include "afford_perception/perceive_recording.hpp"
#include "afford_raw/global_transform.hpp"
#include "afford_raw/parse_error.hpp"
#include "afford_raw/skeleton.hpp"

namespace afford::perception {

namespace fs = std::filesystem;

PerceivedVideo perceive_video(const raw::RecordingEntry& e, const PerceiverOptions& options,
                              std::shared_ptr<const DetectorModel> detector, const std::function<void(int)>& progress) {
  const std::string& id = e.label.id;
  const fs::path gt = raw::global_transform_path(e.folder, id);
  const Eigen::Matrix4d t = fs::exists(gt) ? raw::read_global_transform(gt) : Eigen::Matrix4d::Identity();
  const fs::path skeleton_file = e.folder / (id + ".txt");
  const raw::Skeleton skeleton = fs::exists(skeleton_file) ? raw::read_skeleton(skeleton_file) : raw::Skeleton{};
  PerceiverOptions o = options;
  // One track per object of the recording: new objects (PerceiverOptions::track_new_objects) up to its count.
  if (o.max_objects == 0) o.max_objects = static_cast<int>(e.label.object_types.size());
  Perceiver perceiver(o, std::move(detector), t);
  PerceivedVideo out;
  out.id = id;
  auto take = [&](std::vector<FrameObjects> frames) {
    for (FrameObjects& f : frames) {
      out.tracks = std::max(out.tracks, static_cast<int>(f.objects.size()));
      out.frames.push_back(std::move(f));
    }
  };
  const int n = for_each_rgbd_frame(e.folder, id, [&](const raw::RgbdFrame& f) {
    const int i = skeleton.index_of(f.frame);
    const auto start = std::chrono::steady_clock::now();
    take(perceiver.push(f, i < 0 ? nullptr : &skeleton.frames[static_cast<std::size_t>(i)]));
    out.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (progress) progress(f.frame);
  });
  if (n == 0) throw raw::ParseError(e.folder, 0, "", "video " + id + " has no RGB-D frames (" +
                                    raw::rgbd_text_path(e.folder, id).filename().string() + " or " + id + "/RGB_<f>.png)");
  const auto start = std::chrono::steady_clock::now();
  take(perceiver.finish());
  out.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

// An object found after frames that were already final (online) has no entry in them: it gets
// an empty box there, so that every object's file has the same frames.
std::vector<raw::ObjectTrack> object_tracks(const std::vector<FrameObjects>& frames, int tracks) {
  std::vector<raw::ObjectTrack> out(static_cast<std::size_t>(tracks));
  for (const FrameObjects& f : frames) {
    for (int k = 1; k <= tracks; ++k)
      if (std::none_of(f.objects.begin(), f.objects.end(), [&](const TrackedObject& o) { return o.track_id == k; })) {
        raw::ObjectFrame row;
        row.frame = f.frame;
        row.object_id = k;
        row.transform = {1, 0, 0, 0, 1, 0};
        out[static_cast<std::size_t>(k - 1)].frames.push_back(row);
      }
    for (const TrackedObject& o : f.objects) {
      if (o.track_id < 1 || o.track_id > tracks) continue;
      raw::ObjectTrack& t = out[static_cast<std::size_t>(o.track_id - 1)];
      const ImageBox& b = o.detection.image_box;
      raw::ObjectFrame row;
      row.frame = f.frame;
      row.object_id = o.track_id;
      row.box = {std::round(b.x1), std::round(b.y1), std::round(b.x2), std::round(b.y2)};
      const bool after_box = !t.frames.empty() && t.frames.back().box != std::array<double, 4>{0, 0, 0, 0};
      const double du = !after_box ? 0 : (row.box[0] + row.box[2] - t.frames.back().box[0] - t.frames.back().box[2]) / 2;
      const double dv = !after_box ? 0 : (row.box[1] + row.box[3] - t.frames.back().box[1] - t.frames.back().box[3]) / 2;
      row.transform = {1, 0, du, 0, 1, dv};
      t.frames.push_back(row);
    }
  }
  return out;
}

std::vector<raw::CentroidTrack> centroid_tracks(const std::vector<FrameObjects>& frames, int tracks) {
  std::vector<raw::CentroidTrack> out(static_cast<std::size_t>(tracks));
  for (const FrameObjects& f : frames) {
    for (int k = 1; k <= tracks; ++k)
      if (std::none_of(f.objects.begin(), f.objects.end(), [&](const TrackedObject& o) { return o.track_id == k; }))
        out[static_cast<std::size_t>(k - 1)].push_back({f.frame, Eigen::Vector3d::Zero(), 0});
    for (const TrackedObject& o : f.objects) {
      if (o.track_id < 1 || o.track_id > tracks) continue;
      const bool seen = o.lost == LostReason::None && o.detection.num_points >= raw::kMinObjectPoints;
      out[static_cast<std::size_t>(o.track_id - 1)].push_back(
          {f.frame, seen ? o.detection.centroid : Eigen::Vector3d::Zero(), seen ? o.detection.num_points : 0});
    }
  }
  return out;
}

void write_perceived(const PerceivedVideo& v, const fs::path& dir, const std::vector<int>& order) {
  const auto tracks = object_tracks(v.frames, v.tracks);
  const auto centroids = centroid_tracks(v.frames, v.tracks);
  std::vector<int> o = order;
  if (o.empty()) for (int k = 0; k < v.tracks; ++k) o.push_back(k);
  fs::create_directories(dir / "objects");
  for (std::size_t k = 0; k < o.size(); ++k) {
    const int id = static_cast<int>(k) + 1;
    raw::ObjectTrack t;
    raw::CentroidTrack c;
    if (o[k] >= 0 && o[k] < v.tracks) {
      t = tracks[static_cast<std::size_t>(o[k])];
      c = centroids[static_cast<std::size_t>(o[k])];
    } else {
      // An object perception did not find: an empty box and no points in every frame, so the
      // files of all objects have the same frames.
      for (const FrameObjects& f : v.frames) {
        raw::ObjectFrame row;
        row.frame = f.frame;
        row.transform = {1, 0, 0, 0, 1, 0};
        t.frames.push_back(row);
        c.push_back({f.frame, Eigen::Vector3d::Zero(), 0});
      }
    }
    for (auto& row : t.frames) row.object_id = id;
    raw::write_object_track(t, raw::object_track_path(dir, v.id, id));
    raw::write_centroids(c, raw::centroids_path(dir, v.id, id));
  }
}

}  // namespace afford::perception
