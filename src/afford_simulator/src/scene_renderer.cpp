#include "scene_renderer.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Geometry>

#include "afford_raw/object_track.hpp"

namespace afford::simulator {

namespace fs = std::filesystem;

namespace {
using V = Eigen::Vector3d;
using Rgb = std::array<std::uint8_t, 3>;
constexpr double kInf = std::numeric_limits<double>::infinity();

struct Sphere { V c; double r; Rgb colour; };

bool slab(const V& o, const V& d, const V& lo, const V& hi, double& t_hit, int* axis = nullptr) {
  double t0 = 0, t1 = kInf;
  int entry = -1;
  for (int a = 0; a < 3; ++a) {
    if (std::abs(d[a]) < 1e-12) {
      if (o[a] < lo[a] || o[a] > hi[a]) return false;
      continue;
    }
    double ta = (lo[a] - o[a]) / d[a], tb = (hi[a] - o[a]) / d[a];
    if (ta > tb) std::swap(ta, tb);
    if (ta > t0) { t0 = ta; entry = a; }
    t1 = std::min(t1, tb);
    if (t0 > t1) return false;
  }
  t_hit = t0;
  if (axis) *axis = entry;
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

// An object of one frame in its own frame: centred, upright, tilted about world x by the script.
struct PlacedObject {
  ObjectAppearance look;
  V centre, half;
  Eigen::Matrix3d rot;  // local -> world
  V lo, hi;             // world bounding box, to skip rays quickly
};

struct Hit { double t = kInf; V p, n; };  // local point and normal

Hit hit_object(const PlacedObject& ob, const V& o_world, const V& d_world) {
  Hit h;
  double t;
  if (!slab(o_world, d_world, ob.lo, ob.hi, t)) return h;
  const V o = ob.rot.transpose() * (o_world - ob.centre), d = ob.rot.transpose() * d_world;
  if (ob.look.shape == ObjectShape::Box) {
    int axis = -1;
    if (!slab(o, d, -ob.half, ob.half, t, &axis) || axis < 0) return h;
    h.t = t;
    h.p = o + t * d;
    h.n = V::Zero();
    h.n[axis] = d[axis] > 0 ? -1 : 1;
    return h;
  }
  // Upright elliptic cylinder: side, then the caps.
  const double rx = ob.half.x(), ry = ob.half.y(), hz = ob.half.z();
  const double a = d.x() * d.x() / (rx * rx) + d.y() * d.y() / (ry * ry);
  const double b = 2 * (o.x() * d.x() / (rx * rx) + o.y() * d.y() / (ry * ry));
  const double c = o.x() * o.x() / (rx * rx) + o.y() * o.y() / (ry * ry) - 1;
  const double disc = b * b - 4 * a * c;
  if (a > 1e-18 && disc >= 0) {
    const double ts = (-b - std::sqrt(disc)) / (2 * a);
    const V p = o + ts * d;
    if (ts > 0 && std::abs(p.z()) <= hz) {
      h.t = ts;
      h.p = p;
      h.n = V(p.x() / (rx * rx), p.y() / (ry * ry), 0).normalized();
    }
  }
  if (std::abs(d.z()) > 1e-12)
    for (double zc : {hz, -hz}) {
      const double tc = (zc - o.z()) / d.z();
      const V p = o + tc * d;
      if (tc > 0 && tc < h.t && p.x() * p.x() / (rx * rx) + p.y() * p.y() / (ry * ry) <= 1) {
        h.t = tc;
        h.p = p;
        h.n = V(0, 0, zc > 0 ? 1 : -1);
      }
    }
  return h;
}

Rgb scale(const Rgb& c, double f) {
  Rgb out;
  for (int i = 0; i < 3; ++i) out[i] = static_cast<std::uint8_t>(std::clamp(c[i] * f, 0.0, 255.0));
  return out;
}

double frac(double x) { return x - std::floor(x); }

// The pattern's colour at a local surface point (u* in [0, 1] across the object's extent).
Rgb surface_colour(const ObjectAppearance& a, const V& half, const V& p, const V& n) {
  const double ux = 0.5 + p.x() / (2 * half.x()), uy = 0.5 + p.y() / (2 * half.y()), uz = 0.5 + p.z() / (2 * half.z());
  const bool top = n.z() > 0.7, front = std::abs(n.y()) > 0.7 && !top, side = !top && !front && n.z() > -0.7;
  const Rgb white{238, 236, 228}, dark{32, 30, 34};
  switch (a.pattern) {
    case ObjectPattern::Plain: break;
    case ObjectPattern::CerealBox:
      if (front) {
        if (uz > 0.74) return a.accent;                                     // the brand band
        if (std::hypot(ux - 0.5, uz - 0.32) < 0.12) return a.accent;         // the bowl picture
        if (ux > 0.2 && ux < 0.8 && uz > 0.14 && uz < 0.5) return white;
      }
      if (side) return scale(a.base, 0.85);
      break;
    case ObjectPattern::MilkBand:
      if (top) return a.accent;                                             // the cap
      if (side && uz > 0.35 && uz < 0.62) return a.accent;                  // the label
      break;
    case ObjectPattern::CupBand:
      if (top) return {70, 42, 26};                                         // coffee
      if (uz > 0.78) return a.accent;
      break;
    case ObjectPattern::BowlRim:
      if (top) return scale(a.base, 0.55);                                  // the inside, in shadow
      if (uz > 0.78) return a.accent;
      break;
    case ObjectPattern::Cross: {
      const double s = top ? uy : uz;
      if ((top || front) && ((std::abs(ux - 0.5) < 0.1 && s > 0.2 && s < 0.8) || (std::abs(s - 0.5) < 0.1 && ux > 0.25 && ux < 0.75)))
        return a.accent;
      break;
    }
    case ObjectPattern::PlateRing: {
      const double r = std::hypot(2 * ux - 1, 2 * uy - 1);
      if (!top || (r > 0.7 && r < 0.88)) return a.accent;
      break;
    }
    case ObjectPattern::Buttons:
      if (top) {
        if (uy < 0.12) return ux > 0.6 ? Rgb{200, 30, 30} : a.base;         // the power button
        const double cx = frac(ux * 3) - 0.5, cy = frac(uy * 7) - 0.5;
        if (cx * cx + cy * cy < 0.09) return a.accent;
      }
      break;
    case ObjectPattern::BookCover:
      if (top && ux > 0.15 && ux < 0.85 && uy > 0.55 && uy < 0.78) return a.accent;  // the title
      if (!top && n.z() > -0.7 && n.x() < 0.7) return white;                         // the pages
      break;
    case ObjectPattern::Microwave:
      if (front && n.y() < 0) {
        if (ux > 0.06 && ux < 0.64 && uz > 0.14 && uz < 0.86) return dark;  // the window
        if (ux > 0.72 && ux < 0.94 && uz > 0.2 && uz < 0.8 && frac(uz * 8) < 0.4) return a.accent;
      }
      break;
    case ObjectPattern::Checks:
      if (top && (static_cast<int>(std::floor(p.x() / 30) + std::floor(p.y() / 30)) & 1)) return a.accent;
      break;
  }
  return a.base;
}

std::uint64_t mix(std::uint64_t h) {
  h ^= h >> 33; h *= 0xff51afd7ed558ccdULL; h ^= h >> 33; h *= 0xc4ceb9fe1a85ec53ULL; h ^= h >> 33;
  return h;
}
}  // namespace

ObjectAppearance object_appearance(const std::string& type, const std::string& video_id, int k) {
  ObjectAppearance a;
  auto set = [&](ObjectShape s, ObjectPattern p, Rgb base, Rgb accent) { a = {s, p, base, accent}; };
  if (type == "bowl") set(ObjectShape::Bowl, ObjectPattern::BowlRim, {232, 230, 222}, {60, 110, 190});
  else if (type == "box") set(ObjectShape::Box, ObjectPattern::CerealBox, {225, 172, 38}, {190, 35, 40});
  else if (type == "milk") set(ObjectShape::Cylinder, ObjectPattern::MilkBand, {246, 246, 250}, {40, 90, 200});
  else if (type == "cup") set(ObjectShape::Cylinder, ObjectPattern::CupBand, {200, 40, 40}, {240, 240, 235});
  else if (type == "medcinebox") set(ObjectShape::Box, ObjectPattern::Cross, {240, 240, 240}, {210, 30, 40});
  else if (type == "plate") set(ObjectShape::Cylinder, ObjectPattern::PlateRing, {240, 240, 236}, {30, 120, 90});
  else if (type == "remote") set(ObjectShape::Box, ObjectPattern::Buttons, {32, 32, 34}, {170, 170, 180});
  else if (type == "book") set(ObjectShape::Box, ObjectPattern::BookCover, {50, 115, 60}, {230, 200, 60});
  else if (type == "microwave") set(ObjectShape::Box, ObjectPattern::Microwave, {190, 190, 196}, {90, 220, 120});
  else if (type == "cloth") set(ObjectShape::Box, ObjectPattern::Checks, {80, 150, 215}, {235, 235, 240});
  // Instance variation: brightness +-10 %, each channel +-8, fixed by the video and the object.
  std::uint64_t h = 1469598103934665603ULL;  // FNV-1a of the id: the same on every platform
  for (unsigned char ch : video_id) h = (h ^ ch) * 1099511628211ULL;
  h = mix(h ^ mix(static_cast<std::uint64_t>(k) + 0x9E37));
  const double bright = 0.9 + 0.2 * double(h % 1001) / 1000;
  for (Rgb* c : {&a.base, &a.accent})
    for (int i = 0; i < 3; ++i) {
      h = mix(h + 1);
      const double v = (*c)[i] * bright + double(h % 17) - 8;
      (*c)[i] = static_cast<std::uint8_t>(std::clamp(v, 0.0, 255.0));
    }
  return a;
}

RenderedFrame render_scene(const SimulatedVideo& video, int fi, double depth_noise, std::mt19937_64& rng) {
  const auto& scene = video.scenes.at(fi);
  const Eigen::Matrix3d r = video.global_transform.topLeftCorner<3, 3>();
  const V origin = video.global_transform.topRightCorner<3, 1>();
  RenderedFrame rendered;
  raw::RgbdFrame& out = rendered.rgbd;
  out.frame = video.skeleton.frames.at(fi).frame;
  out.resize(raw::kImageWidth, raw::kImageHeight);

  // The person: spheres on the joints and along the bones.
  std::vector<Sphere> body;
  const Rgb skin{224, 172, 140}, shirt{40, 70, 150}, trousers{50, 50, 55};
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

  const std::size_t n_obj = scene.object_centre.size();
  std::vector<PlacedObject> objects(n_obj);
  for (std::size_t k = 0; k < n_obj; ++k) {
    PlacedObject& ob = objects[k];
    const std::string type = k < video.activity_label.object_types.size() ? video.activity_label.object_types[k] : "";
    ob.look = object_appearance(type, video.id, static_cast<int>(k));
    ob.centre = scene.object_centre[k];
    ob.half = scene.object_size[k] / 2;
    const double tilt = k < scene.object_tilt.size() ? scene.object_tilt[k] : 0.0;
    ob.rot = Eigen::AngleAxisd(tilt, V::UnitX()).toRotationMatrix();
    const V ext = ob.rot.cwiseAbs() * ob.half;  // the tilted box's world half extent
    ob.lo = ob.centre - ext;
    ob.hi = ob.centre + ext;
  }
  rendered.truth.assign(n_obj, {});
  std::vector<std::array<int, 4>> span(n_obj, {raw::kImageWidth, raw::kImageHeight, -1, -1});
  const V light = V(0.3, -0.5, 0.8).normalized();

  std::normal_distribution<double> noise(0, 1);
  for (int v = 0; v < out.height; ++v)
    for (int u = 0; u < out.width; ++u) {
      const V dir = r * V((u - 320.0) * raw::kScaleX, 1.0, (240.0 - v) * raw::kScaleZ);  // depth = t
      double best = kInf;
      Rgb colour{0, 0, 0};
      int best_object = -1;
      auto consider = [&](double t, const Rgb& c) {
        if (t > 0 && t < best) { best = t; colour = c; best_object = -1; return true; }
        return false;
      };
      if (dir.z() < 0) consider(-origin.z() / dir.z(), {120, 120, 118});          // floor
      if (dir.y() > 0) consider((3600 - origin.y()) / dir.y(), {200, 190, 170});  // back wall
      if (dir.z() < 0) {                                                           // table top
        const double t = (kTableTop - origin.z()) / dir.z();
        const V p = origin + t * dir;
        if (p.x() > kTableMinX && p.x() < kTableMaxX && p.y() > kTableMinY && p.y() < kTableMaxY)
          consider(t, {150, 100, 60});
      }
      for (std::size_t k = 0; k < n_obj; ++k) {
        const Hit h = hit_object(objects[k], origin, dir);
        if (h.t >= best) continue;
        const V n_world = objects[k].rot * h.n;
        const double shade = 0.6 + 0.4 * std::max(0.0, n_world.dot(light));
        consider(h.t, scale(surface_colour(objects[k].look, objects[k].half, h.p, h.n), shade));
        best_object = static_cast<int>(k);
      }
      const int behind_person = best_object;  // what the pixel would show without the person
      double t_body;
      if (slab(origin, dir, body_lo, body_hi, t_body) && t_body < best)
        for (const auto& s : body) consider(hit_sphere(origin, dir, s), s.colour);
      if (behind_person >= 0) ++rendered.truth[behind_person].unoccluded_pixels;
      if (best_object >= 0) {
        auto& sp = span[best_object];
        sp = {std::min(sp[0], u), std::min(sp[1], v), std::max(sp[2], u), std::max(sp[3], v)};
        ++rendered.truth[best_object].visible_pixels;
      }
      const std::size_t i = static_cast<std::size_t>(v) * out.width + u;
      if (best < 4000) {
        const double d = best + depth_noise * best * best * noise(rng);
        out.depth[i] = static_cast<std::uint16_t>(std::clamp(std::lround(d), 1L, 65535L));
      }
      for (int c = 0; c < 3; ++c) out.rgb[i * 3 + c] = colour[c];
    }
  for (std::size_t k = 0; k < n_obj; ++k)
    if (rendered.truth[k].visible())
      rendered.truth[k].box = {double(span[k][0]), double(span[k][1]), double(span[k][2]), double(span[k][3])};
  return rendered;
}

raw::ObjectFrame truth_frame(const ObjectTruth& t, int frame, int object_id) {
  raw::ObjectFrame f;
  f.frame = frame;
  f.object_id = object_id;
  f.box = t.box;
  f.transform = {double(t.visible_pixels), double(t.unoccluded_pixels), 0, 0, 0, 0};
  return f;
}

void write_rendered_frames(const SimulatedVideo& v, const VideoOptions& opt, const fs::path& dir) {
  if (opt.rgbd == RgbdOutput::None) return;
  const int n = opt.rgbd_max_frames < 0 ? static_cast<int>(v.scenes.size())
                                        : std::min<int>(opt.rgbd_max_frames, static_cast<int>(v.scenes.size()));
  std::mt19937_64 rng(opt.seed ^ 0xD1B54A32D192ED03ULL);
  std::vector<raw::ObjectTrack> truth(v.scenes.empty() ? 0 : v.scenes.front().object_centre.size());
  auto keep_truth = [&](const RenderedFrame& f) {
    for (std::size_t k = 0; k < truth.size() && k < f.truth.size(); ++k)
      truth[k].frames.push_back(truth_frame(f.truth[k], f.rgbd.frame, static_cast<int>(k) + 1));
  };
  if (opt.rgbd == RgbdOutput::Text) {
    raw::RgbdTextWriter writer(raw::rgbd_text_path(dir, v.id));
    for (int i = 0; i < n; ++i) {
      const RenderedFrame f = render_scene(v, i, opt.noise.depth_noise, rng);
      writer.write(f.rgbd);
      keep_truth(f);
    }
  } else {
    fs::create_directories(dir / v.id);
    for (int i = 0; i < n; ++i) {
      const RenderedFrame f = render_scene(v, i, opt.noise.depth_noise, rng);
      raw::write_png_pair(f.rgbd, dir / v.id);
      keep_truth(f);
    }
  }
  fs::create_directories(dir / "objects");
  for (std::size_t k = 0; k < truth.size(); ++k)
    raw::write_object_track(truth[k], raw::truth_track_path(dir, v.id, static_cast<int>(k) + 1));
}

}  // namespace afford::simulator
