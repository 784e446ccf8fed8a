// Euclidean clustering with PCL, kept in the one PCL segmentation translation unit (object_cloud.cpp).
#pragma once

#include <vector>

#include <Eigen/Core>

namespace afford::perception::detail {

// Clusters of `points` (indices into it), largest first, each with at least min_size points.
std::vector<std::vector<int>> euclidean_clusters(const std::vector<Eigen::Vector3f>& points, double tolerance,
                                                 int min_size);

}  // namespace afford::perception::detail
