// One object's 3-D tracker: PCL's particle filter (KLD-adaptive, pcl/tracking), scoring each
// particle by the colour (HSV) and normal coherence of the object's reference points with the
// frame's points, as the paper's Section "Object Detection and Tracking" (the tracker of the
// Willow Garage PCL tracking demo). PCL stays inside one translation unit behind this pimpl.
// The tracker works in world coordinates (metres inside, mm at this interface); the frame's
// points are taken only from a window around the object's last image box, on a pixel grid of
// `stride` and a voxel grid of `voxel_mm`, which is what sets the speed.
#pragma once

#include <cstdint>
#include <memory>

#include <Eigen/Core>

#include "afford_perception/detection.hpp"
#include "afford_raw/rgbd.hpp"

namespace afford::perception {

struct TablePlane;  // object_cloud.hpp

struct TrackerOptions {
  int particles = 100;           // initial particle count (the PCL demo uses 600 with KLD up to 2000)
  int max_particles = 300;       // KLD-adaptive upper bound
  double voxel_mm = 10;          // voxel grid of the reference and frame clouds
  int stride = 2;                // pixel step when reading the frame around the object (stride/2 for its points)
  double window_px = 40;         // search window: the last box grown by this many pixels
  double step_noise_mm = 10;     // per-frame translation noise of the particles
  double step_noise_rad = 0.02;  // per-frame rotation noise
  bool use_normals = true;       // normal coherence beside colour (the paper uses both)
  std::uint64_t seed = 1;        // the particles' random draws (with the track's start frame and box)
  double hand_motion_share = 0.5;  // of the particles moved by the hand's step when track() is given one

  // The faster option: 20 particles (no KLD growth), 30 mm voxels, every 4th pixel (and every
  // other pixel for the object's points).
  static TrackerOptions fast();
};

class ObjectTracker {
 public:
  ObjectTracker(TrackerOptions options, const Eigen::Matrix4d& camera_to_world);
  ~ObjectTracker();
  ObjectTracker(ObjectTracker&&) noexcept;
  ObjectTracker& operator=(ObjectTracker&&) noexcept;

  // (Re)starts from an object seen in `frame`: its points are `detection.indices` (cloud indices
  // v*640+u); false (and not initialised) when fewer than 11 of them have depth.
  bool reset(const raw::RgbdFrame& frame, const Detection& detection);
  bool initialised() const;

  // The object in the next frame (either direction in time): box, centroid and points of the
  // frame's points near the estimated pose, above the table when there is one. With too few
  // points near the estimate the result keeps the predicted box with 0 points and `lost` says why.
  // `hand_step_mm`: the step (world mm) since the last frame of a hand at the object, when there
  // is one: hand_motion_share of the particles take it (a held object moves with the hand; one
  // the hand passes by does not), and the search window follows it.
  struct Result {
    Detection detection;
    LostReason lost = LostReason::None;
  };
  Result track(const raw::RgbdFrame& frame, const TablePlane& table,
               const Eigen::Vector3d& hand_step_mm = Eigen::Vector3d::Zero());

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace afford::perception
