// afford_components::Labeling: the labeling stage on a stream of segments (streaming::StreamLabeler):
// per video, exact MAP over the video so far (or the last `window` segments) after every segment,
// published as afford_msgs/LabelUpdate with the new segment and every earlier one whose labels
// changed.
//
// Parameters (read on configure):
//   model          ""       a model file written by `afford train` / `afford evaluate`
//   engine         "exact"  MAP engine (afford_inference)
//   window         0        0 = the whole video so far; K = the last K segments (online_labeler.hpp)
//   video_timeout  60.0     seconds without a segment after which an unfinished video is dropped
//                           (0 = never)
// Topics:
//   features  afford_msgs/SegmentFeatures  subscribed while Active (so that a source waiting for
//             subscribers starts only when segments will be labeled), reliable, keep all
//   labels    afford_msgs/LabelUpdate      published while Active, reliable, keep all; forwards
//             the occlusion features that come with a video's last segment
// Bad input (a layout or sizes that do not fit the model, malformed contents, a segment out of
// order or duplicated, a video that never ends) is dropped, counted per problem and logged with
// the video id and the problem; the component stays Active. A segment that still arrives while
// the node leaves Active is counted as `inactive` and dropped.
#pragma once

#include <afford_msgs/msg/LabelUpdate.h>
#include <afford_msgs/msg/SegmentFeatures.h>

#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "afford_learning/model/model_file.hpp"
#include "afford_components/pipeline_component.hpp"
#include "afford_streaming/online_labeler.hpp"

namespace afford_components {

// The model the Labeling component runs: the one place that reads it (a model folder format can
// replace this function alone).
afford::learning::MrfModel load_labeling_model(const std::filesystem::path& model);

struct LabelingCounts : StageCounts {   // dropped: streaming::to_string(Problem) -> count
  std::size_t segments_labeled = 0, videos_finished = 0, videos_abandoned = 0;
};

class Labeling : public PipelineComponent {
 public:
  Labeling(std::shared_ptr<afford::runtime::Context> ctx, const afford::runtime::NodeOptions& options);
  ~Labeling() override;
  LabelingCounts counts() const;

 protected:
  CallbackReturn on_configure(const State&) override;
  CallbackReturn on_activate(const State&) override;
  CallbackReturn on_cleanup(const State&) override;

 private:
  void on_segment(const afford_msgs::msg::SegmentFeatures& message);
  void drop_idle_videos();
  void forget(const std::string& video_id);

  std::shared_ptr<afford::lifecycle::LifecyclePublisher<afford_msgs::msg::LabelUpdate>> pub_;

  mutable std::mutex mutex_;   // the subscription and the idle timer may run on two threads
  double video_timeout_ = 60;
  std::unique_ptr<afford::streaming::StreamLabeler> labeler_;
  struct VideoWire {   // what a LabelUpdate repeats of the received segments
    std::vector<afford_msgs::msg::TemporalSegment> segments;
    std::vector<std::string> object_types;
  };
  std::map<std::string, VideoWire> wire_;
  LabelingCounts counts_;
  bool inactive_logged_ = false;
};

}  // namespace afford_components
