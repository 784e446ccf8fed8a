#include "table_clusters.hpp"

#include <algorithm>
#include <cmath>

#include "afford_raw/camera.hpp"

namespace afford::perception {

std::vector<Detection> table_clusters(const raw::RgbdFrame& f, const Eigen::Matrix4d& t, const TablePlane& table,
                                      const TableClusterOptions& o) {
  std::vector<Detection> out;
  if (!table.found || f.depth.size() != static_cast<std::size_t>(f.width) * f.height) return out;
  const int s = std::max(1, o.stride), gw = (f.width + s - 1) / s, gh = (f.height + s - 1) / s;
  const Eigen::Vector3d n = table.world_plane.head<3>();
  const double d0 = table.world_plane[3];
  // The table's extent: where the plane's own points lie (2nd to 98th percentile in x and y).
  std::vector<Eigen::Vector3d> world(static_cast<std::size_t>(gw) * gh);
  std::vector<double> height(world.size(), -1e9), px, py;
  for (int gv = 0; gv < gh; ++gv)
    for (int gu = 0; gu < gw; ++gu) {
      const int u = gu * s, v = gv * s;
      if (!f.depth_at(u, v)) continue;
      const std::size_t g = static_cast<std::size_t>(gv) * gw + gu;
      world[g] = raw::to_world(t, raw::back_project(u, v, f.depth_at(u, v)));
      height[g] = n.dot(world[g]) + d0;
      if (std::abs(height[g]) < 10) { px.push_back(world[g].x()); py.push_back(world[g].y()); }
    }
  if (px.size() < 50) return out;
  auto pct = [](std::vector<double>& x, double q) {
    auto it = x.begin() + static_cast<std::ptrdiff_t>(q * (x.size() - 1));
    std::nth_element(x.begin(), it, x.end());
    return *it;
  };
  const double x0 = pct(px, 0.02), x1 = pct(px, 0.98), y0 = pct(py, 0.02), y1 = pct(py, 0.98);
  std::vector<char> mask(world.size(), 0);
  for (std::size_t g = 0; g < world.size(); ++g)
    mask[g] = height[g] > o.min_height_mm && height[g] < o.max_height_mm && world[g].x() > x0 && world[g].x() < x1 &&
              world[g].y() > y0 && world[g].y() < y1;
  // Flood fill the mask's 4-connected regions.
  std::vector<int> label(world.size(), -1), stack;
  int regions = 0;
  const Eigen::Vector3d camera = t.block<3, 1>(0, 3);
  for (std::size_t seed = 0; seed < world.size(); ++seed) {
    if (!mask[seed] || label[seed] >= 0) continue;
    Detection d;
    d.image_box = {1e9, 1e9, -1, -1};
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = -lo, sum = Eigen::Vector3d::Zero();
    stack.assign(1, static_cast<int>(seed));
    label[seed] = regions;
    while (!stack.empty()) {
      const int g = stack.back();
      stack.pop_back();
      const int gu = g % gw, gv = g / gw, u = gu * s, v = gv * s;
      // The grid point stands for its s x s block: its pixels in the mask's height band join it.
      for (int dv = 0; dv < s && v + dv < f.height; ++dv)
        for (int du = 0; du < s && u + du < f.width; ++du) {
          const int uu = u + du, vv = v + dv, depth = f.depth_at(uu, vv);
          if (!depth) continue;
          const Eigen::Vector3d w = raw::to_world(t, raw::back_project(uu, vv, depth));
          const double h = n.dot(w) + d0;
          if (h <= o.min_height_mm || h >= o.max_height_mm) continue;
          d.indices.push_back(raw::pixel_index(uu, vv));
          sum += w; lo = lo.cwiseMin(w); hi = hi.cwiseMax(w);
          d.image_box = {std::min(d.image_box.x1, double(uu)), std::min(d.image_box.y1, double(vv)),
                         std::max(d.image_box.x2, double(uu)), std::max(d.image_box.y2, double(vv))};
        }
      const double join = o.join_factor * (world[g] - camera).norm() * s;
      const int nb[4][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
      for (const auto& k : nb) {
        const int nu = gu + k[0], nv = gv + k[1];
        if (nu < 0 || nv < 0 || nu >= gw || nv >= gh) continue;
        const int h = nv * gw + nu;
        if (!mask[h] || label[h] >= 0 || (world[h] - world[g]).norm() > join) continue;
        label[h] = regions;
        stack.push_back(h);
      }
    }
    ++regions;
    const int count = static_cast<int>(d.indices.size());
    if (count < o.min_points || count > o.max_points) continue;
    d.frame = f.frame;
    d.num_points = count;
    d.centroid = sum / count;
    d.world_box = {lo, hi};
    d.score = 1;
    out.push_back(std::move(d));
  }
  return out;
}

}  // namespace afford::perception
