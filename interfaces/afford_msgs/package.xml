<?xml version="1.0"?>
<package format="3">
  <name>afford_msgs</name>
  <version>0.1.0</version>
  <description>afford's own DDS messages (skeleton, object detections and tracks, temporal segments, segment labels, activity estimate, assistive task), generated with fastddsgen -typeros2, and header-only helpers for ROS 2 names on DDS and safe deserialization.</description>
  <maintainer email="dev@afford.invalid">afford developers</maintainer>
  <license>Apache-2.0</license>
  <buildtool_depend>afford_cmake</buildtool_depend>
  <depend>builtin_interfaces</depend>
  <depend>std_msgs</depend>
  <depend>geometry_msgs</depend>
  <test_depend>sensor_msgs</test_depend>
  <test_depend>rcl_interfaces</test_depend>
  <test_depend>std_srvs</test_depend>
  <test_depend>rmw_dds_common</test_depend>
  <test_depend>lifecycle_msgs</test_depend>
  <test_depend>composition_interfaces</test_depend>
  <test_depend>tf2_msgs</test_depend>
  <test_depend>nav2_msgs</test_depend>
  <test_depend>bond</test_depend>
  <test_depend>rosgraph_msgs</test_depend>
  <test_depend>vision_msgs</test_depend>
  <test_depend>afford_dataset</test_depend>
  <test_depend>gtest</test_depend>
  <export><build_type>cmake</build_type></export>
</package>
