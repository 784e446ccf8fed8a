// Scoring a stream of label updates against the ground truth: the causal labels (each segment's
// labels when first published, from the segments before it and itself only) and the final labels
// (the latest published, after the video's last segment), as micro accuracy of the sub-activity
// nodes and of the affordance nodes, counted by afford_assist/label_accuracy.hpp (unlabelled true
// nodes skipped, a node without a prediction wrong), as `afford assist report` counts them.
#pragma once

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "afford_dataset/video.hpp"

namespace afford::streaming {

struct Accuracy {
  long sub_activity_right = 0, sub_activity_total = 0;
  long affordance_right = 0, affordance_total = 0;
  double sub_activity() const { return sub_activity_total ? double(sub_activity_right) / sub_activity_total : 0; }
  double affordance() const { return affordance_total ? double(affordance_right) / affordance_total : 0; }
  void add(const dataset::Segment& truth, int sub_activity, const std::vector<int>& affordances);
};

class StreamAccuracy {
 public:
  // One segment's labels as an update publishes them (0-based segment).
  void observe(const std::string& video_id, int segment, int sub_activity, std::vector<int> affordances);

  struct Labels {
    int sub_activity = -1;
    std::vector<int> affordances;
  };
  const Labels* first(const std::string& video_id, int segment) const;
  const Labels* latest(const std::string& video_id, int segment) const;

  // Over every segment of `videos`; a segment never published counts as wrong (no prediction is
  // not a right one), so a lost update lowers the figures.
  Accuracy causal_accuracy(const std::vector<const dataset::Video*>& videos) const;
  Accuracy final_accuracy(const std::vector<const dataset::Video*>& videos) const;

 private:
  Accuracy score(const std::vector<const dataset::Video*>& videos, bool first_labels) const;
  std::map<std::pair<std::string, int>, std::pair<Labels, Labels>> labels_;  // first, latest
};

}  // namespace afford::streaming
