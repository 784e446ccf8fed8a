#include "afford_simulator/simulator.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>
#include <stdexcept>

#include <Eigen/Geometry>

#include "afford_raw/camera.hpp"
#include "afford_raw/global_transform.hpp"
#include "afford_raw/rgbd.hpp"
#include "afford_raw/text_fields.hpp"
#include "body_model.hpp"
#include "scene_renderer.hpp"

namespace afford::simulator {

namespace fs = std::filesystem;
using V = Eigen::Vector3d;

std::array<SubjectStyle, 4> default_styles() {
  return {SubjectStyle{1, 1.0, false, 1750}, SubjectStyle{3, 1.25, false, 1650},
          SubjectStyle{4, 0.85, true, 1820}, SubjectStyle{5, 1.1, false, 1580}};
}

namespace {

constexpr double kPi = 3.14159265358979323846;

struct ObjectModel {
  V size;  // x (width), y (depth), z (height), mm
  std::array<std::uint8_t, 3> colour;
};

ObjectModel object_model(const std::string& type) {
  if (type == "bowl") return {{160, 160, 70}, {230, 230, 225}};
  if (type == "box") return {{200, 80, 280}, {220, 170, 40}};
  if (type == "milk") return {{90, 90, 230}, {245, 245, 250}};
  if (type == "cup") return {{80, 80, 100}, {200, 40, 40}};
  if (type == "medcinebox") return {{100, 60, 60}, {240, 240, 240}};
  if (type == "plate") return {{220, 220, 25}, {235, 235, 235}};
  if (type == "remote") return {{50, 180, 25}, {30, 30, 30}};
  if (type == "book") return {{160, 230, 35}, {60, 120, 60}};
  if (type == "microwave") return {{480, 360, 290}, {190, 190, 195}};
  if (type == "cloth") return {{150, 150, 15}, {90, 160, 220}};
  return {{120, 120, 120}, {128, 128, 128}};
}

double min_jerk(double t) { t = std::clamp(t, 0.0, 1.0); return t * t * t * (10 - 15 * t + 6 * t * t); }

// Everything about the scene that evolves while the script runs.
struct World {
  Body body;
  bool left_handed = false;
  std::vector<ObjectModel> models;
  std::vector<V> centre;        // bounding-box centres
  std::vector<double> tilt;     // rotation about x while pouring/drinking (rad)
  std::vector<double> door;     // door angle of openable objects
  int held = -1;
  V held_offset = V::Zero();    // object centre - hand, fixed at grasp time
  V hand, other_hand;
  std::vector<double> free_x;   // free table spots
  double side = 1;              // +1: dominant hand on the person's left (+x)
  V food = V::Zero();           // where the eating hand picks food up
  double sway_phase = 0;        // of the idle hand and body sway
};

double support_height(const World& w, int obj, const V& at, int into) {
  if (into >= 0) return w.centre[into].z() - w.models[into].size.z() / 2 + 20;  // inside the target
  double z = kTableTop;
  for (std::size_t k = 0; k < w.centre.size(); ++k) {
    if (static_cast<int>(k) == obj || w.models[k].size.x() > 400) continue;
    const V half = w.models[k].size / 2;
    if (std::abs(at.x() - w.centre[k].x()) < half.x() && std::abs(at.y() - w.centre[k].y()) < half.y())
      z = std::max(z, w.centre[k].z() + half.z());
  }
  return z;
}

V grasp_point(const World& w, int o) {
  const V c = w.centre[o];
  const V s = w.models[o].size;
  if (s.x() > 400) {  // a microwave: the door handle, on the side towards the table centre
    const double sgn = c.x() > 0 ? -1 : 1;
    const V hinge = c + V(-sgn * s.x() / 2, s.y() / 2, 0);
    const V handle0(sgn * (s.x() - 60), 20, 0);
    return hinge + Eigen::AngleAxisd(-sgn * w.door[o], V::UnitZ()) * handle0;
  }
  return c + V(0, s.y() / 2 * 0.6, s.z() * 0.2);  // the side facing the person, a little high
}

std::string make_id(const VideoOptions& o) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "1%1d%02d%02d%04d", o.style.subject % 10, o.activity % 100,
                o.variant % 100, static_cast<int>(o.seed % 10000));
  return buf;
}

// The random draws of one video, in the order the steps below make them (the output of a seed
// depends on that order).
struct Random {
  explicit Random(std::uint64_t seed) : engine(seed) {}
  std::mt19937_64 engine;
  std::normal_distribution<double> normal{0, 1};
  std::uniform_real_distribution<double> uniform{0, 1};
  double gauss() { return normal(engine); }
  double unif() { return uniform(engine); }
  std::uint64_t bits() { return engine(); }
};

// Camera: on a tripod in front of the table, pitched down; camera -> world.
Eigen::Matrix4d place_camera(Random& r) {
  const double pitch = 0.25 + 0.03 * r.gauss(), cam_h = 1150 + 40 * r.gauss();
  Eigen::Matrix4d t = Eigen::Matrix4d::Identity();
  t.block<3, 1>(0, 0) = V(1, 0, 0);
  t.block<3, 1>(0, 1) = V(0, std::cos(pitch), -std::sin(pitch));
  t.block<3, 1>(0, 2) = V(0, std::sin(pitch), std::cos(pitch));
  t.block<3, 1>(0, 3) = V(15 * r.gauss(), 0, cam_h);
  return t;
}

// The person behind the table and the script's objects on it, hands at rest.
World set_scene(const ActivityScript& script, const SubjectStyle& style, Random& r) {
  const std::size_t n_obj = script.object_types.size();
  World w;
  w.body.height = style.height_mm;
  w.body.base = V(40 * r.gauss(), 2200 + 30 * r.gauss(), 0);
  w.left_handed = style.left_handed;
  w.side = w.left_handed ? 1 : -1;
  // Table spots, shuffled; a microwave takes the outer spot on the dominant side.
  std::vector<double> spots = {-450, -225, 0, 225, 450};
  std::shuffle(spots.begin(), spots.end(), r.engine);
  for (std::size_t k = 0; k < n_obj; ++k) w.models.push_back(object_model(script.object_types[k]));
  const bool stacked = script.folder == "unstacking_objects";
  const bool food_inside = script.folder == "taking_food";  // the food waits in the microwave
  for (std::size_t k = 0; k < n_obj; ++k) {
    const V s = w.models[k].size;
    double x;
    if (s.x() > 400) {
      x = w.side * 390;
      spots.erase(std::remove_if(spots.begin(), spots.end(), [&](double v) { return v * w.side > 100; }), spots.end());
    } else if (stacked && k > 0) {
      x = w.centre[0].x();
    } else {
      x = spots.back() + 25 * r.gauss();
      spots.pop_back();
    }
    const double y = (s.x() > 400 ? 1620 : 1700) + 30 * r.gauss();
    double z = kTableTop + s.z() / 2;
    if (stacked && k > 0) z = w.centre[k - 1].z() + w.models[k - 1].size.z() / 2 + s.z() / 2;
    if (food_inside && k > 0) {
      x = w.centre[0].x();
      z = w.centre[0].z() - w.models[0].size.z() / 2 + 20 + s.z() / 2;
    }
    w.centre.push_back(V(x, k > 0 && food_inside ? w.centre[0].y() : y, z));
  }
  w.free_x = spots;
  w.tilt.assign(n_obj, 0);
  w.door.assign(n_obj, 0);
  w.hand = w.body.rest_hand(w.left_handed);
  w.other_hand = w.body.rest_hand(!w.left_handed);
  w.food = V(w.side * 80, 1750, kTableTop + 30);
  return w;
}

// Where the hand goes in one step: from `start` to `goal`, or along a door's arc.
struct StepPath {
  V start, goal;
  V hinge = V::Zero(), handle0 = V::Zero();
  double door0 = 0, door1 = 0;
};

V move_destination(World& w, const Step& step, Random& r) {
  auto object_goal = [&](const V& centre) { return V(centre - w.held_offset); };
  const int o = step.object;
  const ObjectModel* m = o >= 0 ? &w.models[o] : nullptr;
  const double h = m ? m->size.z() : 0;
  switch (step.destination) {
    case Destination::AboveTarget: {
      const V tc = w.centre[step.target];
      return object_goal(tc + V(0, 60, w.models[step.target].size.z() / 2 + h / 2 + 80));
    }
    case Destination::Mouth:
      return w.body.mouth() + (m ? V(0, -30, -h / 2) : V(0, 0, 0));
    case Destination::NewSpot: {
      double x = w.centre[o].x() + 150;
      if (!w.free_x.empty()) {
        std::swap(w.free_x[r.bits() % w.free_x.size()], w.free_x.back());
        x = w.free_x.back() + 25 * r.gauss();
        w.free_x.pop_back();
      }
      w.free_x.push_back(w.centre[o].x());  // its old spot is free now
      const V spot(x, 1700 + 30 * r.gauss(), 0);
      return object_goal(V(x, spot.y(), support_height(w, o, spot, -1) + h / 2 + 100));
    }
    case Destination::IntoTarget: {
      const V tc = w.centre[step.target];
      return object_goal(tc + V(0, w.models[step.target].size.y() / 2 + 70, 0));
    }
    case Destination::OntoStack: {
      const V base = w.centre[step.target];
      return object_goal(V(base.x(), base.y(), support_height(w, o, base, -1) + h / 2 + 100));
    }
    case Destination::Lift:
      return w.body.base + V(w.side * 0.08 * w.body.height, -0.28 * w.body.height, 0.66 * w.body.height);
    case Destination::Food:
    case Destination::None:
      break;
  }
  return w.food + V(0, 60, 40);
}

StepPath plan_step(World& w, const Step& step, Random& r) {
  StepPath p;
  p.start = p.goal = w.hand;
  const int o = step.object;
  switch (step.motion) {
    case Motion::Null:
      if (w.held < 0) p.goal = w.body.rest_hand(w.left_handed);
      break;
    case Motion::Reach:
      p.goal = o >= 0 ? grasp_point(w, o) : w.food;
      break;
    case Motion::Move:
      p.goal = move_destination(w, step, r);
      break;
    case Motion::Place: {
      const V c = w.centre[o];
      const double z = support_height(w, o, c, step.target) + w.models[o].size.z() / 2;
      V dest(c.x(), c.y(), z);
      if (step.target >= 0) dest = V(w.centre[step.target].x(), w.centre[step.target].y(), z);
      p.goal = dest - w.held_offset;
      break;
    }
    case Motion::Open:
    case Motion::Close: {
      p.door0 = w.door[o];
      p.door1 = step.motion == Motion::Open ? 1.1 : 0.0;
      const V c = w.centre[o];
      const V s = w.models[o].size;
      const double sgn = c.x() > 0 ? -1 : 1;
      p.hinge = c + V(-sgn * s.x() / 2, s.y() / 2, 0);
      p.handle0 = V(sgn * (s.x() - 60), 20, 0);
      break;
    }
    default:
      break;
  }
  return p;
}

// The hand at step time tau (0..1, minimum-jerk progress s) and video time secs; moves the door
// and tilts the held object where the motion does.
V hand_at(World& w, const Step& step, const StepPath& p, double tau, double secs) {
  const double s = min_jerk(tau);
  V hand = p.start + (p.goal - p.start) * s;
  switch (step.motion) {
    case Motion::Null:
      hand += V(8 * std::sin(2 * kPi * secs * 0.4 + w.sway_phase), 6 * std::sin(2 * kPi * secs * 0.3), 5 * std::sin(2 * kPi * secs * 0.5));
      break;
    case Motion::Reach:
    case Motion::Move:
      hand.z() += 70 * std::sin(kPi * s);  // hand paths arc upwards
      break;
    case Motion::Pour:
      hand += V(25 * std::sin(2 * kPi * 0.8 * secs), 0, -30 * std::sin(kPi * tau));
      if (w.held >= 0) w.tilt[w.held] = 1.9 * std::sin(kPi * std::min(1.0, tau * 1.15));
      break;
    case Motion::Open:
    case Motion::Close: {
      const int o = step.object;
      const ObjectModel& m = w.models[o];
      if (m.size.x() > 400) {
        w.door[o] = p.door0 + (p.door1 - p.door0) * s;
        const double sgn = w.centre[o].x() > 0 ? -1 : 1;
        hand = p.hinge + Eigen::AngleAxisd(-sgn * w.door[o], V::UnitZ()) * p.handle0;
      } else {  // a lid: twist and lift
        hand = p.start + V(15 * std::sin(2 * kPi * 1.5 * secs), 0, 45 * std::sin(kPi * tau));
      }
      break;
    }
    case Motion::Eat:
      hand = p.start + V(0, -10 * std::sin(2 * kPi * 1.2 * secs), -35 * std::abs(std::sin(2 * kPi * 0.9 * secs)));
      break;
    case Motion::Drink:
      hand = p.start + V(0, -8 * std::sin(kPi * tau), 10 * std::sin(kPi * tau));
      if (w.held >= 0) w.tilt[w.held] = 0.9 * std::sin(kPi * tau);
      break;
    case Motion::Clean:
      hand = p.start + V(50 * std::sin(2 * kPi * 1.4 * secs), 0, 45 * std::cos(2 * kPi * 1.4 * secs) - 45);
      break;
    case Motion::Place:
      break;
  }
  return hand;
}

// The body for the hand at `hand` (the held object follows it), the other hand idling.
BodyPose move_body(World& w, const V& hand, double secs) {
  w.hand = hand;
  if (w.held >= 0) w.centre[w.held] = hand + w.held_offset;
  const double other_sway = 2 * kPi * secs * 0.35;
  w.other_hand = w.body.rest_hand(!w.left_handed) + V(6 * std::sin(other_sway), 4 * std::cos(other_sway), 0);
  const double sway = 0.03 * std::sin(2 * kPi * secs / 4.5 + w.sway_phase);
  return w.left_handed ? w.body.pose(w.hand, w.other_hand, sway) : w.body.pose(w.other_hand, w.hand, sway);
}

// What the sensors keep between frames, and the camera they see through.
struct Sensors {
  Sensors(const Eigen::Matrix4d& camera_to_world, std::size_t objects)
      : rcw(camera_to_world.topLeftCorner<3, 3>()), cam(camera_to_world.topRightCorner<3, 1>()),
        prev_box(objects) {
    Eigen::Matrix3d p;
    p << 1, 0, 0, 0, 0, 1, 0, 1, 0;  // camera (X, Y, Z) -> OpenNI (x, y, z) = (X, Z, Y)
    to_openni = p * rcw.transpose();
  }
  Eigen::Matrix3d rcw;
  V cam;
  Eigen::Matrix3d to_openni;  // world direction -> OpenNI
  std::array<int, raw::kNumJoints> dropped_until{};
  std::vector<std::array<double, 4>> prev_box;
};

// Skeleton in OpenNI coordinates with jitter and dropouts: a tracked limb joint loses tracking
// for a while (confidence 0, position frozen).
raw::SkeletonFrame record_skeleton(const BodyPose& pose, int frame, const NoiseOptions& noise, Sensors& sn,
                                   const raw::Skeleton& so_far, Random& r) {
  static constexpr int limb_joints[] = {raw::kLeftElbow, raw::kRightElbow, raw::kLeftKnee, raw::kRightKnee,
                                        raw::kLeftHand, raw::kRightHand, raw::kLeftFoot, raw::kRightFoot};
  raw::SkeletonFrame sf;
  sf.frame = frame + 1;
  for (int j : limb_joints)
    if (sn.dropped_until[j] <= frame && r.unif() < noise.dropout_per_frame)
      sn.dropped_until[j] = frame + 5 + static_cast<int>(r.bits() % 16);
  for (int j = 0; j < raw::kNumJoints; ++j) {
    auto& js = sf.joints[j];
    const bool dropped = sn.dropped_until[j] > frame && !so_far.frames.empty();
    if (dropped) {
      js = so_far.frames.back().joints[j];
      js.position_confidence = 0;
      if (j < raw::kNumOrientedJoints) js.orientation_confidence = 0;
      continue;
    }
    const V noisy = pose.position[j] + noise.joint_jitter_mm * V(r.gauss(), r.gauss(), r.gauss());
    js.position = sn.to_openni * (noisy - sn.cam);
    js.position_confidence = 1;
    if (j < raw::kNumOrientedJoints) {
      js.orientation = sn.to_openni * pose.orientation[j];
      js.orientation_confidence = 1;
    }
  }
  return sf;
}

// Objects: projected boxes, tracker transform, perception's centroid with occlusion.
void record_objects(const World& w, const BodyPose& pose, int frame, const NoiseOptions& noise, Sensors& sn,
                    SimulatedVideo& video, Random& r) {
  SimulatedVideo::FrameScene scene;
  scene.joints_world = pose.position;
  for (std::size_t k = 0; k < w.models.size(); ++k) {
    const V half = w.models[k].size / 2;
    const Eigen::Matrix3d tilt = Eigen::AngleAxisd(w.tilt[k], V::UnitX()).toRotationMatrix();
    double u0 = 1e9, v0 = 1e9, u1 = -1e9, v1 = -1e9;
    for (int c = 0; c < 8; ++c) {
      const V corner = w.centre[k] + tilt * V(c & 1 ? half.x() : -half.x(), c & 2 ? half.y() : -half.y(), c & 4 ? half.z() : -half.z());
      const V px = raw::project(sn.rcw.transpose() * (corner - sn.cam));
      u0 = std::min(u0, px.x()); u1 = std::max(u1, px.x());
      v0 = std::min(v0, px.y()); v1 = std::max(v1, px.y());
    }
    std::array<double, 4> box = {u0, v0, u1, v1};
    for (double& b : box) b = std::lround(b + noise.box_jitter_px * r.gauss());
    box[0] = std::clamp(box[0], 0.0, 639.0); box[2] = std::clamp(box[2], box[0], 639.0);
    box[1] = std::clamp(box[1], 0.0, 479.0); box[3] = std::clamp(box[3], box[1], 479.0);
    raw::ObjectFrame of;
    of.frame = frame + 1;
    of.object_id = static_cast<int>(k) + 1;
    of.box = box;
    auto& prev = sn.prev_box[k];
    const double du = frame == 0 ? 0 : (box[0] + box[2] - prev[0] - prev[2]) / 2;
    const double dv = frame == 0 ? 0 : (box[1] + box[3] - prev[1] - prev[3]) / 2;
    of.transform = {1 + 0.002 * r.gauss(), 0.002 * r.gauss(), du + 0.3 * r.gauss(),
                    0.002 * r.gauss(), 1 + 0.002 * r.gauss(), dv + 0.3 * r.gauss()};
    prev = box;
    video.objects[k].frames.push_back(of);

    // Hand occlusion: share of the object's image box covered by a hand that is nearer the
    // camera than the object's back.
    const double area = std::max(1.0, (box[2] - box[0]) * (box[3] - box[1]));
    const V obj_cam = sn.rcw.transpose() * (w.centre[k] - sn.cam);
    double covered = 0;
    for (const V& hnd : {V(pose.position[raw::kLeftHand]), V(pose.position[raw::kRightHand])}) {
      const V hc = sn.rcw.transpose() * (hnd - sn.cam);
      if (hc.y() > obj_cam.y() + half.y()) continue;
      const V hp = raw::project(hc);
      const double rad = 75 / (hc.y() * raw::kScaleX);  // hand + wrist radius in pixels
      const double ox = std::max(0.0, std::min(box[2], hp.x() + rad) - std::max(box[0], hp.x() - rad));
      const double oy = std::max(0.0, std::min(box[3], hp.y() + rad) - std::max(box[1], hp.y() - rad));
      covered += ox * oy * 0.785 / area;  // the disc's share of its square
    }
    covered = std::min(covered, 1.0);
    int points = static_cast<int>(area * 0.7 * (1 - covered));
    if (covered > 0.6 && r.unif() < noise.full_occlusion_chance) points = static_cast<int>(r.bits() % 11);
    raw::ObjectCentroid oc;
    oc.frame = frame + 1;
    oc.points = points;
    if (!oc.occluded()) {
      // The visible surface (front and top) is nearer the camera than the box centre.
      const V visible = w.centre[k] + V(0, -half.y() * 0.5, half.z() * 0.3);
      oc.centroid = visible + noise.centroid_noise_mm * (1 + 3 * covered) * V(r.gauss(), r.gauss(), r.gauss());
    }
    video.centroids[k].push_back(oc);
    video.true_centres[k].push_back(w.centre[k]);
    scene.object_centre.push_back(w.centre[k]);
    scene.object_size.push_back(w.models[k].size);
    scene.object_tilt.push_back(w.tilt[k]);
  }
  video.scenes.push_back(std::move(scene));
}

// State changes at the end of a step: grasp at the end of a reach; release at the end of a place.
void end_step(World& w, const Step& step) {
  const int o = step.object;
  if (step.motion == Motion::Reach && o >= 0 && w.models[o].size.x() < 400) {
    w.held = o;
    w.held_offset = w.centre[o] - w.hand;
  }
  if (step.motion == Motion::Place || step.motion == Motion::Close || step.motion == Motion::Open) {
    if (w.held >= 0) w.tilt[w.held] = 0;
    if (step.motion == Motion::Place) w.held = -1;
  }
  if (step.motion == Motion::Pour || step.motion == Motion::Drink) if (w.held >= 0) w.tilt[w.held] = 0;
}

}  // namespace

SimulatedVideo simulate_video(const VideoOptions& opt) {
  if (opt.style.speed <= 0 || opt.style.height_mm < 1000 || opt.style.height_mm > 2300)
    throw std::invalid_argument("subject style out of range (speed > 0, height 1000..2300 mm)");
  const ActivityScript script = activity_script(opt.activity, opt.variant);
  Random r(opt.seed * 0x9E3779B97F4A7C15ULL + static_cast<std::uint64_t>(opt.activity) * 131 + opt.style.subject);

  SimulatedVideo video;
  video.id = opt.id.empty() ? make_id(opt) : opt.id;
  if (!raw::is_video_id(video.id)) throw std::invalid_argument("video id must have 10 digits: " + video.id);
  const std::size_t n_obj = script.object_types.size();
  video.activity_label = {video.id, script.short_name, opt.style.subject, script.object_types};
  video.global_transform = place_camera(r);
  World w = set_scene(script, opt.style, r);
  for (const auto& m : w.models) video.object_colours.push_back(m.colour);
  Sensors sensors(video.global_transform, n_obj);
  video.objects.resize(n_obj);
  video.centroids.resize(n_obj);
  video.true_centres.resize(n_obj);
  w.sway_phase = 2 * kPi * r.unif();

  int frame = 0;
  for (const Step& step : script.steps) {
    const double jitter = 0.75 + 0.55 * r.unif();
    const int frames = std::max(8, static_cast<int>(std::lround(step.frames * jitter / opt.style.speed)));
    video.labels.push_back({video.id, frame + 1, frame + frames, step.sub_activity, step_affordances(step, n_obj)});
    const StepPath path = plan_step(w, step, r);
    for (int i = 0; i < frames; ++i, ++frame) {
      const double tau = frames > 1 ? double(i) / (frames - 1) : 1.0;
      const double secs = frame / 30.0;
      const BodyPose pose = move_body(w, hand_at(w, step, path, tau, secs), secs);
      video.skeleton.frames.push_back(record_skeleton(pose, frame, opt.noise, sensors, video.skeleton, r));
      record_objects(w, pose, frame, opt.noise, sensors, video, r);
    }
    end_step(w, step);
  }
  return video;
}

void write_video(const SimulatedVideo& v, const VideoOptions& opt, const fs::path& dir) {
  fs::create_directories(dir / "objects");
  raw::write_skeleton(v.skeleton, dir / (v.id + ".txt"));
  for (std::size_t k = 0; k < v.objects.size(); ++k) {
    raw::write_object_track(v.objects[k], raw::object_track_path(dir, v.id, static_cast<int>(k) + 1));
    raw::write_centroids(v.centroids[k], raw::centroids_path(dir, v.id, static_cast<int>(k) + 1));
  }
  raw::write_global_transform(v.global_transform, raw::global_transform_path(dir, v.id));
  // Each video adds its lines; the whole file is rewritten atomically (raw::write_text_file) so
  // that a run stopped or out of disk never leaves half a line for the readers.
  auto append = [](const fs::path& f, const std::string& text) {
    std::error_code ec;
    raw::write_text_file(f, (fs::exists(f, ec) ? raw::read_text_file(f) : std::string()) + text);
  };
  append(dir / "activityLabel.txt", raw::format_activity_labels({v.activity_label}));
  append(dir / "labeling.txt", raw::format_labeling(v.labels));

  write_rendered_frames(v, opt, dir);  // RGB-D frames and objects/<id>_obj<k>_truth.txt
}

int simulate_dataset(const fs::path& out, const DatasetOptions& opt,
                     const std::function<void(const std::string&, int, int)>& progress) {
  std::vector<int> activities = opt.activities;
  if (activities.empty()) for (int a = 0; a < 10; ++a) activities.push_back(a);
  std::vector<SubjectStyle> styles = opt.styles;
  if (styles.empty()) { const auto d = default_styles(); styles.assign(d.begin(), d.end()); }
  if (opt.videos_per_pair < 1) throw std::invalid_argument("videos per subject and activity must be >= 1");
  const int total = static_cast<int>(styles.size() * activities.size()) * opt.videos_per_pair;
  int done = 0;
  // Per subject, the ids in fold order: repetition-major (every activity's first video, then
  // every activity's second, ...), so that the held-out third is spread over the activities.
  std::vector<std::vector<std::vector<std::string>>> ids(styles.size(), std::vector<std::vector<std::string>>(opt.videos_per_pair));
  for (std::size_t si = 0; si < styles.size(); ++si)
    for (int a : activities)
      for (int rep = 0; rep < opt.videos_per_pair; ++rep) {
        VideoOptions vo;
        vo.activity = a;
        vo.variant = static_cast<int>(si) + rep * 4;
        vo.style = styles[si];
        vo.seed = opt.seed * 1000003ULL + si * 7919 + static_cast<std::uint64_t>(a) * 104729 + rep * 15485863ULL;
        char buf[16];
        std::snprintf(buf, sizeof buf, "1%1d%02d%02d%04d", styles[si].subject % 10, a, rep % 100,
                      static_cast<int>(opt.seed % 10000));
        vo.id = buf;
        vo.noise = opt.noise;
        vo.rgbd = opt.rgbd;
        vo.rgbd_max_frames = opt.rgbd_max_frames;
        const SimulatedVideo v = simulate_video(vo);
        const fs::path dir = out / ("Subject" + std::to_string(styles[si].subject) + "_annotations") /
                             std::string(activity_script(a, 0).folder);
        write_video(v, vo, dir);
        ids[si][rep].push_back(v.id);
        if (progress) progress(v.id, ++done, total);
      }
  // Leave-one-subject-out lists in the authors' format (fold k = subject k's first ~2/3 in the
  // order above, cvfold k the rest: with 3 videos per pair, one of every activity; the activity
  // SVM of `--activity-training cvfold` trains on the cvfold rows, and an activity-major order
  // had left 6 of the 10 activities out of them; `truth+cvfold` adds the true-label rows).
  if (styles.size() == 4) {
    fs::create_directories(out / "folds");
    for (std::size_t si = 0; si < 4; ++si) {
      std::vector<std::string> order;
      for (const auto& rep : ids[si]) order.insert(order.end(), rep.begin(), rep.end());
      const std::size_t n_fold = (order.size() * 2 + 2) / 3;
      std::string fold, cvfold;
      for (std::size_t i = 0; i < order.size(); ++i)
        (i < n_fold ? fold : cvfold) += "/<path_to_files>/" + order[i] + ".txt\n";
      raw::write_text_file(out / "folds" / ("fold" + std::to_string(si + 1) + ".txt"), fold);
      raw::write_text_file(out / "folds" / ("cvfold" + std::to_string(si + 1) + ".txt"), cvfold);
    }
  }
  return total;
}

}  // namespace afford::simulator
