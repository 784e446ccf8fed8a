// afford_components::FeatureSource: replays a features folder (CAD120.mat of a segmentation) as
// the features stage would emit it, one afford_msgs/SegmentFeatures per segment in video order,
// at the recording's pace (streaming::make_plan).
//
// Parameters (read on configure):
//   features_folder      ../shared/cad120/features/groundtruth   folder with CAD120.mat (or a file)
//   folds_folder         ../shared/cad120/folds                  for `subject`
//   annotations_folder   ../shared/cad120/annotations            label files: frames and pace
//   videos               []      video ids to play, in this order (wins over `subject`); quote
//                                them in YAML ("0510175431"), or they parse as numbers
//   subject              0       1, 3, 4 or 5: that subject's 31 fold videos; 0 with no videos = all
//   rate                 1.0     times the recording's pace; 0 = as fast as the consumers take them
//   segmentation         ""      name sent with each segment; "" = the features folder's name.
//                                Frames come from the label files only for "groundtruth".
//   wait_for_subscribers 1       segments start once `features` has this many subscribers
//   subscriber_grace     0.5     ... and they have been there this many seconds (SubscriberGate:
//                                a reader in another process matches on its side a round trip
//                                after this writer counted it; with DDS Security, after the
//                                crypto token exchange)
// Topics (published while Active):
//   features    afford_msgs/SegmentFeatures  reliable, keep all (nothing is dropped for a slow
//               consumer: the writer keeps every segment until acknowledged)
//   stream_end  std_msgs/Bool true           reliable, transient local, once after the last
//               segment of the last video (a late subscriber still gets it)
// Deactivate pauses (the stream resumes where it stopped, pace re-anchored), cleanup rewinds.
#pragma once

#include <afford_msgs/msg/SegmentFeatures.h>
#include <std_msgs/msg/Bool.h>

#include <chrono>
#include <memory>
#include <optional>
#include <string>

#include "afford_dataset/label_files.hpp"
#include "afford_dataset/video.hpp"
#include "afford_components/pipeline_component.hpp"
#include "afford_components/subscriber_gate.hpp"
#include "afford_streaming/playback_plan.hpp"

namespace afford_components {

class FeatureSource : public PipelineComponent {
 public:
  FeatureSource(std::shared_ptr<afford::runtime::Context> ctx, const afford::runtime::NodeOptions& options);
  ~FeatureSource() override;

  std::size_t segments_published() const { return published_; }
  bool finished() const { return finished_; }
  const afford::streaming::PlaybackPlan* plan() const { return plan_ ? &*plan_ : nullptr; }

 protected:
  CallbackReturn on_configure(const State&) override;
  CallbackReturn on_activate(const State&) override;
  CallbackReturn on_cleanup(const State&) override;

 private:
  void tick();
  bool publish_next();   // false when the writer refused it (retried on the next tick)
  void rewind();
  double due_seconds() const;   // of the next segment

  std::shared_ptr<afford::lifecycle::LifecyclePublisher<afford_msgs::msg::SegmentFeatures>> features_pub_;
  std::shared_ptr<afford::lifecycle::LifecyclePublisher<std_msgs::msg::Bool>> end_pub_;

  double rate_ = 1.0;
  int64_t wait_for_subscribers_ = 1;
  std::string segmentation_;
  std::optional<afford::dataset::Dataset> data_;
  afford::dataset::LabelSet labels_;
  std::optional<afford::streaming::PlaybackPlan> plan_;

  // Position: next video and segment; the stream time played so far; the pace's anchor.
  std::size_t next_video_ = 0, next_segment_ = 0, published_ = 0;
  double played_seconds_ = 0;
  std::chrono::steady_clock::time_point anchor_;
  std::optional<std::chrono::system_clock::time_point> stamp_base_;
  bool finished_ = false, waiting_logged_ = false;
  double subscriber_grace_ = 0.5;
  SubscriberGate gate_;
};

}  // namespace afford_components
