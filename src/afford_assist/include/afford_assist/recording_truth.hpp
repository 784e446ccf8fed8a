// The ground truth of a recording tree (what `afford simulate` writes, or CAD-120's own activity
// folders: activityLabel.txt and labeling.txt) for segments that a live segmentation cut, so
// that a run of the RGB-D path, whose messages carry no truth, can be scored against it.
// A segment's true sub-activity and affordances are those of the labelled interval covering most
// of its frames (ties: the earlier interval), the rule `afford segment` uses to label the segments
// it writes for training (afford_segmentation/merge_and_sample.hpp); the activity and subject
// are the recording's. DDS-free: `afford assist report --truth` feeds it the segments' frames.
#pragma once

#include <filesystem>
#include <map>
#include <string>

#include "afford_assist/stream_report.hpp"
#include "afford_raw/recording_folders.hpp"

namespace afford::assist {

class RecordingTruth {
 public:
  // Every recording under `root` (raw::find_recordings); raw::ParseError for unreadable label
  // files, std::invalid_argument when there is none.
  explicit RecordingTruth(const std::filesystem::path& root);

  // Sets s.subject, s.activity, s.sub_activity and s.affordances (per object, -1 where an object
  // has no known affordance) for frames start_frame..end_frame of video s.video_id.
  // std::invalid_argument naming the video when the tree does not hold it or the frame range is
  // empty; a range without a labelled frame leaves the sub-activity and affordances unknown (-1).
  void fill(TruthSegment& s, int start_frame, int end_frame) const;

  std::size_t videos() const { return entries_.size(); }

 private:
  std::map<std::string, raw::RecordingEntry> entries_;
};

}  // namespace afford::assist
