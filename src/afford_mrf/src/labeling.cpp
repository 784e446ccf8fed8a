#include "afford_mrf/labeling.hpp"

namespace afford::mrf {

Labeling truth_of(const dataset::Video& v) {
  Labeling y;
  y.sub_activity.reserve(v.segments.size());
  y.affordance.reserve(v.segments.size());
  for (const auto& s : v.segments) {
    y.sub_activity.push_back(s.sub_activity);
    std::vector<int> a(v.num_objects, dataset::kUnlabeled);
    for (int i = 0; i < v.num_objects && i < static_cast<int>(s.affordances.size()); ++i)
      a[i] = s.affordances[i];
    y.affordance.push_back(std::move(a));
  }
  return y;
}

Labeling truth_of(const dataset::Video& v, const ModelOptions& o) {
  Labeling y = truth_of(v);
  if (!o.sub_activity_nodes)
    for (int& a : y.sub_activity) a = dataset::kUnlabeled;
  if (!o.object_nodes)
    for (auto& seg : y.affordance)
      for (int& a : seg) a = dataset::kUnlabeled;
  return y;
}

}  // namespace afford::mrf
