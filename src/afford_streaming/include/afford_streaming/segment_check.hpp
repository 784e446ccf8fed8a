// The checks a streamed segment must pass before it joins a video's MRF: the sizes video.hpp
// guarantees for a whole video (one block per object slot, num_objects x num_objects object pairs
// with the diagonal empty, the temporal link present exactly from the second segment on) and bit
// indices inside their blocks, ascending and unique. A file reader guarantees these for a whole
// video; a stream must check every segment, since a message can say anything.
#pragma once

#include <optional>
#include <stdexcept>
#include <string>

#include "afford_dataset/feature_layout.hpp"
#include "afford_dataset/video.hpp"

namespace afford::streaming {

// What went wrong with one streamed segment, for the log and the drop counters.
enum class Problem {
  LayoutMismatch,   // block sizes or object slots differ from the model's
  Malformed,         // sizes or bit indices that break video.hpp's invariants
  OutOfOrder,      // a segment skipped, or a video's object count changed mid-video
  Duplicate,         // a segment index already labeled
  UnknownVideo,     // a segment of a video that is not (or no longer) being labeled
};
const char* to_string(Problem);

class StreamError : public std::runtime_error {
 public:
  StreamError(Problem problem, std::string video, int segment, const std::string& what);
  Problem problem() const { return problem_; }
  const std::string& video() const { return video_; }
  int segment() const { return segment_; }   // 1-based, as on the wire; 0 when none

 private:
  Problem problem_;
  std::string video_;
  int segment_;
};

// Throws StreamError(malformed) naming the block and the problem. `link` must be present iff the
// segment is not the video's first (`first`).
void check_segment(const dataset::Segment& segment, const std::optional<dataset::TemporalLink>& link,
                   bool first, int num_objects, const dataset::FeatureLayout& layout,
                   const std::string& video, int segment_number);

}  // namespace afford::streaming
