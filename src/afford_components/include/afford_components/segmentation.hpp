// afford_components::Segmentation: online temporal segmentation of the skeleton stream
// (afford_segmentation/online_segmentation.hpp): the graph-based method (Felzenszwalb on the
// chain of frames, the paper's "Temporal Segmentation") or uniform segments, merged and sampled as
// the offline tools do; each segment goes out once its boundary can no longer change, so a whole
// video streamed gives exactly the segments of `afford segment` on its recording.
//
// Parameters (read on configure):
//   method             graph       graph | uniform
//   graph_method       1           1: joint-position distance, 2: its rate of change
//   k                  500.0       Felzenszwalb's k
//   filter             median      median | none | sequential_minimum (the released code's)
//   distance           euclidean   euclidean | squared (the released code's)
//   drop_last_frame    false       the released code never assigns a video's last frame
//   float_weights      false       the released code's 32-bit weights
//   max_segment_length 50          graph segments are cut every this many frames (0: never)
//   uniform_size       20          uniform: frames a segment
//   uniform_offset     0           uniform: a first segment of this many frames
//   min_length         4           shorter segments are merged into a neighbour (mergeAndSampleSegments)
//   max_lookahead      300         frames after the last boundary before a cut is forced (0: never;
//                                  a forced cut is counted and logged: that video may differ from offline)
// Topics:
//   skeleton   afford_msgs/Skeleton         in, reliable, keep all (while Active)
//   video_end  afford_msgs/TemporalSegment  in: a video's last frame (RecordingSource); the video
//              is finished once that frame has arrived
//   segments   afford_msgs/TemporalSegment  out, reliable, keep all; segmentation = "m1_k500",
//              "uniform_20", ...: which method made it; stamp = its last frame's
// Faults, each dropped, counted (counts()) and logged, the component staying Active: a frame with
// non-finite values (NaN joints), frame 0, a frame not after the previous one of its video, a
// frame of a video already finished; a video that never ends still gives segments (the
// look-ahead bound), and one left without its video_end while other videos play is finished after
// max_lookahead frames of them (counted as ended without video_end).
#pragma once

#include <afford_msgs/msg/Skeleton.h>
#include <afford_msgs/msg/TemporalSegment.h>

#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <string>

#include "afford_components/pipeline_component.hpp"
#include "afford_segmentation/online_segmentation.hpp"

namespace afford_components {

struct SegmentationCounts : StageCounts {   // dropped: problem -> frames dropped
  std::size_t frames = 0, segments = 0, videos_finished = 0, forced_cuts = 0;
  std::size_t videos_without_end = 0;
};

class Segmentation : public PipelineComponent {
 public:
  Segmentation(std::shared_ptr<afford::runtime::Context> ctx, const afford::runtime::NodeOptions& options);
  SegmentationCounts counts() const;

 protected:
  CallbackReturn on_configure(const State&) override;
  CallbackReturn on_activate(const State&) override;
  CallbackReturn on_cleanup(const State&) override;

 private:
  struct Video {
    afford::segmentation::OnlineSegmenter segmenter;
    std::optional<uint32_t> end_frame;            // from video_end
    std::map<int, std::pair<builtin_interfaces::msg::Time, std::string>> stamps;   // frame -> stamp, frame_id
    std::size_t last_seen = 0;                    // counts_.frames when its last frame came
  };
  void on_skeleton(const afford_msgs::msg::Skeleton& m);
  void on_video_end(const afford_msgs::msg::TemporalSegment& m);
  void publish(const std::string& id, Video& v, const std::vector<afford::segmentation::OnlineSegment>& segments);
  void finish(const std::string& id);
  void finish_forgotten(const std::string& playing);

  afford::segmentation::OnlineOptions options_;
  std::string name_;
  std::shared_ptr<afford::lifecycle::LifecyclePublisher<afford_msgs::msg::TemporalSegment>> pub_;
  mutable std::mutex mutex_;
  std::map<std::string, Video> videos_;
  std::map<std::string, uint32_t> early_ends_;    // video_end before any frame of the video
  std::set<std::string> finished_;
  SegmentationCounts counts_;
};

}  // namespace afford_components
