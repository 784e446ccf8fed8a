#include "scene_renderer.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace afford::simulator {

namespace {
using V = Eigen::Vector3d;
constexpr double kInf = std::numeric_limits<double>::infinity();

struct Sphere { V c; double r; std::array<std::uint8_t, 3> colour; };

bool slab(const V& o, const V& d, const V& lo, const V& hi, double& t_hit) {
  double t0 = 0, t1 = kInf;
  for (int a = 0; a < 3; ++a) {
    if (std::abs(d[a]) < 1e-12) {
      if (o[a] < lo[a] || o[a] > hi[a]) return false;
      continue;
    }
    double ta = (lo[a] - o[a]) / d[a], tb = (hi[a] - o[a]) / d[a];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1) return false;
  }
  t_hit = t0;
  return true;
}

double hit_sphere(const V& o, const V& d, const Sphere& s) {
  const V oc = o - s.c;
  const double a = d.squaredNorm(), b = oc.dot(d), c = oc.squaredNorm() - s.r * s.r;
  const double disc = b * b - a * c;
  if (disc < 0) return kInf;
  const double t = (-b - std::sqrt(disc)) / a;
  return t > 0 ? t : kInf;
}
}  // namespace

raw::RgbdFrame render_frame(const SimulatedVideo& video, int fi, double depth_noise, std::mt19937_64& rng) {
  const auto& scene = video.scenes.at(fi);
  const Eigen::Matrix3d r = video.global_transform.topLeftCorner<3, 3>();
  const V origin = video.global_transform.topRightCorner<3, 1>();
  raw::RgbdFrame out;
  out.frame = video.skeleton.frames.at(fi).frame;
  out.resize(raw::kImageWidth, raw::kImageHeight);

  // The person: spheres on the joints and along the bones.
  std::vector<Sphere> body;
  const std::array<std::uint8_t, 3> skin{224, 172, 140}, shirt{40, 70, 150}, trousers{50, 50, 55};
  using raw::Joint;
  const std::pair<int, int> bones[] = {
      {Joint::kHead, Joint::kNeck}, {Joint::kNeck, Joint::kTorso}, {Joint::kLeftShoulder, Joint::kLeftElbow},
      {Joint::kLeftElbow, Joint::kLeftHand}, {Joint::kRightShoulder, Joint::kRightElbow},
      {Joint::kRightElbow, Joint::kRightHand}, {Joint::kLeftShoulder, Joint::kRightShoulder},
      {Joint::kLeftHip, Joint::kRightHip}, {Joint::kTorso, Joint::kLeftHip}, {Joint::kTorso, Joint::kRightHip},
      {Joint::kLeftHip, Joint::kLeftKnee}, {Joint::kLeftKnee, Joint::kLeftFoot},
      {Joint::kRightHip, Joint::kRightKnee}, {Joint::kRightKnee, Joint::kRightFoot}};
  for (const auto& [a, b] : bones) {
    const V pa = scene.joints_world[a], pb = scene.joints_world[b];
    const int n = std::max(1, static_cast<int>((pb - pa).norm() / 50));
    const bool leg = a >= Joint::kLeftHip || b == Joint::kLeftKnee;
    for (int i = 0; i <= n; ++i)
      body.push_back({pa + (pb - pa) * (double(i) / n), leg ? 70.0 : 55.0, leg ? trousers : shirt});
  }
  body.push_back({scene.joints_world[Joint::kHead], 105, skin});
  body.push_back({scene.joints_world[Joint::kTorso], 140, shirt});
  body.push_back({scene.joints_world[Joint::kLeftHand], 50, skin});
  body.push_back({scene.joints_world[Joint::kRightHand], 50, skin});
  V body_lo = V::Constant(kInf), body_hi = V::Constant(-kInf);
  for (const auto& s : body) {
    body_lo = body_lo.cwiseMin(s.c - V::Constant(s.r));
    body_hi = body_hi.cwiseMax(s.c + V::Constant(s.r));
  }

  std::normal_distribution<double> noise(0, 1);
  for (int v = 0; v < out.height; ++v)
    for (int u = 0; u < out.width; ++u) {
      const V dir = r * V((u - 320.0) * raw::kScaleX, 1.0, (240.0 - v) * raw::kScaleZ);  // depth = t
      double best = kInf;
      std::array<std::uint8_t, 3> colour{0, 0, 0};
      auto consider = [&](double t, const std::array<std::uint8_t, 3>& c) {
        if (t > 0 && t < best) { best = t; colour = c; }
      };
      if (dir.z() < 0) consider(-origin.z() / dir.z(), {120, 120, 118});          // floor
      if (dir.y() > 0) consider((3600 - origin.y()) / dir.y(), {200, 190, 170});  // back wall
      if (dir.z() < 0) {                                                           // table top
        const double t = (kTableTop - origin.z()) / dir.z();
        const V p = origin + t * dir;
        if (p.x() > kTableMinX && p.x() < kTableMaxX && p.y() > kTableMinY && p.y() < kTableMaxY)
          consider(t, {150, 100, 60});
      }
      for (std::size_t k = 0; k < scene.object_centre.size(); ++k) {
        double t;
        const V half = scene.object_size[k] / 2;
        if (slab(origin, dir, scene.object_centre[k] - half, scene.object_centre[k] + half, t))
          consider(t, video.object_colours[k]);
      }
      double t_body;
      if (slab(origin, dir, body_lo, body_hi, t_body) && t_body < best)
        for (const auto& s : body) consider(hit_sphere(origin, dir, s), s.colour);
      const std::size_t i = static_cast<std::size_t>(v) * out.width + u;
      if (best < 4000) {
        const double d = best + depth_noise * best * best * noise(rng);
        out.depth[i] = static_cast<std::uint16_t>(std::clamp(std::lround(d), 1L, 65535L));
      }
      for (int c = 0; c < 3; ++c) out.rgb[i * 3 + c] = colour[c];
    }
  return out;
}

}  // namespace afford::simulator
