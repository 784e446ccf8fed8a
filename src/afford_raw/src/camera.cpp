#include "afford_raw/camera.hpp"

#include <Eigen/Geometry>

namespace afford::raw {

Eigen::Vector3d back_project(double u, double v, double d) {
  return {(u - 320.0) * d * kScaleX, d, (240.0 - v) * d * kScaleZ};
}

Eigen::Vector3d project(const Eigen::Vector3d& p) {
  const double d = p.y();
  return {320.0 + p.x() / (d * kScaleX), 240.0 - p.z() / (d * kScaleZ), d};
}

Eigen::Vector3d to_world(const Eigen::Matrix4d& t, const Eigen::Vector3d& p) {
  return t.topLeftCorner<3, 3>() * p + t.topRightCorner<3, 1>();
}

Eigen::Vector3d joint_to_world(const Eigen::Matrix4d& t, const Eigen::Vector3d& openni) {
  return to_world(t, openni_to_camera(openni));
}

}  // namespace afford::raw
