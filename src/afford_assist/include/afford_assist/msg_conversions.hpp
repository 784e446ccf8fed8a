// The afford_msgs messages of the assistive pipeline as afford_assist's plain structs: the one
// place that maps their fields (the library itself never sees a message; this header-only
// adapter is for the components and the `afford assist` verb, which link afford_msgs).
// Labels out of range throw std::invalid_argument naming the field.
#pragma once

#include <afford_msgs/msg/ActivityEstimate.h>
#include <afford_msgs/msg/AssistiveTask.h>
#include <afford_msgs/msg/LabelUpdate.h>
#include <afford_msgs/msg/SegmentFeatures.h>

#include <string>

#include "afford_assist/stream_report.hpp"
#include "afford_assist/streamed_labeling.hpp"
#include "afford_dataset/labels.hpp"

namespace afford::assist {

inline LabelUpdateView view_of(const afford_msgs::msg::LabelUpdate& m) {
  LabelUpdateView u;
  u.video_id = m.video_id();
  u.segments_observed = static_cast<int>(m.segments_observed());
  u.new_segment = static_cast<int>(m.new_segment());
  u.is_final = m.is_final();
  u.occlusion = m.occlusion();
  for (const auto& s : m.segments()) {
    SegmentUpdate su;
    su.index = static_cast<int>(s.segment().index());
    const std::string where = "segment " + std::to_string(su.index);
    su.sub_activity = label_from_message(s.sub_activity(), dataset::kNumSubActivities, where + ": sub-activity");
    for (const auto& o : s.objects())
      su.affordances.push_back(label_from_message(o.affordance(), dataset::kNumAffordances, where + ": affordance"));
    u.segments.push_back(std::move(su));
  }
  return u;
}

// The ground truth a features message carries (for scoring only).
inline TruthSegment truth_of(const afford_msgs::msg::SegmentFeatures& m) {
  TruthSegment t;
  t.video_id = m.segment().video_id();
  t.index = static_cast<int>(m.segment().index());
  t.last_in_video = m.segment().last_in_video();
  const std::string where = "segment " + std::to_string(t.index);
  t.sub_activity = label_from_message(m.true_sub_activity(), dataset::kNumSubActivities, where + ": true sub-activity");
  for (uint8_t a : m.true_affordances())
    t.affordances.push_back(label_from_message(a, dataset::kNumAffordances, where + ": true affordance"));
  t.activity = label_from_message(m.true_activity(), dataset::kNumActivities, "true activity");
  t.subject = m.subject();
  return t;
}

inline ActivityView view_of(const afford_msgs::msg::ActivityEstimate& m) {
  return {m.video_id(), label_from_message(m.activity(), dataset::kNumActivities, "activity"),
          static_cast<int>(m.segments_observed()), m.is_final()};
}

inline PlanView view_of(const afford_msgs::msg::AssistiveTask& m) {
  PlanView p;
  p.video_id = m.video_id();
  p.task = m.task();
  p.description = m.description();
  p.activity = label_from_message(m.activity(), dataset::kNumActivities, "activity");
  p.act = m.act();
  p.reason = m.reason();
  p.segments_observed = static_cast<int>(m.segments_observed());
  p.is_final = m.is_final();
  return p;
}

}  // namespace afford::assist
