// afford_components::Features: the six binned feature maps of each temporal segment, from the
// skeleton and object-track streams (afford_features/online_features.hpp), with the bin
// thresholds stored beside the model (binStumps*.txt; never fitted at run time), published as
// afford_msgs/SegmentFeatures exactly as FeatureSource publishes them (segment_messages.hpp), so
// Labeling consumes them unchanged. A recording streamed and segmented online gives the bits
// `afford featurize --stumps` writes for it.
//
// Parameters (read on configure):
//   stumps_folder       ""   folder with binStumps{Obj,Skel,ObjObj,SkelObj,TemporalObj,TemporalSkel}.txt
//                            (a model's, or a features folder's); required
//   calibration_folder  ""   recordings tree whose <id>_globalTransform.txt give each video's
//                            camera -> world transform; "" or a video without one: identity
//   max_video_frames    54000  frames kept per video (30 min at 30 Hz); later ones are dropped
//   canonical_hand      true   each segment in the canonical hand frame (afford_features/handedness.hpp),
//                            as `afford featurize` by default; false: the frames as recorded
//                            (--recorded-hands). Configure refuses thresholds recorded with the
//                            other frame (the model folder's manifest, or the features folder's
//                            hand_frame.txt): their bits would have the same layout, other meaning.
//   canonical_body      false  true: positions on the body and motion in the person's units
//                            (afford_features/body_units.hpp, `afford featurize --body-units`);
//                            false: millimetres and frames as recorded, featurize's default. Configure
//                            refuses thresholds recorded with the other units (manifest or
//                            body_units.txt), as for canonical_hand.
// Topics:
//   skeleton       afford_msgs/Skeleton           in, reliable, keep all (while Active)
//   object_tracks  afford_msgs/ObjectTrackArray   in, reliable, keep all: every object slot of the video
//   segments       afford_msgs/TemporalSegment    in (Segmentation); a segment is computed once
//                  all its sampled frames have arrived, the last one once the whole video has
//   video_end      afford_msgs/TemporalSegment    in (RecordingSource): the video's last frame; the video
//                  is over once that frame is paired, or when tracks of another video come (the
//                  tracks lag the skeleton by the tracker's delay); without video_end, when
//                  frames of another video come
//   features       afford_msgs/SegmentFeatures    out, reliable, keep all; the occlusion features
//                  (known once the video is over) go with the last segment; labels unknown
// Faults, each dropped, counted (counts()) and logged, the component staying Active: non-finite
// joints or tracks, object slots that change within a video, frames out of order, segments out
// of order or repeated, segments whose frames never arrive (dropped with the video's end), more
// frames than max_video_frames. The features stream stays gapless for Labeling: after a dropped
// segment the next ones are numbered on from the last one sent, linked to it (their frames say
// which segment of the segmentation they are).
#pragma once

#include <afford_msgs/msg/ObjectTrackArray.h>
#include <afford_msgs/msg/SegmentFeatures.h>
#include <afford_msgs/msg/Skeleton.h>
#include <afford_msgs/msg/TemporalSegment.h>

#include <deque>
#include <filesystem>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <string>

#include "afford_components/recording_messages.hpp"
#include "afford_dataset/feature_layout.hpp"
#include "afford_dataset/video.hpp"
#include "afford_features/online_features.hpp"
#include "afford_components/pipeline_component.hpp"

namespace afford_components {

struct FeaturesCounts : StageCounts {   // dropped: problem -> messages dropped
  std::size_t frames = 0, segments = 0, videos_finished = 0;
};

class Features : public PipelineComponent {
 public:
  Features(std::shared_ptr<afford::runtime::Context> ctx, const afford::runtime::NodeOptions& options);
  FeaturesCounts counts() const;

 protected:
  CallbackReturn on_configure(const State&) override;
  CallbackReturn on_activate(const State&) override;
  CallbackReturn on_cleanup(const State&) override;

 private:
  struct Video {
    std::optional<afford::features::OnlineVideoFeatures> features;   // once the first frame pairs up
    std::vector<std::string> object_types;
    std::map<int, afford::raw::SkeletonFrame> skeletons;             // waiting for their tracks
    std::map<int, std::vector<TrackedObject>> tracks;                // waiting for their skeleton
    std::deque<afford_msgs::msg::TemporalSegment> segments;          // waiting for their frames
    afford::dataset::Video done;                                     // the segments so far (bits)
    uint32_t next_index = 1;                                         // of the next segment to arrive
    int last_paired = 0;                                             // frame
    std::optional<int> end_frame;                                    // from video_end
    bool over = false;                                               // every frame is in
    uint64_t arrival = 0;                                            // videos in the order they came
  };
  Video& video(const std::string& id);
  void on_skeleton(const afford_msgs::msg::Skeleton& m);
  void on_tracks(const afford_msgs::msg::ObjectTrackArray& m);
  void on_segment(const afford_msgs::msg::TemporalSegment& m);
  void on_video_end(const afford_msgs::msg::TemporalSegment& m);
  void end_earlier_videos(const Video& current, bool from_tracks);
  void pair_frames(const std::string& id, Video& v);
  void compute_ready(const std::string& id, Video& v);
  // Throws std::invalid_argument when the thresholds' recorded hand frame or body units are not
  // options_'s (the model folder, when `stumps` is one, is loaded once for both).
  void check_recorded_frame(const std::filesystem::path& stumps) const;

  afford::features::BinStumps stumps_;
  afford::dataset::FeatureLayout layout_;
  afford::features::FeatureOptions options_;
  std::map<std::string, Eigen::Matrix4d> transforms_;
  int64_t max_video_frames_ = 54000;
  std::shared_ptr<afford::lifecycle::LifecyclePublisher<afford_msgs::msg::SegmentFeatures>> pub_;
  mutable std::mutex mutex_;
  std::map<std::string, Video> videos_;
  std::set<std::string> finished_;
  uint64_t arrivals_ = 0;
  FeaturesCounts counts_;
};

}  // namespace afford_components
