// A 15-joint standing body with a bending torso and two-bone arms: given where the hands should
// be, it places every CAD-120 joint in world coordinates (mm, z up) and gives each oriented joint
// a frame. The person stands at `base` facing -y (towards the camera).
#pragma once

#include <array>

#include <Eigen/Core>

#include "afford_raw/skeleton.hpp"

namespace afford::simulator {

struct BodyPose {
  std::array<Eigen::Vector3d, raw::kNumJoints> position;      // world mm
  std::array<Eigen::Matrix3d, raw::kNumJoints> orientation;   // world axes of each joint frame
};

struct Body {
  double height = 1750;
  Eigen::Vector3d base{0, 2150, 0};  // between the feet, on the floor
  double upper_arm() const { return 0.186 * height; }
  double forearm() const { return 0.170 * height; }
  Eigen::Vector3d shoulder(bool left, double lean) const;
  Eigen::Vector3d mouth() const;  // upright posture
  Eigen::Vector3d rest_hand(bool left) const;
  // The least forward lean (rad) that lets the hand reach `hand`, and the pose for it.
  BodyPose pose(const Eigen::Vector3d& left_hand, const Eigen::Vector3d& right_hand, double sway) const;
};

}  // namespace afford::simulator
