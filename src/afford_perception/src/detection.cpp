#include "afford_perception/detection.hpp"

#include <algorithm>

namespace afford::perception {

double ImageBox::area() const {  // inclusive pixel corners
  return x2 < x1 || y2 < y1 ? 0 : (x2 - x1 + 1) * (y2 - y1 + 1);
}

double overlap(const ImageBox& a, const ImageBox& b) {
  const double ia = a.area(), ib = b.area();
  if (ia <= 0 || ib <= 0) return 0;
  const ImageBox i{std::max(a.x1, b.x1), std::max(a.y1, b.y1), std::min(a.x2, b.x2), std::min(a.y2, b.y2)};
  const double inter = i.area();
  return inter / (ia + ib - inter);
}

}  // namespace afford::perception
