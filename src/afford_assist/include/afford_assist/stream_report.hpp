// Scoring one run of the assistive pipeline from what it published: the ground truth that the
// features carry (SegmentFeatures.true_*), the labeling stage's updates, the activity estimates
// and the planner's tasks, collected per video; the report gives, per video and in total, the
// true and estimated activity, the task planned (whether it acts and why) and the labeling
// accuracy of the stream:
//   causal: each segment's first published label (what was known when the segment ended);
//   final:  the labels after the video's last segment (what offline labeling gives).
// Accuracy as label_accuracy.hpp counts it. DDS-free: `afford assist report` feeds it its messages.
#pragma once

#include <map>
#include <ostream>
#include <string>
#include <vector>

#include "afford_assist/label_accuracy.hpp"
#include "afford_assist/streamed_labeling.hpp"

namespace afford::assist {

struct TruthSegment {
  std::string video_id;
  int index = 0;                 // 1-based
  bool last_in_video = false;
  int sub_activity = -1;         // -1 = unknown
  std::vector<int> affordances;  // per object, -1 = unknown
  int activity = -1;
  int subject = 0;
};

struct ActivityView {
  std::string video_id;
  int activity = -1;
  int segments_observed = 0;
  bool is_final = false;
};

struct PlanView {
  std::string video_id;
  int task = 0;
  std::string description;
  int activity = -1;
  bool act = false;
  std::string reason;
  int segments_observed = 0;
  bool is_final = false;
};

struct VideoReport {
  std::string video_id;
  int subject = 0;
  int true_activity = -1;
  int estimated_activity = -1;   // the last estimate received
  bool estimate_final = false;
  bool has_plan = false;
  PlanView plan;                 // the last plan received
  int segments_truth = 0;        // segments whose features (with the truth) were seen
  int segments_labeled = 0;
  Accuracy sub_activity_causal, sub_activity_final, affordance_causal, affordance_final;
};

struct StreamReport {
  std::vector<VideoReport> videos;  // in the order first seen
  bool stream_ended = false;
  std::vector<std::string> incomplete;  // videos without a final plan, or never ended
  std::vector<std::string> rejected;    // inputs that could not be used, one line each
  Accuracy activity;                    // videos with a known true activity and an estimate
  int acted = 0;                        // final plans that act
  Accuracy sub_activity_causal, sub_activity_final, affordance_causal, affordance_final;
};

class StreamScore {
 public:
  // Each add_* throws std::invalid_argument naming the video and the problem for input it cannot
  // use (and then ignores it); the caller counts and logs it, and add_rejected records it.
  void add_truth(const TruthSegment& s);
  void add_labels(const LabelUpdateView& u);
  void add_activity(const ActivityView& a);
  void add_plan(const PlanView& p);
  void add_rejected(const std::string& line) { rejected_.push_back(line); }
  void end_stream() { ended_ = true; }

  bool stream_ended() const { return ended_; }
  // The stream is over: stream_end seen, and every video with truth has its last segment's
  // truth and a final plan.
  bool complete() const;
  int videos() const { return static_cast<int>(order_.size()); }
  StreamReport report() const;

 private:
  struct Video {
    std::vector<TruthSegment> truth;  // by index - 1 (index 0 = not seen)
    bool truth_ended = false;
    StreamedLabeling labels;
    ActivityView activity;
    bool has_activity = false;
    PlanView plan;
    bool has_plan = false;
  };
  Video& video(const std::string& id);

  std::vector<std::string> order_;
  std::map<std::string, Video> videos_;
  std::vector<std::string> rejected_;
  bool ended_ = false;
};

// The report as a table a person reads: one row per video, then totals and what was incomplete
// or rejected.
void write_report(std::ostream& out, const StreamReport& report);

}  // namespace afford::assist
