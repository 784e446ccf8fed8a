// One video's labeling as the labeling stage streams it: after each segment, the labels of the
// new segment and of every earlier segment whose labels changed (LabelUpdate). StreamedLabeling
// applies those updates and keeps both views a stream can be scored on:
//   current(): the labels as they stand now (after the last segment: the final labeling, the
//              one offline labeling of the whole video gives);
//   first():   each segment's first published label (what a causal system knew at the time).
// DDS-free: the components and the `afford assist report` verb convert their messages to
// SegmentUpdate and LabelUpdateView.
#pragma once

#include <string>
#include <vector>

#include "afford_mrf/labeling.hpp"

namespace afford::assist {

inline constexpr int kUnknownLabel = 255;  // afford_msgs Labels_Constants::UNKNOWN

struct SegmentUpdate {
  int index = 0;                  // 1-based
  int sub_activity = -1;          // 0-based, -1 = none
  std::vector<int> affordances;   // per object slot, -1 = none
};

// What one LabelUpdate says, without the message.
struct LabelUpdateView {
  std::string video_id;
  int segments_observed = 0;      // segments labeled so far, including the new one
  int new_segment = 0;            // 1-based
  bool is_final = false;
  std::vector<SegmentUpdate> segments;  // new and changed, ascending
  std::vector<double> occlusion;        // empty until the last segment
};

// A message label (0..classes-1, or 255 = unknown) as a label id (-1 = none); throws
// std::invalid_argument naming `what` for anything else.
int label_from_message(int value, int classes, const std::string& what);

class StreamedLabeling {
 public:
  explicit StreamedLabeling(std::string video_id = "") : video_id_(std::move(video_id)) {}

  // Applies one update. Throws std::invalid_argument naming the video and the problem, and then
  // leaves the labeling as it was: another video's update, an update after the final one, a
  // segment count that does not follow the last one (out of order, repeated, skipped), the new
  // segment missing from `segments`, indices out of 1..segments_observed or not ascending,
  // labels out of range, a segment whose object count differs from the video's.
  // segments_observed == 1 on a video already seen restarts it (the video is replayed).
  void apply(const LabelUpdateView& update);

  const std::string& video_id() const { return video_id_; }
  int segments() const { return static_cast<int>(current_.sub_activity.size()); }
  int num_objects() const { return num_objects_; }
  bool is_final() const { return final_; }
  const mrf::Labeling& current() const { return current_; }
  const mrf::Labeling& first() const { return first_; }
  const std::vector<double>& occlusion() const { return occlusion_; }

 private:
  std::string video_id_;
  int num_objects_ = -1;  // unknown until the first segment
  bool final_ = false;
  mrf::Labeling current_, first_;
  std::vector<double> occlusion_;
};

}  // namespace afford::assist
