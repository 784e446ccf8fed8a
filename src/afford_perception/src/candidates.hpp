// What detection and training share: which pixels belong to the tabletop clusters, the points of
// a window, and the box shrunk to its densest 90 %.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "afford_perception/detection.hpp"
#include "afford_perception/tabletop.hpp"

namespace afford::perception::detail {

// Per pixel, the index of the tabletop cluster it belongs to, or -1.
std::vector<int> cluster_labels(const TabletopResult& table, int width, int height);
// The labelled pixels inside a box (cloud indices v*640+u).
std::vector<int> pixels_in(const std::vector<int>& labels, const ImageBox& box, int width, int height);
Eigen::Vector3d pixel_point(const raw::RgbdFrame& frame, const Eigen::Matrix4d& camera_to_world, int index);
// A Detection made of these pixels: the densest `keep` share (see detector.hpp), boxes, centroid.
Detection shrink_to_densest(const raw::RgbdFrame& frame, const Eigen::Matrix4d& camera_to_world,
                            const std::vector<int>& pixels, double keep);

}  // namespace afford::perception::detail
