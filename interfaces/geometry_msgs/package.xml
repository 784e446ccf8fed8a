<?xml version="1.0"?>
<package format="3">
  <name>geometry_msgs</name>
  <version>0.1.0</version>
  <description>ROS 2 geometry_msgs (Point, Vector3, Quaternion, Pose, Transform, TransformStamped, PoseWithCovariance) with ROS 2's wire layout, generated with fastddsgen -typeros2.</description>
  <maintainer email="dev@afford.invalid">afford developers</maintainer>
  <license>Apache-2.0</license>
  <buildtool_depend>afford_cmake</buildtool_depend>
  <depend>builtin_interfaces</depend>
  <depend>std_msgs</depend>
  <export><build_type>cmake</build_type></export>
</package>
