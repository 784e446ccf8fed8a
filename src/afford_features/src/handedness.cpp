#include "afford_features/handedness.hpp"

#include <algorithm>
#include <utility>

#include "afford_raw/camera.hpp"

namespace afford::features {

namespace {
using V = Eigen::Vector3d;

constexpr std::pair<int, int> kSwapped[] = {{raw::kLeftShoulder, raw::kRightShoulder}, {raw::kLeftElbow, raw::kRightElbow},
                                            {raw::kLeftHip, raw::kRightHip},           {raw::kLeftKnee, raw::kRightKnee},
                                            {raw::kLeftHand, raw::kRightHand},         {raw::kLeftFoot, raw::kRightFoot}};

int partner(int joint) {
  for (const auto& [l, r] : kSwapped) {
    if (joint == l) return r;
    if (joint == r) return l;
  }
  return joint;
}
}  // namespace

Mirror::Mirror(const raw::SkeletonFrame& first, const Eigen::Matrix4d& t) {
  const V torso = first.joints[raw::kTorso].position;
  x0_ = torso.x();
  u0_ = raw::project(raw::openni_to_camera(torso)).x();
  normal_ = t.block<3, 1>(0, 0).normalized();  // the camera's x axis in the world
  point_ = raw::joint_to_world(t, torso);
}

raw::SkeletonFrame Mirror::skeleton(const raw::SkeletonFrame& s) const {
  const Eigen::Matrix3d m = V(-1, 1, 1).asDiagonal();
  raw::SkeletonFrame out;
  out.frame = s.frame;
  for (int j = 0; j < raw::kNumJoints; ++j) {
    raw::JointState js = s.joints[partner(j)];
    js.position.x() = 2 * x0_ - js.position.x();
    js.orientation = m * js.orientation * m;
    out.joints[j] = js;
  }
  return out;
}

raw::ObjectFrame Mirror::box(const raw::ObjectFrame& b) const {
  raw::ObjectFrame out = b;
  out.box = {2 * u0_ - b.box[2], b.box[1], 2 * u0_ - b.box[0], b.box[3]};
  // (a11, a12, tx, a21, a22, ty) -> F A F with F = diag(-1, 1).
  out.transform[1] = -b.transform[1];
  out.transform[2] = -b.transform[2];
  out.transform[3] = -b.transform[3];
  return out;
}

raw::ObjectCentroid Mirror::centroid(const raw::ObjectCentroid& c) const {
  raw::ObjectCentroid out = c;
  if (!c.occluded()) out.centroid = c.centroid - 2 * normal_.dot(c.centroid - point_) * normal_;
  return out;
}

Recording mirrored(const Recording& rec) {
  Recording out;
  out.id = rec.id;
  out.transform = rec.transform;
  if (rec.skeleton.frames.empty()) {
    out.objects.resize(rec.objects.size());
    out.centroids.resize(rec.centroids.size());
    return out;
  }
  const Mirror mirror(rec.skeleton.frames.front(), rec.transform);
  for (const auto& s : rec.skeleton.frames) out.skeleton.frames.push_back(mirror.skeleton(s));
  for (const auto& track : rec.objects) {
    raw::ObjectTrack t = track;
    for (auto& f : t.frames) f = mirror.box(f);
    out.objects.push_back(std::move(t));
  }
  for (const auto& track : rec.centroids) {
    raw::CentroidTrack t;
    t.reserve(track.size());
    for (const auto& c : track) t.push_back(mirror.centroid(c));
    out.centroids.push_back(std::move(t));
  }
  return out;
}

void LeadingHand::add(const raw::SkeletonFrame& s) {
  const auto& torso = s.joints[raw::kTorso];
  if (torso.position_confidence <= 0) return;  // untracked: nothing to measure against
  const int hands[2] = {raw::kLeftHand, raw::kRightHand};
  double* largest[2] = {&left_, &right_};
  for (int h = 0; h < 2; ++h) {
    const auto& hand = s.joints[hands[h]];
    if (hand.position_confidence <= 0) continue;  // dropped: its frozen position says nothing
    const V rel = hand.position - torso.position;
    if (!started_[h]) {
      started_[h] = true;
      first_[h] = rel;
    }
    *largest[h] = std::max(*largest[h], (rel - first_[h]).norm());
  }
}

std::vector<bool> left_hand_leads(const Recording& rec) {
  std::vector<bool> out;
  out.reserve(rec.skeleton.frames.size());
  LeadingHand lead;
  for (const auto& s : rec.skeleton.frames) {
    lead.add(s);
    out.push_back(lead.left());
  }
  return out;
}

}  // namespace afford::features
