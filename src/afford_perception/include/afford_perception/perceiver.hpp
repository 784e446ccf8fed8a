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
  // Objects that are not their own tabletop cluster on the first frame (a stack is one cluster,
  // so are touching neighbours) or that appear later (combined only: it needs the detection
  // frames' tabletop segmentation). A cluster of a detection frame that no running track explains
  // (IoU < new_object_overlap with every object's track and hypothesis, and less than half of it
  // inside one) and that is seen again, where it was or new_object_step_mm from there and with
  // the same colour, on new_object_frames detection frames in a row starts a new object: a node
  // on that frame, tracked forward like the initial ones and back over the frames not yet
  // emitted (at most max_backtrack_frames, the frames kept for it; the online bound keeps them
  // few), and before that the box of the object its backward track ends on (the stack it came
  // from) when there is one. At most max_objects objects (0: no bound; perceive_video sets it to
  // the recording's object count when its labels give one).
  bool track_new_objects = true;
  int new_object_frames = 2;
  double new_object_overlap = 0.2;
  double new_object_step_mm = 150;
  int new_object_min_points = 300;  // pixels (the tabletop's own floor is about 160)
  int max_backtrack_frames = 60;
  int max_objects = 0;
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
