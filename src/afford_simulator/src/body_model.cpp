#include "body_model.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

namespace afford::simulator {

namespace {
using V = Eigen::Vector3d;
using raw::Joint;

Eigen::Matrix3d rot_x(double a) { return Eigen::AngleAxisd(a, V::UnitX()).toRotationMatrix(); }
Eigen::Matrix3d rot_z(double a) { return Eigen::AngleAxisd(a, V::UnitZ()).toRotationMatrix(); }

// Joint frame axes of an upright person facing -y, in the OpenNI convention once seen from the
// camera: x to the image right (the person's left), y up, z away from the camera.
Eigen::Matrix3d upright_frame() {
  Eigen::Matrix3d w;
  w.col(0) = V::UnitX();
  w.col(1) = V::UnitZ();
  w.col(2) = V::UnitY();
  return w;
}

// A limb frame with x along the bone (pointing away from the body centre line), same handedness.
Eigen::Matrix3d bone_frame(const V& from, const V& to, bool left) {
  V x = (to - from).normalized();
  if (!left) x = -x;
  V y = V::UnitZ() - V::UnitZ().dot(x) * x;
  if (y.norm() < 1e-6) y = V::UnitY() - V::UnitY().dot(x) * x;
  y.normalize();
  Eigen::Matrix3d w;
  w.col(0) = x;
  w.col(1) = y;
  w.col(2) = -(x.cross(y));
  return w;
}

// Two-bone IK: the elbow of an arm from shoulder s to hand h with bone lengths a, b, bending
// towards `pole`.
V elbow(const V& s, const V& h, double a, double b, const V& pole) {
  const V sh = h - s;
  const double d = std::clamp(sh.norm(), 1e-6, a + b - 1e-6);
  const V u = sh.normalized();
  V v = pole - pole.dot(u) * u;
  v = v.norm() < 1e-9 ? V(0, 0, -1) : v.normalized();
  const double cos_a = std::clamp((a * a + d * d - b * b) / (2 * a * d), -1.0, 1.0);
  return s + a * (cos_a * u + std::sqrt(1 - cos_a * cos_a) * v);
}
}  // namespace

V Body::shoulder(bool left, double lean) const {
  const V hip = base + V(0, 0, 0.53 * height);
  const V rel(left ? 0.105 * height : -0.105 * height, 0, 0.28 * height);
  return hip + rot_x(lean) * rel;
}

V Body::mouth() const { return base + V(0, -0.06 * height, 0.875 * height); }

V Body::rest_hand(bool left) const {
  return base + V(left ? 0.16 * height : -0.16 * height, -0.05 * height, 0.50 * height);
}

BodyPose Body::pose(const V& left_hand, const V& right_hand, double sway) const {
  const double reach = 0.97 * (upper_arm() + forearm());
  auto fits = [&](double lean) {
    return (left_hand - shoulder(true, lean)).norm() <= reach &&
           (right_hand - shoulder(false, lean)).norm() <= reach;
  };
  double lean = 0;
  if (!fits(0)) {
    double lo = 0, hi = 0.9;
    if (fits(hi)) {
      for (int i = 0; i < 30; ++i) {
        const double mid = 0.5 * (lo + hi);
        (fits(mid) ? hi : lo) = mid;
      }
    }
    lean = hi;
  }
  const Eigen::Matrix3d yaw = rot_z(sway);
  const Eigen::Matrix3d upper = yaw * rot_x(lean);
  const V hip = base + V(0, 0, 0.53 * height);
  BodyPose p;
  auto up = [&](double x, double z) { return V(hip + upper * V(x * height, 0, z * height)); };
  auto low = [&](double x, double y, double z) { return V(hip + yaw * V(x * height, y * height, z * height)); };
  p.position[Joint::kTorso] = up(0, 0.12);
  p.position[Joint::kNeck] = up(0, 0.30);
  p.position[Joint::kHead] = up(0, 0.40);
  p.position[Joint::kLeftShoulder] = up(0.105, 0.28);
  p.position[Joint::kRightShoulder] = up(-0.105, 0.28);
  p.position[Joint::kLeftHip] = low(0.055, 0, 0);
  p.position[Joint::kRightHip] = low(-0.055, 0, 0);
  p.position[Joint::kLeftKnee] = low(0.06, -0.01, -0.25);
  p.position[Joint::kRightKnee] = low(-0.06, -0.01, -0.25);
  p.position[Joint::kLeftFoot] = low(0.07, -0.03, -0.50);
  p.position[Joint::kRightFoot] = low(-0.07, -0.03, -0.50);
  // Hands out of reach are pulled back along the shoulder-hand line.
  auto clamp_hand = [&](const V& s, const V& h) {
    const V d = h - s;
    return d.norm() <= reach ? h : V(s + d.normalized() * reach);
  };
  const V lh = clamp_hand(p.position[Joint::kLeftShoulder], left_hand);
  const V rh = clamp_hand(p.position[Joint::kRightShoulder], right_hand);
  p.position[Joint::kLeftHand] = lh;
  p.position[Joint::kRightHand] = rh;
  p.position[Joint::kLeftElbow] = elbow(p.position[Joint::kLeftShoulder], lh, upper_arm(), forearm(), V(0.5, 0.3, -1));
  p.position[Joint::kRightElbow] = elbow(p.position[Joint::kRightShoulder], rh, upper_arm(), forearm(), V(-0.5, 0.3, -1));

  const Eigen::Matrix3d upright = upright_frame();
  for (int j : {Joint::kHead, Joint::kNeck, Joint::kTorso}) p.orientation[j] = upper * upright;
  for (int j : {Joint::kLeftHip, Joint::kRightHip}) p.orientation[j] = yaw * upright;
  p.orientation[Joint::kLeftShoulder] = bone_frame(p.position[Joint::kLeftShoulder], p.position[Joint::kLeftElbow], true);
  p.orientation[Joint::kLeftElbow] = bone_frame(p.position[Joint::kLeftElbow], lh, true);
  p.orientation[Joint::kRightShoulder] = bone_frame(p.position[Joint::kRightShoulder], p.position[Joint::kRightElbow], false);
  p.orientation[Joint::kRightElbow] = bone_frame(p.position[Joint::kRightElbow], rh, false);
  p.orientation[Joint::kLeftKnee] = bone_frame(p.position[Joint::kLeftKnee], p.position[Joint::kLeftFoot], true);
  p.orientation[Joint::kRightKnee] = bone_frame(p.position[Joint::kRightKnee], p.position[Joint::kRightFoot], false);
  for (int j = raw::kNumOrientedJoints; j < raw::kNumJoints; ++j) p.orientation[j] = Eigen::Matrix3d::Identity();
  return p;
}

}  // namespace afford::simulator
