#include "afford_perception/tabletop.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "afford_raw/camera.hpp"
#include "clusters.hpp"

namespace afford::perception {

namespace {

double segment_distance(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

// The arm bones of the skeleton in world mm, only those whose joints are tracked.
std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> arm_bones(const raw::SkeletonFrame* s, const Eigen::Matrix4d& t) {
  std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> bones;
  if (!s) return bones;
  const int chains[2][3] = {{raw::kLeftShoulder, raw::kLeftElbow, raw::kLeftHand},
                            {raw::kRightShoulder, raw::kRightElbow, raw::kRightHand}};
  for (const auto& c : chains)
    for (int i = 0; i < 2; ++i) {
      const auto& a = s->joints[c[i]];
      const auto& b = s->joints[c[i + 1]];
      if (a.position_confidence <= 0 || b.position_confidence <= 0) continue;
      bones.emplace_back(raw::joint_to_world(t, a.position), raw::joint_to_world(t, b.position));
    }
  return bones;
}

double percentile(std::vector<double> v, double q) {
  const std::size_t i = std::min(v.size() - 1, static_cast<std::size_t>(q * (v.size() - 1)));
  std::nth_element(v.begin(), v.begin() + i, v.end());
  return v[i];
}

}  // namespace

void check_frame(const raw::RgbdFrame& f) {
  const std::size_t n = static_cast<std::size_t>(std::max(0, f.width)) * std::max(0, f.height);
  if (f.width != raw::kImageWidth || f.height != raw::kImageHeight || f.depth.size() != n || f.rgb.size() != 3 * n)
    throw std::invalid_argument("RGB-D frame " + std::to_string(f.frame) + ": expected " +
                                std::to_string(raw::kImageWidth) + "x" + std::to_string(raw::kImageHeight) +
                                " with as many depth and colour values, got " + std::to_string(f.width) + "x" +
                                std::to_string(f.height) + ", " + std::to_string(f.depth.size()) + " depth and " +
                                std::to_string(f.rgb.size()) + " colour bytes");
}

TabletopResult segment_tabletop(const raw::RgbdFrame& f, const Eigen::Matrix4d& t, const raw::SkeletonFrame* skeleton,
                                const TabletopOptions& o) {
  check_frame(f);
  TabletopResult res;
  const int n = f.width * f.height;
  if (std::none_of(f.depth.begin(), f.depth.end(), [](std::uint16_t d) { return d > 0; })) {
    res.problem = "no depth readings";
    return res;
  }
  res.table = find_table(f, t, o.plane);
  if (!res.table.found) {
    res.problem = "no table plane";
    return res;
  }
  const Eigen::Vector3d normal = res.table.world_plane.head<3>();
  const double offset = res.table.world_plane[3];
  // World points and heights of every pixel with depth; the table's extent from its own points.
  std::vector<Eigen::Vector3d> world(n);
  std::vector<float> height(n, -1e9f);
  std::vector<double> tx, ty;
  for (int v = 0; v < f.height; ++v)
    for (int u = 0; u < f.width; ++u) {
      const int i = raw::pixel_index(u, v);
      const int d = f.depth[i];
      if (d <= 0 || d >= o.max_depth_mm) continue;
      world[i] = raw::to_world(t, raw::back_project(u, v, d));
      height[i] = static_cast<float>(normal.dot(world[i]) + offset);
      if (u % 4 == 0 && v % 4 == 0 && std::abs(height[i]) < o.plane.plane_tolerance_mm) {
        tx.push_back(world[i].x());
        ty.push_back(world[i].y());
      }
    }
  if (tx.size() < 10) {
    res.problem = "no table plane";
    return res;
  }
  res.table_min = {percentile(tx, 0.02) - o.edge_margin_mm, percentile(ty, 0.02) - o.edge_margin_mm};
  res.table_max = {percentile(tx, 0.98) + o.edge_margin_mm, percentile(ty, 0.98) + o.edge_margin_mm};
  const auto bones = arm_bones(skeleton, t);
  std::vector<char> above(n, 0);
  for (int i = 0; i < n; ++i) {
    if (height[i] < o.min_height_mm || height[i] > o.max_height_mm) continue;
    const Eigen::Vector3d& p = world[i];
    if (p.x() < res.table_min.x() || p.x() > res.table_max.x() || p.y() < res.table_min.y() || p.y() > res.table_max.y())
      continue;
    bool person = false;
    for (const auto& [a, b] : bones) person = person || segment_distance(p, a, b) < o.person_radius_mm;
    above[i] = !person;
  }
  // Cluster the stride grid.
  const int s = std::max(1, o.stride);
  std::vector<Eigen::Vector3f> grid_points;
  std::vector<int> grid_pixel;
  for (int v = 0; v < f.height; v += s)
    for (int u = 0; u < f.width; u += s) {
      const int i = raw::pixel_index(u, v);
      if (!above[i]) continue;
      grid_points.push_back(world[i].cast<float>());
      grid_pixel.push_back(i);
    }
  const auto clusters = detail::euclidean_clusters(grid_points, o.cluster_tolerance_mm, o.min_cluster_points);
  std::vector<int> label(n, -1);
  for (std::size_t c = 0; c < clusters.size(); ++c)
    for (int gi : clusters[c]) label[grid_pixel[gi]] = static_cast<int>(c);
  // Every full-resolution point joins its nearest labelled grid neighbour.
  std::vector<Detection> out(clusters.size());
  for (auto& d : out) {
    d.frame = f.frame;
    d.image_box = {1e9, 1e9, -1e9, -1e9};
    d.world_box.min = Eigen::Vector3d::Constant(1e18);
    d.world_box.max = Eigen::Vector3d::Constant(-1e18);
  }
  const double tol2 = o.cluster_tolerance_mm * o.cluster_tolerance_mm;
  for (int v = 0; v < f.height; ++v)
    for (int u = 0; u < f.width; ++u) {
      const int i = raw::pixel_index(u, v);
      if (!above[i]) continue;
      int best = -1;
      double best_d = tol2;
      const int u0 = u - u % s, v0 = v - v % s;
      for (int gv : {v0, v0 + s})
        for (int gu : {u0, u0 + s}) {
          if (gu >= f.width || gv >= f.height) continue;
          const int g = raw::pixel_index(gu, gv);
          if (label[g] < 0) continue;
          const double d2 = (world[g] - world[i]).squaredNorm();
          if (d2 <= best_d) { best_d = d2; best = label[g]; }
        }
      if (best < 0) continue;
      Detection& d = out[best];
      d.indices.push_back(i);
      d.centroid += world[i];
      d.world_box.min = d.world_box.min.cwiseMin(world[i]);
      d.world_box.max = d.world_box.max.cwiseMax(world[i]);
      d.image_box = {std::min(d.image_box.x1, double(u)), std::min(d.image_box.y1, double(v)),
                     std::max(d.image_box.x2, double(u)), std::max(d.image_box.y2, double(v))};
    }
  for (auto& d : out) {
    d.num_points = static_cast<int>(d.indices.size());
    if (d.num_points > 0) d.centroid /= d.num_points;
  }
  out.erase(std::remove_if(out.begin(), out.end(), [](const Detection& d) { return d.num_points == 0; }), out.end());
  std::sort(out.begin(), out.end(), [](const Detection& a, const Detection& b) { return a.num_points > b.num_points; });
  res.objects = std::move(out);
  return res;
}

}  // namespace afford::perception
