// The Kinect camera model of the authors' code (extractObjectPointclouds.cpp and frame.cpp in
// feature_generation/src): 640x480, depth in mm, no distortion.
//   X = (u-320)*d*1.1147/640,  Y = d,  Z = (240-v)*d*0.8336/480   (Y forward, Z up)
// i.e. fx = 574.15, fy = 575.82, cx = 320, cy = 240. World = T*[X Y Z 1]. Skeleton joints are
// OpenNI (x right, y up, z away) and enter the camera frame with y and z swapped: (x, z, y).
#pragma once

#include <Eigen/Core>

namespace afford::raw {

inline constexpr int kImageWidth = 640;
inline constexpr int kImageHeight = 480;
inline constexpr double kScaleX = 1.1147 / 640.0;
inline constexpr double kScaleZ = 0.8336 / 480.0;

// Camera-frame point (mm) of pixel (u, v) with depth d (mm).
Eigen::Vector3d back_project(double u, double v, double depth_mm);
// Inverse of back_project for a point in front of the camera (Y > 0): (u, v, depth).
Eigen::Vector3d project(const Eigen::Vector3d& camera_point);
// The cloud index of a pixel: v*640+u. (The pcl tree's extractOPC used v*640+u-1: an
// off-by-one bug that shifts every object one pixel left; not reproduced.)
inline int pixel_index(int u, int v) { return v * kImageWidth + u; }

Eigen::Vector3d to_world(const Eigen::Matrix4d& t, const Eigen::Vector3d& camera_point);
// OpenNI joint position -> camera frame (the y/z swap).
inline Eigen::Vector3d openni_to_camera(const Eigen::Vector3d& p) { return {p.x(), p.z(), p.y()}; }
inline Eigen::Vector3d camera_to_openni(const Eigen::Vector3d& p) { return {p.x(), p.z(), p.y()}; }
// OpenNI joint position -> world (swap, then T), as the feature code does.
Eigen::Vector3d joint_to_world(const Eigen::Matrix4d& t, const Eigen::Vector3d& openni);

}  // namespace afford::raw
