// The paper's object detectors (Section "Object Detection and Tracking"): on one RGB-D frame,
//  1. candidates: the tabletop clusters (tabletop.hpp) whose 3-D box comes within `hand_radius_mm`
//     of a tracked hand of the skeleton ("a volume around the hands"); without a skeleton, or with
//     neither hand tracked, every cluster on the table (the whole table volume);
//  2. x, y: a window search on the RGB image around each candidate's image box (3 scales x 3 x 3
//     shifts), each window scored by one-vs-all linear SVMs on HoG (64x64 grey crop, Dalal-Triggs
//     cells) + a colour histogram; windows whose best class scores at least `svm_threshold` go on;
//  3. depth: a pyramidal search over the window's points: the depth range, its halves, then its
//     quarters (each slab and the two-quarter slabs between), each slab's VFH (PCL) scored by a kNN
//     classifier (score = d0 / (d0 + mean distance to the k nearest of the class), the paper's
//     "inverse of the distance"); the best-scoring slab is kept;
//  4. the final score of a class is SVM probability + kNN score (the paper adds the two); the
//     detection takes the best class;
//  5. the box shrinks to the densest region holding 90 % of the slab's points: the 90 % of points
//     nearest the points' coordinate-wise median (L-infinity, each axis scaled by its spread); the
//     image and world boxes are those points' bounds.
// Detections come sorted by score, best first.
//
// Training (DetectorTrainer) takes labelled object boxes on RGB-D frames (the simulator's true
// boxes, or annotation boxes) and fits the SVMs (Pegasos, per class, classes weighted equal) on
// the boxes, jittered copies, and background windows, and stores every positive's VFH for the kNN.
//
// The model file is text: "afford_detector <version>", then the sizes, the classes, the feature
// standardisation, the SVM weights and the kNN samples, and "end". load() throws raw::ParseError
// naming the file and line for a wrong header, version, size or number.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "afford_perception/detection.hpp"
#include "afford_perception/tabletop.hpp"
#include "afford_raw/rgbd.hpp"
#include "afford_raw/skeleton.hpp"

namespace afford::perception {

struct DetectorOptions {
  TabletopOptions tabletop;
  double hand_radius_mm = 350;  // candidate boxes within this of a hand
  double svm_threshold = 0.2;   // SVM probability a window needs before its VFH is examined
  double min_score = 0.5;       // SVM + kNN score a detection needs
  int min_points = 30;          // points a depth slab needs for its VFH
  double keep_fraction = 0.9;   // the shrunk box holds this share of the points
};

class DetectorModel {
 public:
  static constexpr int kVersion = 1;

  const std::vector<std::string>& classes() const { return classes_; }
  bool empty() const { return classes_.empty(); }

  void save(const std::filesystem::path& file) const;
  static DetectorModel load(const std::filesystem::path& file);

  // Per class: SVM probability of an appearance feature vector, kNN score of a VFH.
  std::vector<double> svm_scores(const std::vector<float>& appearance) const;
  std::vector<double> knn_scores(const std::vector<float>& vfh) const;

 private:
  friend class DetectorTrainer;
  std::vector<std::string> classes_;
  std::vector<float> mean_, inv_scale_;          // appearance standardisation
  std::vector<std::vector<float>> weights_;      // per class, appearance dims
  std::vector<float> bias_;
  int knn_k_ = 3;
  double knn_d0_ = 1;
  std::vector<int> vfh_class_;
  std::vector<std::vector<float>> vfh_;
};

struct DetectionResult {
  std::vector<Detection> detections;
  TabletopResult tabletop;
  bool whole_table = false;  // no tracked hand: candidates from the whole table volume
  std::string problem;       // why there are no detections when the frame could not be searched
};

// `skeleton` may be null (missing): the whole table volume is searched. The frame must be 640x480
// (std::invalid_argument otherwise); empty depth and no table give no detections and a problem.
DetectionResult detect(const DetectorModel& model, const raw::RgbdFrame& frame, const Eigen::Matrix4d& camera_to_world,
                       const raw::SkeletonFrame* skeleton, const DetectorOptions& options = {});
// The same with a tabletop segmentation already made for this frame.
DetectionResult detect(const DetectorModel& model, const raw::RgbdFrame& frame, const Eigen::Matrix4d& camera_to_world,
                       const raw::SkeletonFrame* skeleton, const TabletopResult& table, const DetectorOptions& options = {});

struct LabelledBox {
  std::string object_type;
  ImageBox box;
};

struct TrainerOptions {
  int jitter_copies = 2;         // shifted/scaled copies of each positive box (+-6 %)
  int background_windows = 4;    // per frame
  int epochs = 25;
  double lambda = 1e-4;          // Pegasos regularisation
  int knn_k = 3;
  std::uint64_t seed = 1;
};

class DetectorTrainer {
 public:
  explicit DetectorTrainer(TrainerOptions options = {}, DetectorOptions detector = {});
  // Adds the boxes of one frame (boxes with fewer than detector.min_points points are skipped).
  void add_frame(const raw::RgbdFrame& frame, const Eigen::Matrix4d& camera_to_world,
                 const raw::SkeletonFrame* skeleton, const std::vector<LabelledBox>& objects);
  int positives() const { return static_cast<int>(labels_.size()) - negatives_; }
  int negatives() const { return negatives_; }
  // std::invalid_argument when no positive was added.
  DetectorModel train(const std::function<void(const std::string& cls)>& progress = {}) const;

 private:
  TrainerOptions options_;
  DetectorOptions detector_;
  std::vector<std::string> classes_;
  std::vector<std::vector<float>> appearance_;
  std::vector<int> labels_;  // class index, -1 background
  int negatives_ = 0;
  std::vector<int> vfh_class_;
  std::vector<std::vector<float>> vfh_;
  std::uint64_t rng_state_;
};

// Precision and recall per class at IoU >= `iou` on labelled frames (a detection is right when
// its class is the box's and it overlaps it by `iou`; each box matched at most once).
struct ClassCounts { int true_positives = 0, false_positives = 0, missed = 0; };
struct DetectionScores {
  std::vector<std::string> classes;
  std::vector<ClassCounts> counts;
  int frames = 0;
  double seconds = 0;  // detection CPU time over all frames (tabletop included; one thread)
};
void score_detections(const std::vector<Detection>& detections, const std::vector<LabelledBox>& truth, double iou,
                      DetectionScores& scores);

}  // namespace afford::perception
