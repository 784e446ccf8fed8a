#include "afford_assist/streamed_labeling.hpp"

#include <stdexcept>

#include "afford_dataset/labels.hpp"

namespace afford::assist {

int label_from_message(int value, int classes, const std::string& what) {
  if (value == kUnknownLabel) return -1;
  if (value < 0 || value >= classes)
    throw std::invalid_argument(what + " " + std::to_string(value) + " is not a label (0.." +
                                std::to_string(classes - 1) + " or 255 = unknown)");
  return value;
}

void StreamedLabeling::apply(const LabelUpdateView& u) {
  const std::string who = "video " + (u.video_id.empty() ? std::string("''") : u.video_id);
  auto fail = [&](const std::string& what) { throw std::invalid_argument(who + ": " + what); };
  if (video_id_.empty()) video_id_ = u.video_id;
  if (u.video_id != video_id_) fail("update for another video (this is " + video_id_ + ")");
  const bool restart = u.segments_observed == 1 && segments() > 0;
  const int before = restart ? 0 : segments();
  if (final_ && !restart) fail("segment " + std::to_string(u.new_segment) + " after the video's last segment");
  if (u.segments_observed != before + 1)
    fail("segments_observed " + std::to_string(u.segments_observed) + " does not follow " +
         std::to_string(before) + " (out of order, repeated or a segment lost)");
  if (u.new_segment != u.segments_observed)
    fail("new_segment " + std::to_string(u.new_segment) + " is not segments_observed " +
         std::to_string(u.segments_observed));
  int objects = restart ? -1 : num_objects_;
  int previous = 0;
  bool has_new = false;
  for (const auto& s : u.segments) {
    if (s.index < 1 || s.index > u.segments_observed)
      fail("segment index " + std::to_string(s.index) + " outside 1.." + std::to_string(u.segments_observed));
    if (s.index <= previous) fail("segment indices not ascending (" + std::to_string(s.index) + " after " +
                                  std::to_string(previous) + ")");
    previous = s.index;
    has_new = has_new || s.index == u.new_segment;
    const std::string where = "segment " + std::to_string(s.index);
    if (s.sub_activity < -1 || s.sub_activity >= dataset::kNumSubActivities)
      fail(where + ": sub-activity " + std::to_string(s.sub_activity) + " out of range");
    for (int a : s.affordances)
      if (a < -1 || a >= dataset::kNumAffordances)
        fail(where + ": affordance " + std::to_string(a) + " out of range");
    if (objects < 0) objects = static_cast<int>(s.affordances.size());
    if (static_cast<int>(s.affordances.size()) != objects)
      fail(where + ": " + std::to_string(s.affordances.size()) + " objects, the video has " +
           std::to_string(objects));
  }
  if (!has_new) fail("the new segment " + std::to_string(u.new_segment) + " has no labels");

  // Valid: apply.
  if (restart) {
    current_ = {};
    first_ = {};
    occlusion_.clear();
    final_ = false;
  }
  num_objects_ = objects;
  current_.sub_activity.resize(u.segments_observed, -1);
  current_.affordance.resize(u.segments_observed);
  first_.sub_activity.resize(u.segments_observed, -1);
  first_.affordance.resize(u.segments_observed);
  for (const auto& s : u.segments) {
    const size_t k = static_cast<size_t>(s.index - 1);
    current_.sub_activity[k] = s.sub_activity;
    current_.affordance[k] = s.affordances;
    if (s.index == u.new_segment) {  // its first label
      first_.sub_activity[k] = s.sub_activity;
      first_.affordance[k] = s.affordances;
    }
  }
  if (!u.occlusion.empty()) occlusion_ = u.occlusion;
  final_ = u.is_final;
}

}  // namespace afford::assist
