#include "afford_features/recording.hpp"

#include "afford_raw/global_transform.hpp"
#include "afford_raw/parse_error.hpp"

namespace afford::features {

namespace fs = std::filesystem;

Recording load_recording(const raw::RecordingEntry& e) { return load_recording(e, true); }

Recording load_recording(const raw::RecordingEntry& e, bool require_centroids) {
  Recording r;
  r.id = e.label.id;
  r.skeleton = raw::read_skeleton(e.folder / (r.id + ".txt"));
  const fs::path gt = raw::global_transform_path(e.folder, r.id);
  if (fs::exists(gt)) r.transform = raw::read_global_transform(gt);
  for (std::size_t k = 0; k < e.label.object_types.size(); ++k) {
    const int obj = static_cast<int>(k) + 1;
    const fs::path track = raw::object_track_path(e.folder, r.id, obj);
    r.objects.push_back(raw::read_object_track(track));
    for (const auto& f : r.skeleton.frames)
      if (r.objects.back().index_of(f.frame) < 0)
        throw raw::ParseError(track, 0, "frame", "no line for skeleton frame " + std::to_string(f.frame) +
                              " (object and skeleton files must be frame-aligned)");
    const fs::path c = raw::centroids_path(e.folder, r.id, obj);
    if (!fs::exists(c)) {
      if (require_centroids)
        throw raw::ParseError(c, 0, "", "missing object centroids: run perception on the RGB-D frames first");
      r.centroids.emplace_back();
      continue;
    }
    r.centroids.push_back(raw::read_centroids(c));
  }
  return r;
}

}  // namespace afford::features
