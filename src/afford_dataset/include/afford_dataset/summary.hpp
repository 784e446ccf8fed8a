// Facts about a Dataset that a person checks first (what `afford dataset info` prints): counts,
// objects per video, label histograms.
#pragma once

#include <map>
#include <ostream>
#include <vector>

#include "afford_dataset/labels.hpp"
#include "afford_dataset/video.hpp"

namespace afford::dataset {

struct Summary {
  int videos = 0;
  int segments = 0;
  int temporal_links = 0;
  int object_segments = 0;               // sum over segments of the video's objects
  int unlabeled_object_segments = 0;
  int min_segments = 0;                  // per video
  int max_segments = 0;                  // per video
  std::map<int, int> objects_per_video;  // objects -> videos
  std::map<int, int> videos_per_subject; // subject (0 = unknown) -> videos
  std::vector<int> sub_activity_histogram = std::vector<int>(kNumSubActivities, 0);
  std::vector<int> affordance_histogram = std::vector<int>(kNumAffordances, 0);
  std::vector<int> activity_histogram = std::vector<int>(kNumActivities, 0);  // per video
  int unlabeled_sub_activities = 0;
  int videos_without_activity = 0;
  double mean_ones_per_segment = 0;      // 1-bits of a segment's node + edge features, average
};

Summary summarize(const Dataset& dataset);
void print_summary(const Dataset& dataset, const Summary& summary, std::ostream& out);

}  // namespace afford::dataset
