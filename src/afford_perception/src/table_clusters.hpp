// The tabletop objects of one frame: connected regions of the depth image standing on the table
// plane (the paper's initial guesses, after Rusu et al.'s tabletop segmenter). Computed on the
// organised image (4-neighbours on a pixel grid, joined when their world points are close), which
// is linear in the pixels and needs no kd-tree. Private to the Perceiver.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "afford_perception/detection.hpp"
#include "afford_perception/object_cloud.hpp"

namespace afford::perception {

struct TableClusterOptions {
  int stride = 2;               // pixel grid
  double min_height_mm = 15;    // above the plane ...
  double max_height_mm = 350;   // ... and below this (a person's torso is taller)
  double join_factor = 0.03;    // neighbours join when closer than this times their range
  int min_points = 60;          // full-resolution points of a kept region
  int max_points = 40000;       // larger regions are the person or the scene, not an object
};

std::vector<Detection> table_clusters(const raw::RgbdFrame& frame, const Eigen::Matrix4d& camera_to_world,
                                      const TablePlane& table, const TableClusterOptions& options = {});

}  // namespace afford::perception
