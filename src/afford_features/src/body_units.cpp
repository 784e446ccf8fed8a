#include "afford_features/body_units.hpp"

namespace afford::features {

BodyScale BodyUnits::scale() const {
  BodyScale b;
  b.length = kNominalBodyMm / person_.size();
  if (person_.moved()) b.pace = kNominalPace / person_.hand_speed();
  return b;
}

std::vector<BodyScale> body_scales(const Recording& rec) {
  std::vector<BodyScale> out;
  out.reserve(rec.skeleton.frames.size());
  BodyUnits units;
  for (const auto& s : rec.skeleton.frames) {
    units.add(s);
    out.push_back(units.scale());
  }
  return out;
}

}  // namespace afford::features
