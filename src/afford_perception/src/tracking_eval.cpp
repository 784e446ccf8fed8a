#include "afford_perception/tracking_eval.hpp"

#include <algorithm>

#include "afford_perception/detection.hpp"

namespace afford::perception {

namespace {
ImageBox box_of(const raw::ObjectFrame& f) { return {f.box[0], f.box[1], f.box[2], f.box[3]}; }

double frame_overlap(const raw::ObjectTrack& tracked, const raw::ObjectFrame& ref) {
  const int i = tracked.index_of(ref.frame);
  return i < 0 ? 0 : overlap(box_of(tracked.frames[static_cast<std::size_t>(i)]), box_of(ref));
}
}  // namespace

OverlapCounts& OverlapCounts::operator+=(const OverlapCounts& o) {
  frames += o.frames; at40 += o.at40; at20 += o.at20; at10 += o.at10;
  return *this;
}

OverlapCounts overlap_counts(const raw::ObjectTrack& tracked, const raw::ObjectTrack& reference) {
  OverlapCounts c;
  for (const raw::ObjectFrame& r : reference.frames) {
    const double o = frame_overlap(tracked, r);
    ++c.frames;
    c.at40 += o >= 0.4;
    c.at20 += o >= 0.2;
    c.at10 += o >= 0.1;
  }
  return c;
}

MissCounts& MissCounts::operator+=(const MissCounts& o) {
  not_visible += o.not_visible; no_track += o.no_track; wrong_object += o.wrong_object;
  too_big += o.too_big; too_small += o.too_small; off += o.off; occluded += o.occluded; lost += o.lost;
  return *this;
}

MissCounts classify_misses(const raw::ObjectTrack* tracked, const raw::ObjectTrack& reference,
                           const std::vector<const raw::ObjectTrack*>& others, const std::vector<int>& lost_frames,
                           double threshold) {
  MissCounts c;
  for (const raw::ObjectFrame& r : reference.frames) {
    const ImageBox truth = box_of(r);
    const int i = tracked ? tracked->index_of(r.frame) : -1;
    const ImageBox box = i < 0 ? ImageBox{0, 0, -1, -1} : box_of(tracked->frames[static_cast<std::size_t>(i)]);
    if (overlap(box, truth) >= threshold) continue;
    const double visible = r.transform[0], unoccluded = r.transform[1];
    if (unoccluded > 0 && 1 - visible / unoccluded >= 0.3) ++c.occluded;
    if (std::binary_search(lost_frames.begin(), lost_frames.end(), r.frame)) ++c.lost;
    const bool shown = r.box != std::array<double, 4>{0, 0, 0, 0};
    const ImageBox inter{std::max(box.x1, truth.x1), std::max(box.y1, truth.y1), std::min(box.x2, truth.x2),
                         std::min(box.y2, truth.y2)};
    bool other = false;
    for (const raw::ObjectTrack* o : others) {
      const int j = o ? o->index_of(r.frame) : -1;
      other = other || (j >= 0 && overlap(box, box_of(o->frames[static_cast<std::size_t>(j)])) >= threshold);
    }
    if (!shown) ++c.not_visible;
    else if (box.area() <= 0) ++c.no_track;
    else if (other) ++c.wrong_object;
    else if (inter.area() >= 0.7 * truth.area()) ++c.too_big;
    else if (inter.area() >= 0.7 * box.area()) ++c.too_small;
    else ++c.off;
  }
  return c;
}

std::vector<int> match_tracks(const std::vector<raw::ObjectTrack>& tracked, const std::vector<raw::ObjectTrack>& reference) {
  struct Pair { double mean; std::size_t t, r; };
  std::vector<Pair> pairs;
  for (std::size_t r = 0; r < reference.size(); ++r)
    for (std::size_t t = 0; t < tracked.size(); ++t) {
      double sum = 0;
      for (const raw::ObjectFrame& f : reference[r].frames) sum += frame_overlap(tracked[t], f);
      if (sum > 0) pairs.push_back({sum / static_cast<double>(reference[r].frames.size()), t, r});
    }
  std::sort(pairs.begin(), pairs.end(), [](const Pair& a, const Pair& b) { return a.mean > b.mean; });
  std::vector<int> out(reference.size(), -1);
  std::vector<bool> used(tracked.size(), false);
  for (const Pair& p : pairs) {
    if (out[p.r] >= 0 || used[p.t]) continue;
    out[p.r] = static_cast<int>(p.t);
    used[p.t] = true;
  }
  return out;
}

std::filesystem::path reference_track_path(const std::filesystem::path& dir, const std::string& id, int k) {
  const std::string name = id + "_obj" + std::to_string(k) + "_truth.txt";
  for (const std::filesystem::path& truth : {dir / "objects" / name, dir / name})
    if (std::filesystem::exists(truth)) return truth;
  return raw::object_track_path(dir, id, k);
}

}  // namespace afford::perception
