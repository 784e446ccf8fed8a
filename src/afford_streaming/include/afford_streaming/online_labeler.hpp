// The labeling stage, online: each video's MRF grows by one segment (its nodes, its edges and the
// temporal link into it) as the segment arrives, and exact MAP runs after every segment, so a
// segment is labeled from the past segments only when it first appears and may be relabeled as
// later segments arrive.
//
// Inference window (LabelerOptions::window = K):
//   K = 0   MAP over the whole video so far. After the video's last segment the MRF is the very
//           graph offline labeling builds from the file (same segments, links, potentials, engine),
//           so the final labels equal learning::label_videos' exactly.
//   K > 0   MAP over the last K segments only. The segment just before the window keeps the labels
//           it had when it left the window (they are final from then on) and conditions the window
//           through its temporal edges (their potentials, with that segment's labels fixed, join
//           the unary scores of the window's first segment). Segments before the window are never
//           relabeled. With K at least the video's length this is the K = 0 labeling.
//
// Scores (per class, per node of every segment an update carries): the node's score given its
// neighbours' MAP labels, unary[k] + sum over its edges of the edge's potential with the neighbour
// at its MAP label (w . phi of every term the node's label enters). The MAP label maximises it
// (MAP is coordinate-wise optimal); it is a score, not a probability.
//
// Each update carries the new segment and every earlier segment whose labels (sub-activity or any
// affordance) changed since it was last reported, with the engine's score, bound, certificate and
// status of the window's MAP and the time inference took.
#pragma once

#include <chrono>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "afford_dataset/video.hpp"
#include "afford_inference/engine.hpp"
#include "afford_learning/model/model_file.hpp"
#include "afford_mrf/feature_map.hpp"
#include "afford_mrf/labeling.hpp"
#include "afford_mrf/potentials.hpp"
#include "afford_streaming/segment_check.hpp"

namespace afford::streaming {

struct LabelerOptions {
  std::string engine = "exact";
  int window = 0;     // 0 = whole video, else the last `window` segments (see above)
  inference::EngineOptions engine_options;
};

// A model ready to label: the weights feature-major and the engine, shared by every video.
// Not copyable: the transposed weights refer to the feature map inside.
class LabelingModel {
 public:
  // Throws std::invalid_argument for an unknown engine or a negative window, and
  // learning::ModelError when w does not have the dimension the model's layout and variant give.
  LabelingModel(learning::MrfModel model, LabelerOptions options = {});
  LabelingModel(const LabelingModel&) = delete;
  LabelingModel& operator=(const LabelingModel&) = delete;

  const learning::MrfModel& model() const { return model_; }
  const dataset::FeatureLayout& layout() const { return model_.layout; }
  const LabelerOptions& options() const { return options_; }
  const mrf::FeatureMap& feature_map() const { return feature_map_; }
  const inference::Engine& engine() const { return *engine_; }
  mrf::Potentials potentials(const dataset::Video& video) const;

 private:
  learning::MrfModel model_;
  LabelerOptions options_;
  mrf::FeatureMap feature_map_;
  std::unique_ptr<mrf::TransposedWeights> weights_;
  std::unique_ptr<inference::Engine> engine_;
};

struct SegmentResult {
  int segment = 0;                              // 0-based
  int sub_activity = dataset::kUnlabeled;       // -1 where the model has no sub-activity nodes
  std::vector<double> sub_activity_scores;      // kNumSubActivities entries, or none
  std::vector<int> affordances;                 // [object slot], -1 where the model has none
  std::vector<std::vector<double>> affordance_scores;  // [object slot][kNumAffordances], or none
};

struct Update {
  std::string video_id;
  int new_segment = 0;        // 0-based index of the segment that triggered the update
  int segments_observed = 0;
  bool is_final = false;      // the video's last segment
  int window_first = 0;       // 0-based first segment of the inference window
  std::vector<SegmentResult> segments;  // the new one and the changed ones, ascending
  double score = 0, bound = 0;
  bool certified = false;
  std::string status;
  double inference_seconds = 0;  // MAP (engine) time
  double total_seconds = 0;      // potentials + MAP + scores
};

// One video being labeled.
class VideoLabeler {
 public:
  VideoLabeler(std::shared_ptr<const LabelingModel> model, std::string video_id, int num_objects);

  // Appends segment number segments_observed() (0-based) and relabels. `link` = the temporal
  // features from the previous segment (none for the first). Throws StreamError (malformed,
  // duplicate after the last segment) and leaves the video unchanged.
  Update add(dataset::Segment segment, std::optional<dataset::TemporalLink> link, bool last);

  const dataset::Video& video() const { return video_; }
  const mrf::Labeling& labels() const { return labels_; }   // latest, every segment so far
  int segments_observed() const { return static_cast<int>(video_.segments.size()); }
  bool finished() const { return finished_; }

 private:
  // The MRF of segments [first, n) (online_labeler.hpp, "Inference window").
  mrf::Potentials window_potentials(int first) const;

  std::shared_ptr<const LabelingModel> model_;
  dataset::Video video_;
  mrf::Labeling labels_;
  bool finished_ = false;
};

// Every video of a stream, keyed by video id: checks order, layout and duplicates, and forgets a
// video after its last segment, keeping only its id and length: a late copy of one of its
// segments is then a duplicate, its segment 1 starts it again (a source replaying its plan).
class StreamLabeler {
 public:
  using Clock = std::chrono::steady_clock;
  explicit StreamLabeler(std::shared_ptr<const LabelingModel> model);

  // `number` is 1-based (the wire's TemporalSegment.index); `layout` the sender's block sizes.
  // Throws StreamError: layout_mismatch, malformed, out_of_order (a segment skipped, a first
  // segment missing, the object count changed), duplicate. The stream's state is then unchanged.
  Update add(const std::string& video_id, int number, int num_objects,
             const dataset::FeatureLayout& layout, dataset::Segment segment,
             std::optional<dataset::TemporalLink> link, bool last, Clock::time_point now = Clock::now());

  struct Abandoned {
    std::string video_id;
    int segments_observed;
    double idle_seconds;
  };
  // Forgets the videos that got no segment for `timeout` before `now` (a video that never ends).
  std::vector<Abandoned> drop_idle(Clock::time_point now, Clock::duration timeout);

  std::size_t open_videos() const { return videos_.size(); }
  const VideoLabeler* find(const std::string& video_id) const;
  const LabelingModel& model() const { return *model_; }

 private:
  struct Open {
    VideoLabeler labeler;
    Clock::time_point last_seen;
  };
  std::shared_ptr<const LabelingModel> model_;
  std::map<std::string, Open> videos_;
  std::map<std::string, int> finished_;   // video id -> its segment count
};

}  // namespace afford::streaming
