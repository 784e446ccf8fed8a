#include "afford_features/raw_features.hpp"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <stdexcept>

#include "afford_features/handedness.hpp"
#include "afford_raw/camera.hpp"

namespace afford::features {

namespace {
using V = Eigen::Vector3d;
constexpr int kJoints[8] = {raw::kNeck, raw::kTorso, raw::kLeftShoulder, raw::kLeftElbow,
                            raw::kRightShoulder, raw::kRightElbow, raw::kLeftHand, raw::kRightHand};

double sq(const V& a, const V& b) { return (a - b).squaredNorm(); }

void put(std::vector<double>& out, const V& v) { out.insert(out.end(), {v.x(), v.y(), v.z()}); }

// R_X^T (p - p_X) / 1000 from the raw skeleton (OpenNI, metres).
V relative(const raw::SkeletonFrame& s, int joint, int to) {
  return s.joints[to].orientation.transpose() * (s.joints[joint].position - s.joints[to].position) / 1000.0;
}

double head_lean(const raw::SkeletonFrame& s) {
  const V head = s.joints[raw::kHead].position;
  const V hip = (s.joints[raw::kLeftHip].position + s.joints[raw::kRightHip].position) / 2;
  const V v = head - hip;
  const double vy = v.y();
  if (v.norm() == 0 || vy == 0) return 0;  // undefined angle: the code would print nan
  double a = std::acos(std::clamp(vy * vy / (v.norm() * std::abs(vy)), -1.0, 1.0)) * 180.0 / 3.14159265;
  if (head.x() * head.x() + head.z() * head.z() > hip.x() * hip.x() + hip.z() * hip.z()) a = -a;
  return a;
}

// The 40 body-pose quaternions of the 10 non-torso oriented joints relative to the torso.
void pose_quaternions(const raw::SkeletonFrame& s, std::vector<double>& out) {
  const Eigen::Matrix3d rt = s.joints[raw::kTorso].orientation.transpose();
  for (int j = 0; j < raw::kNumOrientedJoints; ++j) {
    if (j == raw::kTorso) continue;
    const Eigen::Matrix3d m = rt * s.joints[j].orientation;
    const double q1 = 0.5 * std::sqrt(1 + m(0, 0) - m(1, 1) - m(2, 2));
    double q[4] = {q1, (m(0, 1) + m(1, 0)) / (4 * q1), (m(0, 2) + m(2, 0)) / (4 * q1), (m(2, 1) - m(1, 2)) / (4 * q1)};
    bool finite = true;
    for (double x : q) finite = finite && std::isfinite(x);
    for (double x : q) out.push_back(finite ? x : 0.0);
  }
}

// The edge statistics: g at f0, m_b, fn-1, then min/n and max/n per component.
template <class G>
void edge_stats(const std::vector<FrameData>& f, int dims, G g, bool flt_min_bug, std::vector<double>& out) {
  const int n = static_cast<int>(f.size()), mb = (n - 1) / 2;
  std::vector<double> v(dims), lo(dims, INFINITY), hi(dims, flt_min_bug ? FLT_MIN : -INFINITY);
  for (int t : {0, mb, n - 1}) {
    g(f[t], v.data());
    out.insert(out.end(), v.begin(), v.end());
  }
  for (int t = 0; t < n; ++t) {
    g(f[t], v.data());
    for (int d = 0; d < dims; ++d) { lo[d] = std::min(lo[d], v[d]); hi[d] = std::max(hi[d], v[d]); }
  }
  for (int d = 0; d < dims; ++d) out.push_back(lo[d] / n);
  for (int d = 0; d < dims; ++d) out.push_back(hi[d] / n);
}

void round_all(std::vector<double>& v, bool on) {
  if (on) for (double& x : v) x = round_to_6_digits(x);
}
}  // namespace

double round_to_6_digits(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return std::strtod(buf, nullptr);
}

FrameData frame_data(const Recording& rec, int frame) {
  FrameData d;
  d.frame = frame;
  const int si = rec.skeleton.index_of(frame);
  if (si < 0) throw std::invalid_argument("video " + rec.id + ": no skeleton line for sampled frame " + std::to_string(frame));
  d.skeleton = &rec.skeleton.frames[si];
  const auto& j = d.skeleton->joints;
  const Eigen::Matrix3d head_t = j[raw::kHead].orientation.transpose();
  for (int k = 0; k < 8; ++k) {
    d.world_joints[k] = raw::joint_to_world(rec.transform, j[kJoints[k]].position);
    d.local_joints[k] = head_t * (j[kJoints[k]].position - j[raw::kHead].position);
  }
  for (std::size_t o = 0; o < rec.objects.size(); ++o) {
    const int bi = rec.objects[o].index_of(frame);
    if (bi < 0) throw std::invalid_argument("video " + rec.id + ": object " + std::to_string(o + 1) + " has no line for frame " + std::to_string(frame));
    d.boxes.push_back(&rec.objects[o].frames[bi]);
    V c = V::Zero();  // no or too few points -> (0,0,0): afford_raw/object_centroids.hpp
    const auto& track = rec.centroids[o];
    const auto it = std::lower_bound(track.begin(), track.end(), frame,
                                     [](const raw::ObjectCentroid& a, int f) { return a.frame < f; });
    if (it != track.end() && it->frame == frame && !it->occluded()) c = it->centroid;
    d.centroids.push_back(c);
  }
  return d;
}

SegmentRaw segment_features(const std::vector<FrameData>& f, const FeatureOptions& opt, const BodyScale& body) {
  if (f.empty()) throw std::invalid_argument("a segment needs at least one sampled frame");
  const int n = static_cast<int>(f.size()), ma = n / 2;
  const std::size_t objects = f[0].centroids.size();
  SegmentRaw s;
  // Object nodes.
  for (std::size_t k = 0; k < objects; ++k) {
    std::vector<double> o;
    o.reserve(kObjectRaw);
    const auto* box = f[ma].boxes[k];
    o.insert(o.end(), box->box.begin(), box->box.end());
    o.insert(o.end(), box->transform.begin(), box->transform.end());
    put(o, f[ma].centroids[k]);
    const V first = f[0].centroids[k], last = f[n - 1].centroids[k];
    const double p = body.pace;  // objects move at the person's pace; their lengths stay mm
    put(o, p * (first - last) / n);
    o.push_back(p * p * sq(first, last) / n);
    double path = 0;
    for (int t = 1; t < n; ++t) path += sq(f[t - 1].centroids[k], f[t].centroids[k]);
    o.push_back(p * p * path / n);
    round_all(o, opt.round_to_6_digits);
    s.object.push_back(std::move(o));
  }
  // Sub-activity node.
  const raw::SkeletonFrame& m = *f[ma].skeleton;
  auto& sk = s.skeleton;
  sk.reserve(kSkeletonRawWithPose);
  if (opt.body_pose_quaternions) pose_quaternions(m, sk);
  const double len = body.length, move = body.pace;  // the pace is a speed in mm: already the person's scale
  put(sk, len * relative(m, raw::kLeftHand, raw::kHead));
  put(sk, len * relative(m, raw::kLeftHand, raw::kTorso));
  put(sk, len * relative(m, raw::kRightHand, raw::kHead));
  put(sk, len * relative(m, raw::kRightHand, raw::kTorso));
  put(sk, len * relative(m, raw::kLeftFoot, raw::kTorso));
  put(sk, len * relative(m, raw::kRightFoot, raw::kTorso));
  sk.insert(sk.end(), 4, 0.0);  // hand-height percentiles: always 0 in the code (empty history)
  sk.push_back(head_lean(m));
  for (int k = 0; k < 8; ++k) {
    const V a = f[0].world_joints[k], b = f[n - 1].world_joints[k];
    put(sk, move * (a - b) / n);
    sk.push_back(move * move * sq(a, b) / n);
    double path = 0;
    for (int t = 1; t < n; ++t) path += sq(f[t - 1].world_joints[k], f[t].world_joints[k]);
    sk.push_back(move * move * path / n);
  }
  round_all(sk, opt.round_to_6_digits);
  // Object-object, both directions.
  s.object_object.assign(objects, std::vector<std::vector<double>>(objects));
  for (std::size_t i = 0; i < objects; ++i)
    for (std::size_t j = 0; j < objects; ++j) {
      if (i == j) continue;
      auto& e = s.object_object[i][j];
      edge_stats(f, 4, [&](const FrameData& fd, double* g) {
        const V d = fd.centroids[i] - fd.centroids[j];
        g[0] = d.x(); g[1] = d.y(); g[2] = d.z(); g[3] = d.squaredNorm();
      }, opt.flt_min_max_bug, e);
      round_all(e, opt.round_to_6_digits);
    }
  // Object-sub-activity.
  for (std::size_t k = 0; k < objects; ++k) {
    std::vector<double> e;
    edge_stats(f, 8, [&](const FrameData& fd, double* h) {
      for (int j = 0; j < 8; ++j) h[j] = sq(fd.world_joints[j], fd.centroids[k]);
    }, opt.flt_min_max_bug, e);
    round_all(e, opt.round_to_6_digits);
    s.object_skeleton.push_back(std::move(e));
  }
  return s;
}

TemporalRaw temporal_features(const std::vector<FrameData>& prev, const std::vector<FrameData>& cur,
                              const FeatureOptions& opt, const BodyScale& body) {
  const FrameData& a = prev[(prev.size() - 1) / 2];
  const FrameData& b = cur[(cur.size() - 1) / 2];
  const double gap = b.frame - a.frame;
  if (gap <= 0) throw std::invalid_argument("temporal features need increasing frames (" + std::to_string(a.frame) +
                                            " -> " + std::to_string(b.frame) + ")");
  TemporalRaw t;
  for (std::size_t k = 0; k < a.centroids.size(); ++k) {
    const double d = body.pace * body.pace * sq(b.centroids[k], a.centroids[k]);
    const double dz = body.pace * (b.centroids[k].z() - a.centroids[k].z());
    std::vector<double> o = {d, dz, d / gap, dz / gap};
    round_all(o, opt.round_to_6_digits);
    t.object.push_back(std::move(o));
  }
  const double move = body.pace;
  for (int j = 0; j < 8; ++j) {
    const double d = move * move * sq(b.local_joints[j], a.local_joints[j]);
    t.skeleton.push_back(d);
    t.skeleton.push_back(d / gap);
  }
  round_all(t.skeleton, opt.round_to_6_digits);
  return t;
}

VideoRaw video_features(const Recording& rec, const std::vector<std::vector<int>>& sampled, const FeatureOptions& opt) {
  VideoRaw v;
  std::optional<Recording> mirror;
  std::vector<bool> left_leads;
  if (opt.canonical_hand) {
    mirror = mirrored(rec);
    left_leads = left_hand_leads(rec);
  }
  std::vector<BodyScale> scales;
  if (opt.canonical_body) scales = body_scales(rec);
  auto data = [](const Recording& r, const std::vector<int>& frames) {
    std::vector<FrameData> d;
    d.reserve(frames.size());
    for (int f : frames) d.push_back(frame_data(r, f));
    return d;
  };
  const std::vector<int>* prev = nullptr;
  for (const auto& seg : sampled) {
    const bool mirror_it = opt.canonical_hand && left_hand_leads_at(rec, left_leads, seg);
    const Recording& r = mirror_it ? *mirror : rec;
    v.mirrored.push_back(mirror_it);
    const BodyScale body = body_scale_at(rec, scales, seg);
    const auto cur = data(r, seg);
    v.segments.push_back(segment_features(cur, opt, body));
    if (prev) v.temporal.push_back(temporal_features(data(r, *prev), cur, opt, body));
    prev = &seg;
  }
  return v;
}

bool left_hand_leads_at(const Recording& rec, const std::vector<bool>& leads, const std::vector<int>& sampled) {
  if (sampled.empty()) return false;
  const int i = rec.skeleton.index_of(sampled.back());
  return i >= 0 && static_cast<std::size_t>(i) < leads.size() && leads[i];
}

BodyScale body_scale_at(const Recording& rec, const std::vector<BodyScale>& scales, const std::vector<int>& sampled) {
  if (sampled.empty()) return {};
  const int i = rec.skeleton.index_of(sampled.back());
  return i >= 0 && static_cast<std::size_t>(i) < scales.size() ? scales[i] : BodyScale{};
}

}  // namespace afford::features
