#include "afford_assist/recording_truth.hpp"

#include <numeric>
#include <stdexcept>
#include <vector>

#include "afford_dataset/labels.hpp"
#include "afford_segmentation/merge_and_sample.hpp"

namespace afford::assist {

RecordingTruth::RecordingTruth(const std::filesystem::path& root) {
  for (auto& e : raw::find_recordings(root)) entries_.emplace(e.label.id, std::move(e));
  if (entries_.empty()) throw std::invalid_argument("no recordings under " + root.string());
}

void RecordingTruth::fill(TruthSegment& s, int start_frame, int end_frame) const {
  const auto it = entries_.find(s.video_id);
  if (it == entries_.end()) throw std::invalid_argument("video '" + s.video_id + "' is not in the truth's recordings");
  if (start_frame < 1 || end_frame < start_frame)
    throw std::invalid_argument("video '" + s.video_id + "': segment frames " + std::to_string(start_frame) + ".." +
                                std::to_string(end_frame) + " are not a range");
  const auto& e = it->second;
  s.subject = e.label.subject;
  s.activity = dataset::activity_index(e.label.activity).value_or(-1);
  s.sub_activity = -1;
  s.affordances.assign(e.label.object_types.size(), -1);
  std::vector<int> frames(end_frame - start_frame + 1);
  std::iota(frames.begin(), frames.end(), start_frame);
  // One segment, nothing to merge: merge_and_sample only labels it (or drops it: no labelled frame).
  const auto labelled = segmentation::merge_and_sample({frames}, e.intervals, {1, false});
  if (labelled.empty()) return;
  s.sub_activity = dataset::sub_activity_index(labelled.front().sub_activity).value_or(-1);
  const auto& a = labelled.front().affordances;
  for (std::size_t k = 0; k < a.size() && k < s.affordances.size(); ++k)
    s.affordances[k] = dataset::affordance_index(a[k]).value_or(-1);
}

}  // namespace afford::assist
