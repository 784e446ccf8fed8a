// Frame-by-frame playback of CAD-120-format recordings (what `afford simulate` writes, or the
// dataset's own activity folders): the skeleton, the recording's object annotation tracks with
// their per-frame centroids (the paper's ground-truth-tracks setting, standing in for a perception
// stage), and the RGB-D frames where the recording has them (`<id>_rgbd.txt` or the PNG pairs in
// `<id>/`). DDS-free: the RecordingSource component publishes what next() returns.
//
// Time: every video plays at the Kinect's 30 Hz; frame f of a video is due (f - f_first) / 30 s
// after the video's start, and the next video starts one frame period after the last frame of
// the one before, so stream time never goes back.
// The dataset's own recordings have no centroid files (objects/<id>_obj<k>_centroids.txt are
// perception's output): they play with the fallback centroid (0,0,0), 0 points, and a note.
#pragma once

#include <Eigen/Core>

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "afford_features/recording.hpp"
#include "afford_raw/rgbd.hpp"

namespace afford::streaming {

inline constexpr double kRecordingFrameRate = 30.0;   // Hz, the Kinect's (CAD-120 videos)

struct RecordedObject {
  int slot = 0;                  // 1-based object slot k of <id>_obj<k>.txt
  std::string type;              // activityLabel.txt's object type, may be empty
  raw::ObjectFrame box;          // box and tracker transform of this frame
  raw::ObjectCentroid centroid;  // world mm and points (occluded when few)
};

struct RecordedFrame {
  std::string video_id;
  int subject = 0;
  int frame = 0;                 // 1-based, as in the files
  int position = 0;              // 1-based place of the frame in its video
  double due_seconds = 0;        // stream time of this frame
  bool first_in_video = false, last_in_video = false;
  const raw::SkeletonFrame* skeleton = nullptr;   // valid until the player is destroyed
  std::vector<RecordedObject> objects;
  std::optional<raw::RgbdFrame> rgbd;             // when the recording has this frame's images
};

struct PlayerCounters {
  std::size_t frames = 0, images = 0;
  std::size_t videos_skipped = 0;     // could not be loaded (notes say why)
  std::size_t image_errors = 0;       // RGB-D frames that could not be read (notes say why)
};

class RecordingPlayer {
 public:
  // Every recording under `root` (find_recordings), or the ids in `videos` in that order.
  // A video whose files do not load is skipped with a note; ParseError (raw::ParseError) when
  // `videos` names one that is not there or nothing at all can be played.
  RecordingPlayer(const std::filesystem::path& root, const std::vector<std::string>& videos = {});
  ~RecordingPlayer();
  RecordingPlayer(RecordingPlayer&&) noexcept;
  RecordingPlayer& operator=(RecordingPlayer&&) noexcept;

  // The next frame in stream order; false once every video is over.
  bool next(RecordedFrame& out);
  // Decode the RGB-D frames up to `frames` ahead of next() on a thread of the player's own (an
  // OrderedPrefetch: in stream order, none lost, a bad frame's error in its place), from the frame
  // next() returns next on; 0 (the default) decodes in next(). The recording source sets it so
  // that PNG decoding overlaps the publishing and the stages downstream.
  void set_decode_ahead(std::size_t frames);
  // Stream time of the frame next() returns next (the last frame's when over).
  double next_due_seconds() const;
  bool finished() const;
  void rewind();

  const std::vector<features::Recording>& recordings() const;
  const PlayerCounters& counters() const { return counters_; }
  // Human-readable notes on what was skipped and why, oldest first; take_notes() empties them.
  std::vector<std::string> take_notes();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  PlayerCounters counters_;
};

}  // namespace afford::streaming
