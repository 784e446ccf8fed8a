// The CAD-120 recording simulator (`afford simulate`). A video is a person behind a table doing
// one high-level activity (activity_scripts.hpp) with the objects of that activity; the simulator
// moves a 15-joint body with two-bone arms and a bending torso through the script's steps
// (minimum-jerk hand paths, per-subject speed, handedness and height), carries the held objects,
// and writes what the sensors would have recorded:
//   <id>.txt                      skeleton in OpenNI mm, with jitter and dropped joints
//                                 (confidence 0, position frozen, as OpenNI does)
//   <id>_obj<k>.txt               object boxes projected through the camera model, box noise,
//                                 the frame-to-frame 2-D affine transform (a11,a12,tx,a21,a22,ty)
//   <id>_globalTransform.txt      camera -> world (table frame, z up)
//   objects/<id>_obj<k>_centroids.txt  perception's output (object_centroids.hpp): the centroid
//                                 of the visible surface with sensor noise; hand occlusion reduces
//                                 the points, a fully hidden object falls back to (0,0,0)
//   <id>_rgbd.txt or <id>/RGB_<f>.png + Depth_<f>.png   optional ray-cast RGB-D frames
//   activityLabel.txt, labeling.txt  ground truth, appended per video
// Nothing in the files encodes a label: labels only shape the motion. Deterministic for a seed.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "afford_raw/label_files.hpp"
#include "afford_raw/object_centroids.hpp"
#include "afford_raw/object_track.hpp"
#include "afford_raw/skeleton.hpp"
#include "afford_simulator/activity_scripts.hpp"

namespace afford::simulator {

struct SubjectStyle {
  int subject = 1;          // written as subject<N>
  double speed = 1.0;       // > 1 is faster (shorter steps)
  bool left_handed = false;
  double height_mm = 1750;
};

// The 4 styles of `afford simulate`: subjects 1, 3, 4, 5 as in CAD-120.
std::array<SubjectStyle, 4> default_styles();

enum class RgbdOutput { None, Text, Png };

struct NoiseOptions {
  double joint_jitter_mm = 6;        // per-frame Gaussian on every joint
  double dropout_per_frame = 0.004;  // chance a tracked limb joint starts a dropout
  double box_jitter_px = 1.5;
  double centroid_noise_mm = 4;
  double depth_noise = 1.4e-6;       // depth sigma = depth_noise * d^2 (mm), Kinect-like
  double full_occlusion_chance = 0.5;  // chance a hand-covered object loses all its points
};

struct VideoOptions {
  int activity = 0;        // 0-based, afford_dataset kActivityNames order (activity_by_name)
  int variant = 0;         // picks the object set / ordering (activity_scripts.hpp)
  SubjectStyle style;
  std::uint64_t seed = 1;
  std::string id;          // 10 digits; empty: derived from subject, activity, variant and seed
  NoiseOptions noise;
  RgbdOutput rgbd = RgbdOutput::None;
  int rgbd_max_frames = -1;  // write RGB-D for the first N frames only (-1: all)
};

struct SimulatedVideo {
  std::string id;
  raw::ActivityLabel activity_label;
  std::vector<raw::LabeledInterval> labels;
  raw::Skeleton skeleton;
  std::vector<raw::ObjectTrack> objects;
  std::vector<raw::CentroidTrack> centroids;
  std::vector<std::vector<Eigen::Vector3d>> true_centres;  // [object][frame] world mm (bbox centre)
  Eigen::Matrix4d global_transform = Eigen::Matrix4d::Identity();
  // Scene state needed to render RGB-D frames on demand: per frame, the world joints and boxes.
  struct FrameScene {
    std::array<Eigen::Vector3d, raw::kNumJoints> joints_world;
    std::vector<Eigen::Vector3d> object_centre, object_size;
    std::vector<double> object_tilt;
  };
  std::vector<FrameScene> scenes;
  std::vector<std::array<std::uint8_t, 3>> object_colours;
};

SimulatedVideo simulate_video(const VideoOptions& options);

// Writes one video's files into `activity_dir` (created), appending to its activityLabel.txt and
// labeling.txt.
void write_video(const SimulatedVideo& video, const VideoOptions& options,
                 const std::filesystem::path& activity_dir);

struct DatasetOptions {
  int videos_per_pair = 1;  // videos per (subject, activity)
  std::uint64_t seed = 1;
  NoiseOptions noise;
  RgbdOutput rgbd = RgbdOutput::None;
  int rgbd_max_frames = -1;
  std::vector<int> activities;            // empty: all 10
  std::vector<SubjectStyle> styles;       // empty: default_styles()
};

// Writes <out>/Subject<N>_annotations/<activity>/... for every subject and activity, and
// <out>/folds/fold{1-4}.txt + cvfold{1-4}.txt (per subject about 2/3 in fold, the rest in cvfold,
// like the authors' 21/10 split). `progress` is told each video written. Returns the video count.
int simulate_dataset(const std::filesystem::path& out, const DatasetOptions& options,
                     const std::function<void(const std::string& id, int done, int total)>& progress = {});

}  // namespace afford::simulator
