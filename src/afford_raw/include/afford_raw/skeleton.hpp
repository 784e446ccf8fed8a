// The CAD-120 skeleton file `<id>.txt` (as the authors' readData.cpp reads it): one line per frame, the 1-based frame number,
// 11 joints with a row-major 3x3 orientation, its confidence, x, y, z and a position confidence,
// then 4 position-only joints (x, y, z, confidence): 171 numbers with the frame number, a trailing comma allowed; the
// file ends with `END`. Units: mm, OpenNI camera coordinates (x right, y up, z away).
#pragma once

#include <array>
#include <filesystem>
#include <string_view>
#include <vector>

#include <Eigen/Core>

namespace afford::raw {

// Joint indices in file order: 0..10 have an orientation, 11..14 are position-only.
enum Joint : int {
  kHead = 0, kNeck, kTorso, kLeftShoulder, kLeftElbow, kRightShoulder, kRightElbow,
  kLeftHip, kLeftKnee, kRightHip, kRightKnee, kLeftHand, kRightHand, kLeftFoot, kRightFoot
};
inline constexpr int kNumOrientedJoints = 11;
inline constexpr int kNumPositionJoints = 4;
inline constexpr int kNumJoints = kNumOrientedJoints + kNumPositionJoints;
inline constexpr int kSkeletonValuesPerLine = kNumOrientedJoints * 14 + kNumPositionJoints * 4;  // 170, plus the frame number: 171

std::string_view joint_name(int joint);

struct JointState {
  Eigen::Matrix3d orientation = Eigen::Matrix3d::Identity();  // identity for position-only joints
  double orientation_confidence = 0;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  double position_confidence = 0;
};

struct SkeletonFrame {
  int frame = 0;  // 1-based, as in the file
  std::array<JointState, kNumJoints> joints;
};

struct Skeleton {
  std::vector<SkeletonFrame> frames;
  // Index of `frame` in `frames`, or -1.
  int index_of(int frame) const;
};

Skeleton read_skeleton(const std::filesystem::path& file);
Skeleton parse_skeleton(std::string_view text, const std::filesystem::path& name_for_errors);
void write_skeleton(const Skeleton& skeleton, const std::filesystem::path& file);
std::string format_skeleton(const Skeleton& skeleton);

}  // namespace afford::raw
