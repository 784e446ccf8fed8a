// Tabletop segmentation (after Rusu et al. 2009, the segmenter the paper starts its tracking graph
// from): the table plane (find_table, RANSAC), the points above it within the table's extent, the
// person's points removed along the skeleton's bones when a skeleton is given, and their connected
// regions (on the organised depth image, neighbours joined within a range-scaled distance), each
// returned as a Detection with its image box, world box, centroid and every pixel of it. These are
// the paper's initial guesses and the 3-D candidate boxes the detectors search.
//
// Clustering runs on every `stride`-th pixel in both directions (a quarter of the points for
// stride 2): 4-neighbours on that grid join when their world points are closer than
// max(cluster_tolerance_mm, join_factor x range x stride), so that a surface seen at a grazing
// angle stays one region; every full-resolution pixel above the table then joins the cluster of
// its nearest grid neighbour (within the same distance), so indices and boxes are at full
// resolution. This is the one tabletop segmentation: the Perceiver's initial objects, its
// detection candidates and the detectors' candidates all come from it.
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
  double cluster_tolerance_mm = 25;  // the join distance's floor (near the camera)
  double join_factor = 0.03;          // grid neighbours join within this x range x stride (96 mm at 1.6 m)
  bool smooth_join = true;            // the longer reach only where the surface runs on smoothly (tabletop.cpp)
  int min_cluster_points = 40;        // on the stride grid (about 160 pixels for stride 2)
  int stride = 2;
  int min_box_px = 8;                 // clusters narrower or lower than this in the image are dropped
  double person_radius_mm = 70;       // points this near an arm bone are the person's (x1.3 shoulders, x1.8-2.4 head/neck/torso, x1.3 hips and thighs)
  double max_depth_mm = 3500;
};

struct TabletopResult {
  TablePlane table;
  Eigen::Vector2d table_min = Eigen::Vector2d::Zero(), table_max = Eigen::Vector2d::Zero();  // world x, y extent
  std::vector<Detection> objects;     // largest first; object_type empty, score 0; clusters reaching
                                      // max_height_mm (the person leaning in) are left out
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
