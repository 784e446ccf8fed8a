// Tabletop segmentation (after Rusu et al. 2009, the segmenter the paper starts its tracking graph
// from): the table plane (find_table, RANSAC), the points above it within the table's extent, the
// person's arm points removed when a skeleton is given, and their Euclidean clusters (PCL), each
// returned as a Detection with its image box, world box, centroid and every pixel of it. These are
// the paper's initial guesses and the 3-D candidate boxes the detectors search.
//
// Clustering runs on every `stride`-th pixel in both directions (a quarter of the points for
// stride 2); every full-resolution pixel above the table then joins the cluster of its nearest
// grid neighbour (within the tolerance), so indices and boxes are at full resolution.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "afford_perception/detection.hpp"
#include "afford_perception/object_cloud.hpp"
#include "afford_raw/rgbd.hpp"
#include "afford_raw/skeleton.hpp"

namespace afford::perception {

struct TabletopOptions {
  PerceptionOptions plane;            // find_table's thresholds
  double min_height_mm = 12;          // above the plane: nearer is the table itself (noise 15 mm at 2 m)
  double max_height_mm = 450;         // taller is not a tabletop object (the person's torso, the wall)
  double edge_margin_mm = 40;         // beyond the table's extent (its inliers' 2nd-98th percentile)
  double cluster_tolerance_mm = 25;
  int min_cluster_points = 40;        // on the stride grid (about 160 pixels for stride 2)
  int stride = 2;
  double person_radius_mm = 70;       // points this near an arm bone (shoulder-elbow-hand) are the person's
  double max_depth_mm = 3500;
};

struct TabletopResult {
  TablePlane table;
  Eigen::Vector2d table_min = Eigen::Vector2d::Zero(), table_max = Eigen::Vector2d::Zero();  // world x, y extent
  std::vector<Detection> objects;     // largest first; object_type empty, score 0
  std::string problem;                // empty when segmentation ran; else why there are no objects
};

// The frame must be width x height with rgb and depth of that size (std::invalid_argument naming
// the frame otherwise). Empty or all-invalid depth and a frame without a table give no objects and
// `problem` says which. `skeleton` may be null (no person removal).
TabletopResult segment_tabletop(const raw::RgbdFrame& frame, const Eigen::Matrix4d& camera_to_world,
                                const raw::SkeletonFrame* skeleton = nullptr, const TabletopOptions& options = {});

// Throws std::invalid_argument naming the frame when its buffers do not match its size.
void check_frame(const raw::RgbdFrame& frame);

}  // namespace afford::perception
