// The playback plan of a features folder: which videos a feature source replays, in which order,
// and for each segment its frame range and the time it is due, so that a recording plays back at
// the pace it was recorded at (CAD-120 was recorded at 30 frames per second).
//
// Pace. A segment is due when its last frame has been recorded: at
//   video_start + end_frame / 30 s
// where video_start is the sum of the durations (last end frame / 30 s) of the videos before it in
// the plan, so the videos follow each other without a pause. A source plays the plan at `rate`
// times that pace (rate 2 = twice as fast); rate 0 = as fast as the consumer takes the segments
// (the pace is then ignored; the stamps keep the recording's times).
//
// Frames. For the ground-truth segmentation the frames are the label files' (labeling.txt:
// segment s of the features is the s-th annotated segment of the video; the features lack the
// last annotated segment of five videos, which only leaves the label file longer). Where frames
// are unknown (automatic segmentations, whose features files record no frames, or a video missing
// from the label files) the fallback spreads the segments evenly over the video's annotated
// length (first to last annotated frame) or, without annotations, gives each segment 30 frames
// (one second); `frames_known` says which, and the plan notes it once per video.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "afford_dataset/label_files.hpp"
#include "afford_dataset/video.hpp"

namespace afford::streaming {

inline constexpr double kFramesPerSecond = 30.0;
inline constexpr int kFallbackSegmentFrames = 30;

struct PlannedSegment {
  int index = 0;            // 0-based within the video
  int start_frame = 0;      // 1-based, inclusive
  int end_frame = 0;        // 1-based, inclusive
  bool frames_known = false;
  double due_seconds = 0;   // from the start of the stream at rate 1 (the stamp)
  bool last_in_video = false;
};

struct PlannedVideo {
  const dataset::Video* video = nullptr;  // into the Dataset the plan was made from
  double start_seconds = 0;               // video_start above
  std::vector<PlannedSegment> segments;   // one per video->segments entry
};

struct PlaybackPlan {
  std::vector<PlannedVideo> videos;
  std::vector<std::string> notes;   // fallbacks taken, one line per video
  std::size_t num_segments() const;
};

// Which videos: explicit ids (in the order given), else a subject's 31 videos (fold k + cvfold k
// of the subject, file order), else every video of the dataset (file order).
struct PlanRequest {
  std::vector<std::string> video_ids;
  int subject = 0;                        // 1, 3, 4 or 5; 0 = not by subject
  std::filesystem::path folds_folder;     // needed for `subject`
  // The label files; null = frames unknown for every video (fallback of 30 frames a segment).
  const dataset::LabelSet* labels = nullptr;
  // The features follow the annotated segments (the ground-truth segmentation): segment s takes
  // the s-th annotated segment's frames. False for an automatic segmentation: the label files
  // then only give each video's span for the fallback.
  bool annotated_segmentation = true;
};

// Throws dataset::Error naming the input for an unknown video id, a subject the folds do not
// have, or a folds folder that cannot be read. `data` must outlive the plan.
PlaybackPlan make_plan(const dataset::Dataset& data, const PlanRequest& request);

// The ids a request selects (the first step of make_plan).
std::vector<std::string> select_videos(const dataset::Dataset& data, const PlanRequest& request);

}  // namespace afford::streaming
