// The PCL segmentation translation unit of the project: plane RANSAC and Euclidean clustering
// (the authors' extractOPC).
#include "afford_perception/object_cloud.hpp"

#include <algorithm>
#include <cmath>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/extract_clusters.h>
#include <pcl/segmentation/sac_segmentation.h>

#include "afford_raw/camera.hpp"

namespace afford::perception {

namespace {
Eigen::Vector3d pixel_world(const raw::RgbdFrame& f, const Eigen::Matrix4d& t, int u, int v, double& range) {
  const Eigen::Vector3d c = raw::back_project(u, v, f.depth_at(u, v));
  range = c.norm();
  return raw::to_world(t, c);
}
}  // namespace

TablePlane find_table(const raw::RgbdFrame& f, const Eigen::Matrix4d& t, const PerceptionOptions& o) {
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
  for (int v = 0; v < f.height; v += 2)  // every other pixel: plenty for a plane, 4x faster
    for (int u = 0; u < f.width; u += 2) {
      if (!f.depth_at(u, v)) continue;
      const Eigen::Vector3d c = raw::back_project(u, v, f.depth_at(u, v));
      const double r = c.norm();  // the code: sqrt(x^2 + y^2 + z + z)
      if (r <= o.table_min_range || r >= o.table_max_range || std::abs(c.z()) >= o.table_max_abs_z) continue;
      const Eigen::Vector3d w = raw::to_world(t, c);
      cloud->push_back(pcl::PointXYZ(static_cast<float>(w.x()), static_cast<float>(w.y()), static_cast<float>(w.z())));
    }
  TablePlane plane;
  if (static_cast<int>(cloud->size()) * 4 < o.table_min_points) return plane;
  pcl::SACSegmentation<pcl::PointXYZ> seg;
  seg.setModelType(pcl::SACMODEL_PERPENDICULAR_PLANE);
  seg.setMethodType(pcl::SAC_RANSAC);
  seg.setAxis(Eigen::Vector3f::UnitZ());
  seg.setEpsAngle(std::acos(o.table_normal_z));
  seg.setDistanceThreshold(o.plane_tolerance_mm);
  seg.setMaxIterations(200);
  seg.setInputCloud(cloud);
  pcl::PointIndices inliers;
  pcl::ModelCoefficients coeff;
  seg.segment(inliers, coeff);
  // Inliers were counted on every other pixel in both directions.
  const int count = static_cast<int>(inliers.indices.size()) * 4;
  if (coeff.values.size() != 4 || count <= o.table_min_points) return plane;
  Eigen::Vector4d p(coeff.values[0], coeff.values[1], coeff.values[2], coeff.values[3]);
  if (p[2] < 0) p = -p;
  if (p[2] < o.table_normal_z * p.head<3>().norm()) return plane;
  plane.found = true;
  plane.world_plane = p / p.head<3>().norm();
  plane.inliers = count;
  return plane;
}

ObjectCloud object_cloud(const raw::RgbdFrame& f, const Eigen::Matrix4d& t, const TablePlane& table,
                         const std::array<double, 4>& box, const PerceptionOptions& o,
                         const std::optional<Eigen::Vector3d>& previous) {
  ObjectCloud out;
  const int u0 = std::max(0, static_cast<int>(std::floor(box[0]))), v0 = std::max(0, static_cast<int>(std::floor(box[1])));
  const int u1 = std::min(f.width - 1, static_cast<int>(std::ceil(box[2]))), v1 = std::min(f.height - 1, static_cast<int>(std::ceil(box[3])));
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
  std::vector<int> index;
  std::vector<double> ranges;
  for (int v = v0; v <= v1; ++v)
    for (int u = u0; u <= u1; ++u) {
      const int d = f.depth_at(u, v);
      if (d <= 0 || d >= o.max_depth_mm) continue;
      double r;
      const Eigen::Vector3d w = pixel_world(f, t, u, v, r);
      if (table.found && table.world_plane.head<3>().dot(w) + table.world_plane[3] < o.table_margin_mm) continue;
      cloud->push_back(pcl::PointXYZ(static_cast<float>(w.x()), static_cast<float>(w.y()), static_cast<float>(w.z())));
      index.push_back(raw::pixel_index(u, v));
      ranges.push_back(r);
    }
  if (static_cast<int>(cloud->size()) < raw::kMinObjectPoints) return out;
  std::nth_element(ranges.begin(), ranges.begin() + ranges.size() / 2, ranges.end());
  pcl::search::KdTree<pcl::PointXYZ>::Ptr tree(new pcl::search::KdTree<pcl::PointXYZ>);
  tree->setInputCloud(cloud);
  pcl::EuclideanClusterExtraction<pcl::PointXYZ> ec;
  ec.setClusterTolerance(o.cluster_tolerance_factor * ranges[ranges.size() / 2]);
  ec.setMinClusterSize(1);
  ec.setMaxClusterSize(static_cast<int>(cloud->size()));
  ec.setSearchMethod(tree);
  ec.setInputCloud(cloud);
  std::vector<pcl::PointIndices> clusters;
  ec.extract(clusters);
  if (clusters.empty()) return out;
  auto centroid_of = [&](const pcl::PointIndices& c) {
    Eigen::Vector3d m = Eigen::Vector3d::Zero();
    for (int i : c.indices) m += cloud->points[i].getVector3fMap().cast<double>();
    return Eigen::Vector3d(m / static_cast<double>(c.indices.size()));
  };
  std::size_t best = 0;  // clusters come sorted by size, largest first
  if (o.nearest_to_previous && previous && !previous->isZero()) {
    double best_d = 1e300;
    for (std::size_t c = 0; c < clusters.size(); ++c) {
      const double d = (centroid_of(clusters[c]) - *previous).squaredNorm();
      if (d < best_d) { best_d = d; best = c; }
    }
  }
  for (int i : clusters[best].indices) out.indices.push_back(index[i]);
  if (!out.occluded()) out.centroid = centroid_of(clusters[best]);
  else out.indices.clear();
  return out;
}

}  // namespace afford::perception
