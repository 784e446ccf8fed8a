#include "afford_perception/detection.hpp"

#include <algorithm>

namespace afford::perception {

// Inclusive pixel boxes, as <id>_obj<k>.txt: a box from x1 to x2 covers x2 - x1 + 1 pixels; a box
// with x2 < x1 (or y2 < y1) is empty.
double ImageBox::area() const {
  const double w = x2 - x1 + 1, h = y2 - y1 + 1;
  return w > 0 && h > 0 ? w * h : 0.0;
}

double overlap(const ImageBox& a, const ImageBox& b) {
  const double area_a = a.area(), area_b = b.area();
  if (area_a <= 0 || area_b <= 0) return 0;
  const ImageBox inter{std::max(a.x1, b.x1), std::max(a.y1, b.y1), std::min(a.x2, b.x2), std::min(a.y2, b.y2)};
  const double i = inter.area();
  return i / (area_a + area_b - i);
}

}  // namespace afford::perception
