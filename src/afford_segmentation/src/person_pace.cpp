#include "afford_segmentation/person_pace.hpp"

#include <algorithm>

namespace afford::segmentation {

double PersonPace::size() const {
  if (sizes_.empty()) return kNominalBodyMm;
  std::vector<double> v = sizes_;
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2] > 0 ? v[v.size() / 2] : kNominalBodyMm;
}

double PersonPace::hand_speed() const { return moving_frames_ > 0 ? moving_sum_ / moving_frames_ : 0; }

double PersonPace::body_pace() const { return hand_speed() * kNominalBodyMm / size(); }

void PersonPace::add(const raw::SkeletonFrame& s) {
  const auto& j = s.joints;
  const auto tracked = [&](int k) { return j[k].position_confidence > 0; };
  if (sizes_.size() < static_cast<std::size_t>(kBodyFrames) && tracked(raw::kHead) && tracked(raw::kTorso) &&
      tracked(raw::kLeftShoulder) && tracked(raw::kRightShoulder))
    sizes_.push_back((j[raw::kHead].position - j[raw::kTorso].position).norm() +
                     (j[raw::kLeftShoulder].position - j[raw::kRightShoulder].position).norm());
  const int hands[2] = {raw::kLeftHand, raw::kRightHand};
  double fastest = 0;
  for (int h = 0; h < 2; ++h) {
    auto& past = hands_[h];
    if (!tracked(hands[h])) {  // dropped: its frozen position says nothing about the pace
      past.clear();
      continue;
    }
    past.push_back(j[hands[h]].position);
    if (past.size() > static_cast<std::size_t>(kPaceLag) + 1) past.pop_front();
    if (past.size() == static_cast<std::size_t>(kPaceLag) + 1)
      fastest = std::max(fastest, (past.back() - past.front()).norm() / kPaceLag);
  }
  // The threshold in the person's size, so that a person scaled by k moves in the same frames.
  if (fastest > kMovingMmPerFrame * size() / kNominalBodyMm) {
    moving_sum_ += fastest;
    ++moving_frames_;
  }
}

double recording_body_pace(const raw::Skeleton& skeleton) {
  PersonPace p;
  for (const auto& f : skeleton.frames) p.add(f);
  return p.body_pace();
}

}  // namespace afford::segmentation
