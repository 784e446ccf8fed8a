<?xml version="1.0"?>
<package format="3">
  <name>nav2_msgs</name>
  <version>0.1.0</version>
  <description>The nav2_msgs subset the lifecycle manager speaks (ManageLifecycleNodes) with nav2's wire layout, generated with fastddsgen -typeros2.</description>
  <maintainer email="dev@afford.invalid">afford developers</maintainer>
  <license>Apache-2.0</license>
  <buildtool_depend>afford_cmake</buildtool_depend>
  <export><build_type>cmake</build_type></export>
</package>
