// Perception of one video, frame by frame: tabletop segmentation for the initial objects,
// detectors every `detection_interval` frames near the hands, one particle-filter tracker per
// object, and the paper's detection-track graph joining them (Section "Object Detection and
// Tracking"). Online: push() returns the frames whose objects can no longer change, at most
// delay_frames() behind the newest frame; finish() returns the rest at the end of the video.
// The offline method (whole video, as the paper) is push() of every frame, then finish().
#pragma once

#include <memory>
#include <vector>

#include <Eigen/Core>

#include "afford_perception/detection.hpp"
#include "afford_perception/object_tracker.hpp"
#include "afford_perception/track_graph.hpp"
#include "afford_raw/rgbd.hpp"
#include "afford_raw/skeleton.hpp"

namespace afford::perception {

class DetectorModel;  // afford_perception/detector.hpp

struct PerceiverOptions {
  int detection_interval = 10;   // frames between detection frames
  int max_delay_frames = 30;     // the online bound: a frame is final this many frames later
  bool use_detection = true;     // ablation switches: tabletop-only, tracking-only, combined
  bool use_tracking = true;
  bool keep_indices = false;     // keep each object's cloud indices in the output
  double hand_radius_mm = 400;   // detections only this close to a hand (the paper's volume around the hands)
  TrackerOptions tracker;        // TrackerOptions::fast() for the faster tracker
  GraphOptions graph;
};

class Perceiver {
 public:
  // `detector` may be null (tabletop segmentation and tracking only).
  Perceiver(PerceiverOptions options, std::shared_ptr<const DetectorModel> detector,
            const Eigen::Matrix4d& camera_to_world);
  ~Perceiver();
  Perceiver(Perceiver&&) noexcept;
  Perceiver& operator=(Perceiver&&) noexcept;

  // `skeleton` may be null (no skeleton for this frame). Frames must come in increasing order;
  // std::invalid_argument otherwise.
  std::vector<FrameObjects> push(const raw::RgbdFrame& frame, const raw::SkeletonFrame* skeleton);
  std::vector<FrameObjects> finish();
  int delay_frames() const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace afford::perception
