#include "afford_streaming/playback_plan.hpp"

#include <algorithm>

#include "afford_dataset/error.hpp"
#include "afford_dataset/folds.hpp"

namespace afford::streaming {

std::size_t PlaybackPlan::num_segments() const {
  std::size_t n = 0;
  for (const auto& v : videos) n += v.segments.size();
  return n;
}

std::vector<std::string> select_videos(const dataset::Dataset& data, const PlanRequest& r) {
  if (!r.video_ids.empty()) return r.video_ids;
  if (r.subject == 0) {
    std::vector<std::string> all;
    for (const auto& v : data.videos) all.push_back(v.id);
    return all;
  }
  const auto folds = dataset::read_folds(r.folds_folder, data);
  for (const auto& f : folds.folds)
    if (f.subject == r.subject) return f.test();
  throw dataset::Error(r.folds_folder.string(), "",
                       "no fold holds the videos of subject " + std::to_string(r.subject) +
                           " (CAD-120 has subjects 1, 3, 4 and 5)");
}

namespace {

// The label file's frames for each segment, when it has at least as many segments as the video.
bool annotated_frames(const dataset::LabeledVideo* labeled, PlannedVideo& pv) {
  if (!labeled || labeled->segments.size() < pv.segments.size()) return false;
  for (std::size_t s = 0; s < pv.segments.size(); ++s) {
    pv.segments[s].start_frame = labeled->segments[s].start_frame;
    pv.segments[s].end_frame = labeled->segments[s].end_frame;
    pv.segments[s].frames_known = true;
  }
  return true;
}

// Even spread over [first, last] (the annotated span), or 30 frames a segment from frame 1.
void fallback_frames(const dataset::LabeledVideo* labeled, PlannedVideo& pv) {
  const int n = static_cast<int>(pv.segments.size());
  int first = 1, last = n * kFallbackSegmentFrames;
  if (labeled && !labeled->segments.empty()) {
    first = labeled->segments.front().start_frame;
    last = std::max(first + n - 1, labeled->segments.back().end_frame);
  }
  const double length = last - first + 1;
  for (int s = 0; s < n; ++s) {
    pv.segments[s].start_frame = first + static_cast<int>(length * s / n);
    pv.segments[s].end_frame = first + static_cast<int>(length * (s + 1) / n) - 1;
    pv.segments[s].frames_known = false;
  }
}

}  // namespace

PlaybackPlan make_plan(const dataset::Dataset& data, const PlanRequest& r) {
  PlaybackPlan plan;
  double clock = 0;
  for (const auto& id : select_videos(data, r)) {
    const auto* video = data.find(id);
    if (!video) throw dataset::Error(data.source, id, "not in the features (asked for by the plan)");
    if (video->segments.empty()) {
      plan.notes.push_back("video " + id + ": no segments, left out of the plan");
      continue;
    }
    PlannedVideo pv;
    pv.video = video;
    pv.start_seconds = clock;
    pv.segments.resize(video->segments.size());
    const auto* labeled = r.labels ? r.labels->find(id) : nullptr;
    if (!(r.annotated_segmentation && annotated_frames(labeled, pv))) {
      fallback_frames(labeled, pv);
      plan.notes.push_back(
          "video " + id + ": frames unknown, " +
          (labeled ? "segments spread evenly over the annotated frames " +
                         std::to_string(pv.segments.front().start_frame) + "-" +
                         std::to_string(pv.segments.back().end_frame)
                   : std::to_string(kFallbackSegmentFrames) + " frames a segment"));
    }
    for (std::size_t s = 0; s < pv.segments.size(); ++s) {
      auto& ps = pv.segments[s];
      ps.index = static_cast<int>(s);
      ps.last_in_video = s + 1 == pv.segments.size();
      // Never earlier than the segment before (label files have overlaps).
      const double due = clock + ps.end_frame / kFramesPerSecond;
      ps.due_seconds = s == 0 ? due : std::max(due, pv.segments[s - 1].due_seconds);
    }
    clock = pv.segments.back().due_seconds;
    plan.videos.push_back(std::move(pv));
  }
  return plan;
}

}  // namespace afford::streaming
