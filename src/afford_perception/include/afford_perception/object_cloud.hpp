// Object point clouds from one RGB-D frame, with PCL, after the authors' extractOPC
// (feature_generation/src/extractObjectPointclouds.cpp). The boxes are the annotated ones of
// <id>_obj<k>.txt; the detectors and tracker of the paper's Section "Object Detection and
// Tracking" are not part of this package:
//  1. table: back-projected points with 550 < r < 2000 mm and -500 < z < 500 (camera frame),
//     where r is the distance from the camera. The released code computed r = sqrt(x^2+y^2+z+z)
//     (the "z+z" bug); we use sqrt(x^2+y^2+z^2). Instead of the code's region growing on 50-NN
//     normals (costly to compile and run) we fit the plane with RANSAC constrained to be
//     horizontal in the world (|n_z| > 0.9, the code's normal test) and keep it when it has more
//     than 1000 inliers (the code's minimum cluster size);
//  2. object: the pixels of the object's box that are not on the table (more than
//     `table_margin_mm` above the plane), 0 < depth < 3500 mm, clustered by Euclidean distance
//     with tolerance 0.05 * r (r the median range of the box points). The ROS tree keeps the
//     largest cluster (default), the pcl tree the one nearest the previous centroid (option).
//     Pixel (u, v) is cloud index v*640+u; the pcl tree's v*640+u-1 (off by one) is not reproduced;
//  3. centroid: mean of the object's world points (mm); with <= 10 points it is (0,0,0) and the
//     object counts as occluded (the flag the high-level occlusion features use).
#pragma once

#include <array>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "afford_raw/object_centroids.hpp"
#include "afford_raw/rgbd.hpp"

namespace afford::perception {

struct PerceptionOptions {
  double table_min_range = 550, table_max_range = 2000, table_max_abs_z = 500;
  int table_min_points = 1000;
  double table_normal_z = 0.9;
  double plane_tolerance_mm = 15;
  double table_margin_mm = 12;
  double max_depth_mm = 3500;
  double cluster_tolerance_factor = 0.05;
  bool nearest_to_previous = false;  // the pcl tree's choice of cluster
};

struct TablePlane {
  bool found = false;
  Eigen::Vector4d world_plane = Eigen::Vector4d::Zero();  // n.x + d = 0 in world mm, n_z > 0
  int inliers = 0;
};

struct ObjectCloud {
  std::vector<int> indices;                       // cloud indices v*640+u
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();  // world mm
  bool occluded() const { return static_cast<int>(indices.size()) < raw::kMinObjectPoints; }
};

TablePlane find_table(const raw::RgbdFrame& frame, const Eigen::Matrix4d& camera_to_world,
                      const PerceptionOptions& options = {});

ObjectCloud object_cloud(const raw::RgbdFrame& frame, const Eigen::Matrix4d& camera_to_world,
                         const TablePlane& table, const std::array<double, 4>& box,
                         const PerceptionOptions& options = {},
                         const std::optional<Eigen::Vector3d>& previous_centroid = std::nullopt);

}  // namespace afford::perception
