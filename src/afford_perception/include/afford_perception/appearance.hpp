// An object's appearance: the colour histogram of its points, and the paper's similarity score
// S(a, b) of two boxes, "the correlation score of the color histograms" (Section "Object
// Detection and Tracking"): Pearson's correlation of the bins, as OpenCV's HISTCMP_CORREL.
#pragma once

#include <array>
#include <vector>

#include "afford_raw/rgbd.hpp"

namespace afford::perception {

struct ColourHistogram {
  static constexpr int kBinsPerChannel = 4;  // 4x4x4 RGB bins
  std::array<float, kBinsPerChannel * kBinsPerChannel * kBinsPerChannel> bins{};
  int count = 0;  // points counted
};

// Of the pixels `indices` (v*640+u) of `frame`; out-of-range indices are skipped.
ColourHistogram colour_histogram(const raw::RgbdFrame& frame, const std::vector<int>& indices);

// Correlation in [-1, 1]; 0 when either histogram is empty or flat.
double similarity(const ColourHistogram& a, const ColourHistogram& b);

}  // namespace afford::perception
