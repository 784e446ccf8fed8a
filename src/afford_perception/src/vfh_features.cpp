// The PCL features translation unit: surface normals and Viewpoint Feature Histograms (Rusu et al.
// 2010) with PCL's precompiled PointXYZ / Normal / VFHSignature308 instantiations.
#include <pcl/features/normal_3d.h>
#include <pcl/features/vfh.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>

#include "features.hpp"

namespace afford::perception::detail {

struct VfhCloud::Impl {
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud{new pcl::PointCloud<pcl::PointXYZ>};
  pcl::PointCloud<pcl::Normal>::Ptr normals{new pcl::PointCloud<pcl::Normal>};
  Eigen::Vector3f viewpoint;
};

VfhCloud::VfhCloud(const std::vector<Eigen::Vector3f>& points, const Eigen::Vector3f& viewpoint)
    : impl_(std::make_unique<Impl>()) {
  impl_->viewpoint = viewpoint;
  for (const auto& p : points) impl_->cloud->push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
  if (impl_->cloud->size() < 3) return;
  pcl::search::KdTree<pcl::PointXYZ>::Ptr tree(new pcl::search::KdTree<pcl::PointXYZ>);
  pcl::NormalEstimation<pcl::PointXYZ, pcl::Normal> ne;
  ne.setInputCloud(impl_->cloud);
  ne.setSearchMethod(tree);
  ne.setKSearch(12);
  ne.setViewPoint(viewpoint.x(), viewpoint.y(), viewpoint.z());
  ne.compute(*impl_->normals);
}

VfhCloud::~VfhCloud() = default;

std::vector<float> VfhCloud::vfh(const std::vector<int>& subset) const {
  if (impl_->normals->size() != impl_->cloud->size()) return {};
  pcl::IndicesPtr indices(new pcl::Indices);
  for (int i : subset)
    if (i >= 0 && i < static_cast<int>(impl_->cloud->size()) && std::isfinite(impl_->normals->points[i].normal_x))
      indices->push_back(i);
  if (indices->size() < 3) return {};
  pcl::VFHEstimation<pcl::PointXYZ, pcl::Normal, pcl::VFHSignature308> vfh;
  vfh.setInputCloud(impl_->cloud);
  vfh.setInputNormals(impl_->normals);
  vfh.setIndices(indices);
  pcl::search::KdTree<pcl::PointXYZ>::Ptr tree(new pcl::search::KdTree<pcl::PointXYZ>);
  vfh.setSearchMethod(tree);
  vfh.setViewPoint(impl_->viewpoint.x(), impl_->viewpoint.y(), impl_->viewpoint.z());
  pcl::PointCloud<pcl::VFHSignature308> out;
  vfh.compute(out);
  if (out.empty()) return {};
  std::vector<float> h(out[0].histogram, out[0].histogram + kVfhDims);
  double sum = 0;
  for (float v : h) sum += v;
  if (sum <= 0) return {};
  for (float& v : h) v = static_cast<float>(v / sum);
  return h;
}

}  // namespace afford::perception::detail
