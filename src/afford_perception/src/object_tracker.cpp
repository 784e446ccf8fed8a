// The particle-filter tracker: the second PCL translation unit (pcl_tracking, pcl_search,
// pcl_octree). Clouds are built here from the depth image directly: voxel averaging and
// normals from the pixel grid's neighbours are a few lines on an organised image and spare the
// pcl_filters / pcl_features templates.
#include "afford_perception/object_tracker.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <unordered_map>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/search/octree.h>
#include <pcl/tracking/approx_nearest_pair_point_cloud_coherence.h>
#include <pcl/tracking/distance_coherence.h>
#include <pcl/tracking/hsv_color_coherence.h>
#include <pcl/tracking/kld_adaptive_particle_filter_omp.h>
#include <pcl/tracking/normal_coherence.h>
#include <pcl/console/print.h>

#include "afford_perception/object_cloud.hpp"
#include "afford_raw/camera.hpp"
#include "afford_raw/object_centroids.hpp"

namespace afford::perception {

namespace {

using Point = pcl::PointXYZRGBNormal;
using Cloud = pcl::PointCloud<Point>;
using Particle = pcl::tracking::ParticleXYZRPY;
using PclFilter = pcl::tracking::KLDAdaptiveParticleFilterOMPTracker<Point, Particle>;

// PCL's KLD tracker with its random draws taken from a generator of its own. PCL draws the
// initial particles and the resampling noise from function-static generators seeded by
// std::random_device (sampleNormal, sampleWithReplacement) and the motion step from rand(), so
// two runs of the same video gave figures a few points apart. The two overrides below take the
// steps of PCL 1.13's initParticles and KLD resample() (alias-table draws, Gaussian noise per
// axis, the KLD bound on the particle count), drawing every number from `rng_`.
class Filter : public PclFilter {
 public:
  Filter(int threads, std::uint64_t seed) : PclFilter(threads), rng_(seed) {}

  // This frame's resampling moves `share` of the particles by `step` (metres) besides their noise:
  // the step of the hand that holds the object. The rest stay put, so a hand that only passes by
  // does not drag the estimate off a standing object: the weights choose.
  void set_hint(const Eigen::Vector3f& step, double share) { hint_ = step; hint_share_ = share; }

 protected:
  bool initCompute() override {
    if (!particles_ || particles_->points.empty()) {  // PCL's initParticles(true), seeded
      particles_.reset(new PointCloudState());
      representative_state_ = Particle::toState(trans_);
      representative_state_.weight = 1.0f / static_cast<float>(particle_num_);
      for (int i = 0; i < particle_num_; ++i) {
        Particle p;
        p.zero();
        add_noise(p, initial_noise_mean_, initial_noise_covariance_);
        p = p + representative_state_;
        p.weight = 1.0f / static_cast<float>(particle_num_);
        particles_->points.push_back(p);
      }
    }
    return PclFilter::initCompute();
  }

  void resample() override {
    unsigned int k = 0, n = 0;
    PointCloudStatePtr s(new PointCloudState);
    std::vector<std::vector<int>> bins;
    std::vector<int> a(particles_->size());
    std::vector<double> q(particles_->size());
    genAliasTable(a, q, particles_);
    const std::vector<double> zero_mean(Particle::stateDimension(), 0.0);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    do {
      // Walker's alias method (PCL's sampleWithReplacement).
      double u = unit(rng_) * static_cast<double>(particles_->size());
      const int j = static_cast<int>(u);
      u -= j;
      Particle x = (*particles_)[static_cast<std::size_t>(u < q[static_cast<std::size_t>(j)] ? j : a[static_cast<std::size_t>(j)])];
      add_noise(x, zero_mean, step_noise_covariance_);
      if (unit(rng_) < motion_ratio_) x = x + motion_;
      if (hint_share_ > 0 && unit(rng_) < hint_share_) {
        x.x += hint_.x(); x.y += hint_.y(); x.z += hint_.z();
      }
      s->points.push_back(x);
      std::vector<int> bin(Particle::stateDimension());
      for (int i = 0; i < Particle::stateDimension(); ++i) bin[static_cast<std::size_t>(i)] = static_cast<int>(x[i] / bin_size_[i]);
      if (insertIntoBins(std::move(bin), bins)) ++k;
      ++n;
    } while (n < maximum_particle_number_ && (k < 2 || n < calcKLBound(static_cast<int>(k))));
    particles_ = s;
    particle_num_ = static_cast<int>(particles_->size());
    hint_share_ = 0;
  }

 private:
  // ParticleXYZRPY::sample: a Gaussian of variance cov[i] around mean[i] on each of the six axes.
  void add_noise(Particle& p, const std::vector<double>& mean, const std::vector<double>& cov) {
    float* axes[6] = {&p.x, &p.y, &p.z, &p.roll, &p.pitch, &p.yaw};
    for (std::size_t i = 0; i < 6; ++i)
      *axes[i] += static_cast<float>(std::normal_distribution<double>(mean[i], std::sqrt(cov[i]))(rng_));
  }

  std::mt19937_64 rng_;
  Eigen::Vector3f hint_ = Eigen::Vector3f::Zero();
  double hint_share_ = 0;
};

constexpr double kObjectMarginMm = 15;  // frame points this close to the estimated object count as its own

// World point (mm) of every pixel with depth, computed once per frame and pixel on demand.
struct FramePoints {
  const raw::RgbdFrame& f;
  const Eigen::Matrix4d& t;
  bool valid(int u, int v) const { return f.depth_at(u, v) > 0; }
  Eigen::Vector3d world(int u, int v) const { return raw::to_world(t, raw::back_project(u, v, f.depth_at(u, v))); }
};

bool above_table(const TablePlane& table, const Eigen::Vector3d& w, double margin) {
  return !table.found || table.world_plane.head<3>().dot(w) + table.world_plane[3] >= margin;
}

// The normal at a pixel from its right and lower neighbours `s` pixels away, facing the camera.
Eigen::Vector3d grid_normal(const FramePoints& p, int u, int v, int s, const Eigen::Vector3d& w,
                            const Eigen::Vector3d& camera_world) {
  const int u2 = u + s < p.f.width ? u + s : u - s, v2 = v + s < p.f.height ? v + s : v - s;
  if (u2 < 0 || v2 < 0 || !p.valid(u2, v) || !p.valid(u, v2)) return Eigen::Vector3d::Zero();
  const Eigen::Vector3d a = p.world(u2, v) - w, b = p.world(u, v2) - w;
  if (a.norm() > 30.0 * s || b.norm() > 30.0 * s) return Eigen::Vector3d::Zero();  // a depth edge
  Eigen::Vector3d n = a.cross(b);
  if (n.norm() < 1e-9) return Eigen::Vector3d::Zero();
  n.normalize();
  if (n.dot(camera_world - w) < 0) n = -n;
  return n;
}

// Averages points into voxels of `voxel_mm`; keeps points without a normal out.
struct VoxelAverage {
  double voxel;
  struct Acc { Eigen::Vector3d p = Eigen::Vector3d::Zero(), n = Eigen::Vector3d::Zero(), c = Eigen::Vector3d::Zero(); int k = 0; };
  std::unordered_map<long long, Acc> cells;
  void add(const Eigen::Vector3d& w, const Eigen::Vector3d& n, const std::uint8_t* rgb) {
    const auto key = [&](double x) { return static_cast<long long>(std::floor(x / voxel)) & 0x1fffff; };
    Acc& a = cells[(key(w.x()) << 42) | (key(w.y()) << 21) | key(w.z())];
    a.p += w;
    a.n += n;
    a.c += Eigen::Vector3d(rgb[0], rgb[1], rgb[2]);
    ++a.k;
  }
  // Metres, shifted by -origin_mm.
  Cloud::Ptr cloud(const Eigen::Vector3d& origin_mm) const {
    Cloud::Ptr out(new Cloud);
    out->reserve(cells.size());
    for (const auto& [_, a] : cells) {
      if (a.n.norm() < 1e-6) continue;
      Point q;
      const Eigen::Vector3d p = (a.p / a.k - origin_mm) / 1000.0, n = a.n.normalized(), c = a.c / a.k;
      q.x = static_cast<float>(p.x()); q.y = static_cast<float>(p.y()); q.z = static_cast<float>(p.z());
      q.normal_x = static_cast<float>(n.x()); q.normal_y = static_cast<float>(n.y()); q.normal_z = static_cast<float>(n.z());
      q.r = static_cast<std::uint8_t>(c.x()); q.g = static_cast<std::uint8_t>(c.y()); q.b = static_cast<std::uint8_t>(c.z());
      q.a = 255;
      out->push_back(q);
    }
    return out;
  }
};

ImageBox clip(ImageBox b, const raw::RgbdFrame& f) {
  b.x1 = std::clamp(b.x1, 0.0, f.width - 1.0); b.x2 = std::clamp(b.x2, 0.0, f.width - 1.0);
  b.y1 = std::clamp(b.y1, 0.0, f.height - 1.0); b.y2 = std::clamp(b.y2, 0.0, f.height - 1.0);
  return b;
}

}  // namespace

TrackerOptions TrackerOptions::fast() {
  TrackerOptions o;
  o.particles = 20;
  o.max_particles = 20;
  o.voxel_mm = 30;
  o.stride = 4;
  return o;
}

struct ObjectTracker::Impl {
  TrackerOptions o;
  Eigen::Matrix4d t;
  Eigen::Vector3d camera_world;
  std::shared_ptr<Filter> filter;
  Cloud::Ptr reference;            // object frame, metres
  Eigen::Vector3d half_extent_mm;  // of the reference, around its centre
  ImageBox last_box;
  Detection last;

  Impl(TrackerOptions options, const Eigen::Matrix4d& camera_to_world)
      : o(options), t(camera_to_world), camera_world(camera_to_world.block<3, 1>(0, 3)) {}

  // The filter's draws depend on the options' seed and on where the track starts (frame and box),
  // not on how many trackers ran before: the same video and seed give the same tracks.
  void make_filter(const Eigen::Vector3d& centre_mm, const Detection& start) {
    std::seed_seq seq{static_cast<std::uint32_t>(o.seed), static_cast<std::uint32_t>(o.seed >> 32),
                      static_cast<std::uint32_t>(start.frame), static_cast<std::uint32_t>(start.image_box.x1),
                      static_cast<std::uint32_t>(start.image_box.y1), static_cast<std::uint32_t>(start.image_box.x2),
                      static_cast<std::uint32_t>(start.image_box.y2)};
    std::uint32_t w[2];
    seq.generate(w, w + 2);
    filter = std::make_shared<Filter>(1, (std::uint64_t{w[0]} << 32) | w[1]);  // one thread: the benchmark's one core
    filter->setMaximumParticleNum(std::max(o.max_particles, o.particles));
    filter->setDelta(0.99);
    filter->setEpsilon(0.2);
    Particle bin;
    bin.x = bin.y = bin.z = 0.1f; bin.roll = bin.pitch = bin.yaw = 0.1f;
    filter->setBinSize(bin);
    const double s = o.step_noise_mm / 1000.0, r = o.step_noise_rad;
    filter->setStepNoiseCovariance({s * s, s * s, s * s, r * r, r * r, r * r});
    filter->setInitialNoiseCovariance(std::vector<double>(6, 1e-5));
    filter->setInitialNoiseMean(std::vector<double>(6, 0.0));
    filter->setIterationNum(1);
    filter->setParticleNum(o.particles);
    filter->setResampleLikelihoodThr(0.0);
    // Normals enter through NormalCoherence below. PCL's own normal mode (setUseNormal(true)) is
    // off: in PCL 1.13 the KLD tracker's weight() never sets `changed_` on that branch, so the
    // particles are never updated and the estimate stays at its start.
    filter->setUseNormal(false);
    auto coherence = std::make_shared<pcl::tracking::ApproxNearestPairPointCloudCoherence<Point>>();
    coherence->addPointCoherence(std::make_shared<pcl::tracking::DistanceCoherence<Point>>());
    auto colour = std::make_shared<pcl::tracking::HSVColorCoherence<Point>>();
    colour->setWeight(1.0);
    coherence->addPointCoherence(colour);
    if (o.use_normals) coherence->addPointCoherence(std::make_shared<pcl::tracking::NormalCoherence<Point>>());
    auto search = std::make_shared<pcl::search::Octree<Point>>(o.voxel_mm / 1000.0);
    coherence->setSearchMethod(search);
    coherence->setMaximumDistance(1.5 * o.voxel_mm / 1000.0);
    filter->setCloudCoherence(coherence);
    filter->setReferenceCloud(reference);
    Eigen::Affine3f pose = Eigen::Affine3f::Identity();
    pose.translation() = (centre_mm / 1000.0).cast<float>();
    filter->setTrans(pose);
  }

  // The frame's points in the window around the last box, on the stride grid, voxel-averaged.
  Cloud::Ptr window_cloud(const raw::RgbdFrame& f, const TablePlane& table, const ImageBox& w) const {
    FramePoints p{f, t};
    VoxelAverage va{o.voxel_mm, {}};
    for (int v = static_cast<int>(w.y1); v <= static_cast<int>(w.y2); v += o.stride)
      for (int u = static_cast<int>(w.x1); u <= static_cast<int>(w.x2); u += o.stride) {
        if (!p.valid(u, v)) continue;
        const Eigen::Vector3d x = p.world(u, v);
        if (!above_table(table, x, kObjectMarginMm)) continue;
        const Eigen::Vector3d n = grid_normal(p, u, v, o.stride, x, camera_world);
        va.add(x, n, &f.rgb[3 * (static_cast<std::size_t>(v) * f.width + u)]);
      }
    return va.cloud(Eigen::Vector3d::Zero());
  }
};

ObjectTracker::ObjectTracker(TrackerOptions options, const Eigen::Matrix4d& camera_to_world)
    : impl_(std::make_unique<Impl>(options, camera_to_world)) {
  // A particle set that has lost its object makes PCL print an error every frame ("target_input_
  // is empty"); the loss is reported as LostReason instead.
  pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS);
}
ObjectTracker::~ObjectTracker() = default;
ObjectTracker::ObjectTracker(ObjectTracker&&) noexcept = default;
ObjectTracker& ObjectTracker::operator=(ObjectTracker&&) noexcept = default;

bool ObjectTracker::initialised() const { return impl_->filter != nullptr; }

bool ObjectTracker::reset(const raw::RgbdFrame& f, const Detection& d) {
  Impl& m = *impl_;
  FramePoints p{f, m.t};
  m.filter.reset();
  VoxelAverage va{m.o.voxel_mm, {}};
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = -lo, sum = Eigen::Vector3d::Zero();
  int count = 0;
  for (int i : d.indices) {
    if (i < 0 || i >= f.width * f.height) continue;
    const int u = i % f.width, v = i / f.width;
    if (!p.valid(u, v)) continue;
    const Eigen::Vector3d x = p.world(u, v);
    lo = lo.cwiseMin(x); hi = hi.cwiseMax(x); sum += x; ++count;
    va.add(x, grid_normal(p, u, v, 1, x, m.camera_world), &f.rgb[3 * static_cast<std::size_t>(i)]);
  }
  if (count < raw::kMinObjectPoints) return false;
  const Eigen::Vector3d centre = (lo + hi) / 2;
  m.reference = va.cloud(centre);
  if (m.reference->size() < 3) return false;
  m.half_extent_mm = (hi - lo) / 2;
  m.last_box = d.image_box;
  m.last = d;
  m.make_filter(centre, d);
  return true;
}

ObjectTracker::Result ObjectTracker::track(const raw::RgbdFrame& f, const TablePlane& table, const Eigen::Vector3d& hand_step_mm) {
  Impl& m = *impl_;
  Result r;
  r.detection = m.last;
  r.detection.frame = f.frame;
  r.detection.num_points = 0;
  r.detection.indices.clear();
  if (!m.filter) { r.lost = LostReason::Occluded; return r; }
  // With a hand step, the window also moves with the hand (by the step's shift in the image at
  // the object), so that an object lifted fast stays inside it.
  double du = 0, dv = 0;
  if (hand_step_mm.squaredNorm() > 0 && m.o.hand_motion_share > 0) {
    m.filter->set_hint((hand_step_mm / 1000.0).cast<float>(), m.o.hand_motion_share);
    const Eigen::Matrix4d inv = m.t.inverse();
    const Eigen::Vector3d a = (inv * m.last.centroid.homogeneous()).head<3>();
    const Eigen::Vector3d b = (inv * (m.last.centroid + hand_step_mm).homogeneous()).head<3>();
    if (a.y() > 0 && b.y() > 0) {
      const Eigen::Vector3d pa = raw::project(a), pb = raw::project(b);
      du = pb.x() - pa.x();
      dv = pb.y() - pa.y();
    }
  }
  const double grow = m.o.window_px;
  const ImageBox window = clip({m.last_box.x1 - grow + std::min(0.0, du), m.last_box.y1 - grow + std::min(0.0, dv),
                                m.last_box.x2 + grow + std::max(0.0, du), m.last_box.y2 + grow + std::max(0.0, dv)}, f);
  Cloud::Ptr cloud = m.window_cloud(f, table, window);
  if (cloud->size() < 3) {
    bool any_depth = false;
    for (std::uint16_t d : f.depth) if (d) { any_depth = true; break; }
    r.lost = any_depth ? LostReason::Occluded : LostReason::NoDepth;
    return r;
  }
  m.filter->setInputCloud(cloud);
  m.filter->compute();
  const Eigen::Affine3f pose = m.filter->toEigenMatrix(m.filter->getResult());
  const Eigen::Vector3d centre = pose.translation().cast<double>() * 1000.0;
  // The object's points: frame pixels near the estimated pose, inside its rotated extent.
  const Eigen::Matrix3d rot = pose.rotation().cast<double>();
  const Eigen::Vector3d half = m.half_extent_mm + Eigen::Vector3d::Constant(kObjectMarginMm);
  FramePoints p{f, m.t};
  Detection& d = r.detection;
  d.image_box = {1e9, 1e9, -1, -1};
  Eigen::Vector3d sum = Eigen::Vector3d::Zero(), lo = Eigen::Vector3d::Constant(1e300), hi = -lo;
  int count = 0;
  // Every pixel, or every other one for the coarser grids (the indices are then a sample).
  const int step = std::max(1, m.o.stride / 2);
  for (int v = static_cast<int>(window.y1); v <= static_cast<int>(window.y2); v += step)
    for (int u = static_cast<int>(window.x1); u <= static_cast<int>(window.x2); u += step) {
      if (!p.valid(u, v)) continue;
      const Eigen::Vector3d x = p.world(u, v);
      const Eigen::Vector3d local = rot.transpose() * (x - centre);
      if ((local.cwiseAbs() - half).maxCoeff() > 0 || !above_table(table, x, kObjectMarginMm)) continue;
      d.image_box = {std::min(d.image_box.x1, double(u)), std::min(d.image_box.y1, double(v)),
                     std::max(d.image_box.x2, double(u)), std::max(d.image_box.y2, double(v))};
      sum += x; lo = lo.cwiseMin(x); hi = hi.cwiseMax(x); ++count;
      d.indices.push_back(raw::pixel_index(u, v));
    }
  if (count < raw::kMinObjectPoints) {
    d.image_box = m.last_box;
    d.indices.clear();
    // Where the estimate projects outside the image, the object has left the view.
    const Eigen::Vector3d cam = (m.t.inverse() * centre.homogeneous()).head<3>();
    const Eigen::Vector3d px = cam.y() > 0 ? raw::project(cam) : Eigen::Vector3d(-1, -1, 0);
    const bool outside = px.x() < 0 || px.y() < 0 || px.x() >= f.width || px.y() >= f.height;
    r.lost = outside ? LostReason::LeftView : LostReason::Occluded;
    return r;
  }
  d.num_points = count;
  d.centroid = sum / count;
  d.world_box = {lo, hi};
  m.last_box = d.image_box;
  m.last = d;
  m.last.indices.clear();
  return r;
}

}  // namespace afford::perception
