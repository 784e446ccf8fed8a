#include "afford_streaming/stream_accuracy.hpp"

#include "afford_assist/label_accuracy.hpp"

namespace afford::streaming {

void Accuracy::add(const dataset::Segment& truth, int sub_activity, const std::vector<int>& affordances) {
  assist::LabelAccuracy a;   // the one count, shared with `afford assist report`
  a.add(truth.sub_activity, truth.affordances, sub_activity, affordances);
  sub_activity_right += a.sub_activity.correct;
  sub_activity_total += a.sub_activity.total;
  affordance_right += a.affordance.correct;
  affordance_total += a.affordance.total;
}

void StreamAccuracy::observe(const std::string& video_id, int segment, int sub_activity,
                             std::vector<int> affordances) {
  Labels l{sub_activity, std::move(affordances)};
  const auto key = std::make_pair(video_id, segment);
  auto it = labels_.find(key);
  if (it == labels_.end())
    labels_.emplace(key, std::make_pair(l, l));
  else
    it->second.second = std::move(l);
}

const StreamAccuracy::Labels* StreamAccuracy::first(const std::string& id, int segment) const {
  const auto it = labels_.find({id, segment});
  return it == labels_.end() ? nullptr : &it->second.first;
}

const StreamAccuracy::Labels* StreamAccuracy::latest(const std::string& id, int segment) const {
  const auto it = labels_.find({id, segment});
  return it == labels_.end() ? nullptr : &it->second.second;
}

Accuracy StreamAccuracy::score(const std::vector<const dataset::Video*>& videos, bool first_labels) const {
  Accuracy a;
  static const Labels none;
  for (const auto* v : videos)
    for (std::size_t s = 0; s < v->segments.size(); ++s) {
      const Labels* l = first_labels ? first(v->id, static_cast<int>(s)) : latest(v->id, static_cast<int>(s));
      a.add(v->segments[s], (l ? *l : none).sub_activity, (l ? *l : none).affordances);
    }
  return a;
}

Accuracy StreamAccuracy::causal_accuracy(const std::vector<const dataset::Video*>& videos) const { return score(videos, true); }
Accuracy StreamAccuracy::final_accuracy(const std::vector<const dataset::Video*>& videos) const { return score(videos, false); }

}  // namespace afford::streaming
