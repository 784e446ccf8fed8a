<?xml version="1.0"?>
<package format="3">
  <name>vision_msgs</name>
  <version>0.1.0</version>
  <description>ROS 2 Humble vision_msgs 4.x, the 3-D detection types (Detection3DArray, Detection3D, ObjectHypothesisWithPose, ObjectHypothesis, BoundingBox3D) with ROS 2's wire layout, generated with fastddsgen -typeros2.</description>
  <maintainer email="dev@afford.invalid">afford developers</maintainer>
  <license>Apache-2.0</license>
  <buildtool_depend>afford_cmake</buildtool_depend>
  <depend>builtin_interfaces</depend>
  <depend>std_msgs</depend>
  <depend>geometry_msgs</depend>
  <export><build_type>cmake</build_type></export>
</package>
