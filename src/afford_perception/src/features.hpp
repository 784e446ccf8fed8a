// The detectors' features, each behind a plain interface so that OpenCV (appearance_features.cpp)
// and PCL's features module (vfh_features.cpp) stay in one translation unit each.
#pragma once

#include <memory>
#include <vector>

#include <Eigen/Core>

#include "afford_perception/detection.hpp"
#include "afford_raw/rgbd.hpp"

namespace afford::perception::detail {

inline constexpr int kHogWindow = 64;    // crops are resized to 64x64 for HoG
inline constexpr int kHogDims = 1764;    // 7x7 blocks of 2x2 cells of 8 px, 9 orientations
inline constexpr int kColourDims = 64;   // RGB, 4 levels each
inline constexpr int kAppearanceDims = kHogDims + kColourDims;
inline constexpr int kVfhDims = 308;

// HoG of the grey crop and the crop's colour histogram (sums to 1). The box is clamped to the
// image and widened to at least 8x8 pixels.
std::vector<float> appearance_features(const raw::RgbdFrame& frame, const ImageBox& box);

// Surface normals of a point set once, then the VFH (normalised to sum 1) of any subset of it.
class VfhCloud {
 public:
  VfhCloud(const std::vector<Eigen::Vector3f>& points, const Eigen::Vector3f& viewpoint);
  ~VfhCloud();
  VfhCloud(const VfhCloud&) = delete;
  VfhCloud& operator=(const VfhCloud&) = delete;
  // Empty when the subset has fewer than 3 points with a normal.
  std::vector<float> vfh(const std::vector<int>& subset) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace afford::perception::detail
