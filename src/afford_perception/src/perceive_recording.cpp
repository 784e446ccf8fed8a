#include "afford_perception/perceive_recording.hpp"

#include <filesystem>
#include <regex>
#include <set>

#include "afford_raw/global_transform.hpp"
#include "afford_raw/object_track.hpp"
#include "afford_raw/parse_error.hpp"
#include "afford_raw/rgbd.hpp"

namespace afford::perception {

namespace fs = std::filesystem;

int for_each_rgbd_frame(const fs::path& folder, const std::string& id, const std::function<void(const raw::RgbdFrame&)>& fn) {
  int n = 0;
  const fs::path text = raw::rgbd_text_path(folder, id), pngs = folder / id;
  if (fs::exists(text)) {
    raw::RgbdTextReader reader(text);
    raw::RgbdFrame f;
    while (reader.next(f)) { fn(f); ++n; }
  } else if (fs::is_directory(pngs)) {
    std::set<int> frames;
    const std::regex name(R"(RGB_(\d+)\.png)");
    for (const auto& p : fs::directory_iterator(pngs)) {
      std::smatch m;
      const std::string file = p.path().filename().string();
      if (std::regex_match(file, m, name)) frames.insert(std::stoi(m[1]));
    }
    for (int f : frames) { fn(raw::read_png_pair(pngs, f)); ++n; }
  }
  return n;
}

PerceiveResult perceive_recording(const raw::RecordingEntry& e, const PerceptionOptions& o,
                                  const std::function<void(int)>& progress) {
  const std::string& id = e.label.id;
  const fs::path gt = raw::global_transform_path(e.folder, id);
  const Eigen::Matrix4d t = fs::exists(gt) ? raw::read_global_transform(gt) : Eigen::Matrix4d::Identity();
  std::vector<raw::ObjectTrack> tracks;
  for (std::size_t k = 0; k < e.label.object_types.size(); ++k)
    tracks.push_back(raw::read_object_track(raw::object_track_path(e.folder, id, static_cast<int>(k) + 1)));
  std::vector<raw::CentroidTrack> out(tracks.size());
  PerceiveResult res;

  auto process = [&](const raw::RgbdFrame& f) {
    const TablePlane table = find_table(f, t, o);
    res.tables_missed += !table.found;
    for (std::size_t k = 0; k < tracks.size(); ++k) {
      const int i = tracks[k].index_of(f.frame);
      if (i < 0) throw raw::ParseError(raw::object_track_path(e.folder, id, static_cast<int>(k) + 1), 0, "frame",
                                       "no box for RGB-D frame " + std::to_string(f.frame));
      std::optional<Eigen::Vector3d> prev;
      if (!out[k].empty()) prev = out[k].back().centroid;
      const ObjectCloud c = object_cloud(f, t, table, tracks[k].frames[i].box, o, prev);
      res.occluded += c.occluded();
      out[k].push_back({f.frame, c.centroid, static_cast<int>(c.indices.size())});
    }
    ++res.frames;
    if (progress) progress(f.frame);
  };

  for_each_rgbd_frame(e.folder, id, process);
  if (res.frames == 0) throw raw::ParseError(e.folder, 0, "", "video " + id + " has no RGB-D frames (" +
                                             raw::rgbd_text_path(e.folder, id).filename().string() + " or " + id + "/RGB_<f>.png)");
  fs::create_directories(e.folder / "objects");
  for (std::size_t k = 0; k < out.size(); ++k)
    raw::write_centroids(out[k], raw::centroids_path(e.folder, id, static_cast<int>(k) + 1));
  return res;
}

}  // namespace afford::perception
