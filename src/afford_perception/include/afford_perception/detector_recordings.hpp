// The detectors on recordings: training (`afford train-detector`) and per-class precision and
// recall on held-out subjects. A recording needs its RGB-D frames (<id>_rgbd.txt or <id>/ PNG
// pairs), its skeleton, global transform and object types; the object boxes are the simulator's
// true boxes (objects/<id>_obj<k>_truth.txt, the visible pixels) where present, else the
// annotation boxes <id>_obj<k>.txt.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "afford_perception/detector.hpp"

namespace afford::perception {

struct RecordingFrames {
  std::vector<int> subjects;     // empty: every subject
  int every = 10;                // every N-th RGB-D frame of a video
  int min_visible_pixels = 150;  // true boxes with fewer visible pixels are left out
  double max_hand_occlusion = 0.5;  // ... and those the person hides more of
};

struct LabelledFrame {
  std::string video_id;
  const raw::RgbdFrame* rgbd;
  Eigen::Matrix4d camera_to_world;
  const raw::SkeletonFrame* skeleton;  // null when the skeleton has no such frame
  std::vector<LabelledBox> objects;
};

// Calls `on_frame` for the chosen frames of the chosen subjects' recordings under `root`, sorted
// by video id. Throws raw::ParseError for unreadable files, and when no recording of the subjects
// has RGB-D frames.
int for_each_labelled_frame(const std::filesystem::path& root, const RecordingFrames& which,
                            const std::function<void(const LabelledFrame&)>& on_frame);

DetectorModel train_detector(const std::filesystem::path& root, const RecordingFrames& which,
                             const TrainerOptions& trainer = {}, const DetectorOptions& detector = {},
                             const std::function<void(const std::string& message)>& progress = {});

// Runs detect() on the chosen frames and scores it at IoU >= iou. With use_skeleton false the
// whole table volume is searched (every visible object is a target); with it true only objects
// within hand_radius_mm of a hand count as targets.
DetectionScores evaluate_detector(const DetectorModel& model, const std::filesystem::path& root,
                                  const RecordingFrames& which, double iou, bool use_skeleton,
                                  const DetectorOptions& detector = {},
                                  const std::function<void(const std::string& message)>& progress = {});

}  // namespace afford::perception
