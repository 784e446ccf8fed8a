#include "afford_perception/tabletop.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "afford_raw/camera.hpp"

namespace afford::perception {

namespace {

double segment_distance(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

struct Bone {
  Eigen::Vector3d a, b;
  double radius;
};

// The body's bones above the knees in world mm (only those whose joints are tracked), each with the radius
// the person has around it: arms `arm_radius`, the spine (head, neck, torso) and the shoulders
// wider, as a chest and a head are.
std::vector<Bone> upper_body(const raw::SkeletonFrame* s, const Eigen::Matrix4d& t, double arm_radius) {
  std::vector<Bone> bones;
  if (!s) return bones;
  const struct { int a, b; double scale; } list[] = {
      {raw::kLeftShoulder, raw::kLeftElbow, 1}, {raw::kLeftElbow, raw::kLeftHand, 1},
      {raw::kRightShoulder, raw::kRightElbow, 1}, {raw::kRightElbow, raw::kRightHand, 1},
      {raw::kLeftShoulder, raw::kRightShoulder, 1.3}, {raw::kHead, raw::kNeck, 1.8}, {raw::kNeck, raw::kTorso, 2.4},
      {raw::kTorso, raw::kLeftHip, 1.8}, {raw::kTorso, raw::kRightHip, 1.8}, {raw::kLeftHip, raw::kRightHip, 1.3},
      {raw::kLeftHip, raw::kLeftKnee, 1.3}, {raw::kRightHip, raw::kRightKnee, 1.3}};
  for (const auto& l : list) {
    const auto& a = s->joints[l.a];
    const auto& b = s->joints[l.b];
    if (a.position_confidence <= 0 || b.position_confidence <= 0) continue;
    bones.push_back({raw::joint_to_world(t, a.position), raw::joint_to_world(t, b.position), arm_radius * l.scale});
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
  const auto bones = upper_body(skeleton, t, o.person_radius_mm);
  std::vector<char> above(n, 0);
  for (int i = 0; i < n; ++i) {
    if (height[i] < o.min_height_mm || height[i] > o.max_height_mm) continue;
    const Eigen::Vector3d& p = world[i];
    if (p.x() < res.table_min.x() || p.x() > res.table_max.x() || p.y() < res.table_min.y() || p.y() > res.table_max.y())
      continue;
    bool person = false;
    for (const auto& b : bones) person = person || segment_distance(p, b.a, b.b) < b.radius;
    above[i] = !person;
  }
  // Connected regions of the stride grid: 4-neighbours on the organised image, joined when their
  // world points are closer than cluster_tolerance_mm, or closer than join_factor x range x stride
  // where the surface runs on smoothly. The longer reach is for a surface seen at a grazing angle,
  // whose grid rows lie far apart in depth: a microwave's top seen from a camera 200 mm above it
  // has 50-70 mm between rows at 1.6 m, and a fixed 25 mm Euclidean tolerance (PCL's, which this
  // replaces) cut it into four or five bands, each a "tabletop object" the Perceiver then tracked.
  // It holds only where the step continues the step before it, or the one after it (their
  // difference within cluster_tolerance_mm: a plane's rows step evenly): two boxes side by side,
  // one 60-80 mm behind the other, have the same long step between them, but it breaks off the
  // small steps of the faces on either side, and without that test they were one cluster (the
  // third box of stacking_objects had no track at all).
  const int s = std::max(1, o.stride), gw = (f.width + s - 1) / s, gh = (f.height + s - 1) / s;
  const Eigen::Vector3d camera = t.topRightCorner<3, 1>();
  auto join2 = [&](const Eigen::Vector3d& p) {
    const double j = std::max(o.cluster_tolerance_mm, o.join_factor * (p - camera).norm() * s);
    return j * j;
  };
  const double tol2 = o.cluster_tolerance_mm * o.cluster_tolerance_mm;
  auto grid_point = [&](int gu, int gv) -> const Eigen::Vector3d* {
    if (gu < 0 || gv < 0 || gu >= gw || gv >= gh) return nullptr;
    const int i = raw::pixel_index(gu * s, gv * s);
    return above[i] ? &world[i] : nullptr;
  };
  // The step from grid point (gu, gv) to its neighbour (gu + du, gv + dv) continues the surface.
  auto smooth_step = [&](int gu, int gv, int du, int dv) {
    const Eigen::Vector3d* p = grid_point(gu, gv);
    const Eigen::Vector3d* q = grid_point(gu + du, gv + dv);
    const Eigen::Vector3d* before = grid_point(gu - du, gv - dv);
    const Eigen::Vector3d* after = grid_point(gu + 2 * du, gv + 2 * dv);
    const Eigen::Vector3d step = *q - *p;
    return (before && (step - (*p - *before)).squaredNorm() <= tol2) ||
           (after && ((*after - *q) - step).squaredNorm() <= tol2);
  };
  std::vector<int> grid_region(static_cast<std::size_t>(gw) * gh, -1), region_size, stack;
  for (int seed = 0; seed < gw * gh; ++seed) {
    const int sp = raw::pixel_index(seed % gw * s, seed / gw * s);
    if (!above[sp] || grid_region[seed] >= 0) continue;
    const int r = static_cast<int>(region_size.size());
    region_size.push_back(0);
    grid_region[seed] = r;
    stack.assign(1, seed);
    while (!stack.empty()) {
      const int g = stack.back();
      stack.pop_back();
      ++region_size[r];
      const int gu = g % gw, gv = g / gw;
      const Eigen::Vector3d& p = world[raw::pixel_index(gu * s, gv * s)];
      const double limit = join2(p);
      const int nb[4][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
      for (const auto& k : nb) {
        const int nu = gu + k[0], nv = gv + k[1];
        if (nu < 0 || nv < 0 || nu >= gw || nv >= gh) continue;
        const int h = nv * gw + nu, hp = raw::pixel_index(nu * s, nv * s);
        if (!above[hp] || grid_region[h] >= 0) continue;
        const double d2 = (world[hp] - p).squaredNorm();
        if (d2 > limit || (o.smooth_join && d2 > tol2 && !smooth_step(gu, gv, k[0], k[1]))) continue;
        grid_region[h] = r;
        stack.push_back(h);
      }
    }
  }
  // Regions of at least min_cluster_points grid points are the clusters.
  std::vector<int> cluster_of(region_size.size(), -1);
  int clusters = 0;
  for (std::size_t r = 0; r < region_size.size(); ++r)
    if (region_size[r] >= o.min_cluster_points) cluster_of[r] = clusters++;
  std::vector<int> label(n, -1);
  for (int g = 0; g < gw * gh; ++g)
    if (grid_region[g] >= 0) label[raw::pixel_index(g % gw * s, g / gw * s)] = cluster_of[grid_region[g]];
  // Every full-resolution point joins its nearest labelled grid neighbour.
  std::vector<Detection> out(static_cast<std::size_t>(clusters));
  for (auto& d : out) {
    d.frame = f.frame;
    d.image_box = {1e9, 1e9, -1e9, -1e9};
    d.world_box.min = Eigen::Vector3d::Constant(1e18);
    d.world_box.max = Eigen::Vector3d::Constant(-1e18);
  }
  for (int v = 0; v < f.height; ++v)
    for (int u = 0; u < f.width; ++u) {
      const int i = raw::pixel_index(u, v);
      if (!above[i]) continue;
      int best = -1;
      double best_d = join2(world[i]);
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
  // A cluster that reaches the volume's ceiling is not a tabletop object but what leans into it
  // (the person's chest when no skeleton removed it).
  const double ceiling = o.max_height_mm - 10;
  out.erase(std::remove_if(out.begin(), out.end(), [&](const Detection& d) {
              if (d.num_points == 0) return true;
              // A sliver (the grazing side face of a larger object) is no object of its own.
              if (d.image_box.x2 - d.image_box.x1 + 1 < o.min_box_px || d.image_box.y2 - d.image_box.y1 + 1 < o.min_box_px)
                return true;
              double top = -1e18;
              for (int i : d.indices) top = std::max<double>(top, height[i]);
              return top >= ceiling;
            }), out.end());
  std::sort(out.begin(), out.end(), [](const Detection& a, const Detection& b) { return a.num_points > b.num_points; });
  res.objects = std::move(out);
  return res;
}

}  // namespace afford::perception
