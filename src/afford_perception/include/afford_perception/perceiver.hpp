// Perception of one video, frame by frame: tabletop segmentation (tabletop.hpp, the person
// removed along the skeleton) for the initial objects, detections every `detection_interval`
// frames near the hands (the trained detectors of detector.hpp when a DetectorModel is given,
// else the tabletop clusters there scored by their colour likeness to the objects), one
// particle-filter tracker per object, and the paper's detection-track graph joining them
// (Section "Object Detection and Tracking"). Online: push() returns the frames whose objects can no longer change, at most
// delay_frames() behind the newest frame; finish() returns the rest at the end of the video.
// The offline method (whole video, as the paper) is push() of every frame, then finish().
#pragma once

#include <memory>
#include <vector>

#include <Eigen/Core>

#include "afford_perception/detection.hpp"
#include "afford_perception/detector.hpp"
#include "afford_perception/object_tracker.hpp"
#include "afford_perception/track_graph.hpp"
#include "afford_raw/rgbd.hpp"
#include "afford_raw/skeleton.hpp"

namespace afford::perception {

struct PerceiverOptions {
  int detection_interval = 10;   // frames between detection frames
  int max_delay_frames = 30;     // the online bound: a frame is final this many frames later
  bool use_detection = true;     // ablation switches: tabletop-only, tracking-only, combined
  bool use_tracking = true;
  bool keep_indices = false;     // keep each object's cloud indices in the output
  // A tracked object whose 3-D box is within hand_grip_mm of a hand (the skeleton's, last frame)
  // may be held: its tracker is told the hand's step (TrackerOptions::hand_motion_share of the
  // particles take it). Without it, an object lifted at 1 m/s (taking_medicine's box to the
  // mouth: 35 mm a frame) outran the particles' 10 mm noise and the track stayed behind.
  bool use_hand_motion = true;
  double hand_grip_mm = 100;
  // The tabletop segmentation (detection.tabletop: initial objects and detection candidates, every
  // frame in tabletop-only), the volume around the hands (detection.hand_radius_mm: candidates
  // whose 3-D box comes this close to a hand) and the trained detectors' thresholds.
  DetectorOptions detection = [] {
    DetectorOptions d;
    d.hand_radius_mm = 400;
    return d;
  }();
  TrackerOptions tracker;        // TrackerOptions::fast() for the faster tracker
  GraphOptions graph;
};

class Perceiver {
 public:
  // `detector` may be null: detections are then the tabletop clusters near the hands, scored by
  // their colour likeness to the objects' first appearance. The frames must be 640x480.
  Perceiver(PerceiverOptions options, std::shared_ptr<const DetectorModel> detector,
            const Eigen::Matrix4d& camera_to_world);
  ~Perceiver();
  Perceiver(Perceiver&&) noexcept;
  Perceiver& operator=(Perceiver&&) noexcept;

  // `skeleton` may be null (no skeleton for this frame). Frames must come in increasing order;
  // std::invalid_argument otherwise.
  std::vector<FrameObjects> push(const raw::RgbdFrame& frame, const raw::SkeletonFrame* skeleton);
  // The same, keeping the frame (the perceiver buffers frames since its last detection frame)
  // without a copy: for a caller that has no more use for it.
  std::vector<FrameObjects> push(raw::RgbdFrame&& frame, const raw::SkeletonFrame* skeleton);
  std::vector<FrameObjects> finish();
  int delay_frames() const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace afford::perception
