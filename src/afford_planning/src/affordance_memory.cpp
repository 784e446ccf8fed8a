#include "afford_planning/affordance_memory.hpp"

#include <set>
#include <stdexcept>

namespace afford::planning {

bool AffordanceTally::inferred(int affordance) const {
  return affordance >= 0 && affordance < dataset::kNumAffordances && segments[affordance] > 0;
}

std::vector<int> AffordanceTally::inferred_affordances() const {
  std::vector<int> out;
  for (int a = 0; a < dataset::kNumAffordances; ++a)
    if (segments[a] > 0) out.push_back(a);
  return out;
}

bool needs_upright(int affordance) {
  static const int drinkable = *dataset::affordance_index("drinkable");
  static const int pourable = *dataset::affordance_index("pourable");
  static const int pourto = *dataset::affordance_index("pourto");
  return affordance == drinkable || affordance == pourable || affordance == pourto;
}

Constraint constraint_of(const AffordanceTally& t) {
  static const int movable = *dataset::affordance_index("movable");
  Constraint c;
  c.movable = t.inferred(movable);
  for (int a : t.inferred_affordances()) c.keep_upright = c.keep_upright || needs_upright(a);
  return c;
}

void AffordanceMemory::record(const std::string& object, const std::string& video_id, int segment,
                              int affordance) {
  if (object.empty()) throw std::invalid_argument("affordance memory: empty object key");
  if (affordance < 0 || affordance >= dataset::kNumAffordances)
    throw std::invalid_argument("affordance memory: object '" + object + "' in video '" +
                                video_id + "': affordance id " + std::to_string(affordance) +
                                " outside 0.." + std::to_string(dataset::kNumAffordances - 1));
  if (segment < 0)
    throw std::invalid_argument("affordance memory: object '" + object + "' in video '" +
                                video_id + "': negative segment " + std::to_string(segment));
  labels_[object][{video_id, segment}] = affordance;
}

AffordanceTally AffordanceMemory::tally(const std::string& object) const {
  AffordanceTally t;
  const auto it = labels_.find(object);
  if (it == labels_.end()) return t;
  std::set<std::string> videos;
  for (const auto& [where, affordance] : it->second) {
    ++t.segments[affordance];
    ++t.total;
    videos.insert(where.first);
  }
  t.videos = static_cast<int>(videos.size());
  return t;
}

std::vector<std::string> AffordanceMemory::objects() const {
  std::vector<std::string> out;
  for (const auto& entry : labels_) out.push_back(entry.first);
  return out;
}

std::size_t AffordanceMemory::num_labels() const {
  std::size_t n = 0;
  for (const auto& entry : labels_) n += entry.second.size();
  return n;
}

void AffordanceMemory::forget_video(const std::string& video_id) {
  for (auto it = labels_.begin(); it != labels_.end();) {
    auto& per_segment = it->second;
    for (auto s = per_segment.lower_bound({video_id, 0});
         s != per_segment.end() && s->first.first == video_id;)
      s = per_segment.erase(s);
    it = per_segment.empty() ? labels_.erase(it) : std::next(it);
  }
}

}  // namespace afford::planning
