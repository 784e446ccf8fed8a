// What perception says about objects in one frame: boxes, detections and tracks. Shared by the
// tabletop segmentation and detectors (which make Detections), the tracker and the
// detection-track graph (which make TrackedObjects), and the perception component (which
// publishes them as afford_msgs/ObjectTrackArray and vision_msgs/Detection3DArray).
// Units: image boxes in pixels of the 640x480 colour image; 3-D boxes and centroids in world mm
// (the recording's global transform applied, as afford_raw/global_transform.hpp).
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

namespace afford::perception {

struct ImageBox {  // pixels, upper-left (x1, y1) to lower-right (x2, y2), inclusive, as <id>_obj<k>.txt
  double x1 = 0, y1 = 0, x2 = 0, y2 = 0;
  double area() const;
};

// Intersection over union of two image boxes (0 when either is empty): the overlap the paper's
// tracking table scores (>= 40 / 20 / 10 %).
double overlap(const ImageBox& a, const ImageBox& b);

struct WorldBox {  // axis-aligned in world mm
  Eigen::Vector3d min = Eigen::Vector3d::Zero(), max = Eigen::Vector3d::Zero();
};

// One object hypothesis in one frame, from tabletop segmentation or a detector.
struct Detection {
  int frame = 0;                 // 1-based, aligned with the skeleton's frame numbers
  std::string object_type;       // detector class ("bowl", "cup", ...); empty when unknown
  ImageBox image_box;
  WorldBox world_box;
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();  // mean of the object's world points
  int num_points = 0;
  double score = 0;              // detector score (HoG + colour SVM + VFH kNN); 1 for annotated boxes
  std::vector<int> indices;      // cloud indices v*640+u of the object's points (may be empty)
};

// Why a track has no box in a frame.
enum class LostReason { None, Occluded, LeftView, NoDepth, NoTable, NoSkeleton };

// One tracked object in one frame: what the features stage reads (as <id>_obj<k>.txt and the
// centroid file) and what the component publishes.
struct TrackedObject {
  int track_id = 0;              // 1-based, stable within a video (the k of <id>_obj<k>.txt)
  Detection detection;           // the box, centroid and points of this frame
  LostReason lost = LostReason::None;  // None: seen (detected or tracked) in this frame
  int frames_tracked = 0;        // frames since the track started, this one included
};

struct FrameObjects {
  int frame = 0;
  std::vector<TrackedObject> objects;
};

}  // namespace afford::perception
