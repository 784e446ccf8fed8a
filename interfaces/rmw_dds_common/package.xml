<?xml version="1.0"?>
<package format="3">
  <name>rmw_dds_common</name>
  <version>0.1.0</version>
  <description>ROS 2 rmw_dds_common (Gid, NodeEntitiesInfo, ParticipantEntitiesInfo: the ros_discovery_info graph types, Humble layout) generated with fastddsgen -typeros2.</description>
  <maintainer email="dev@afford.invalid">afford developers</maintainer>
  <license>Apache-2.0</license>
  <buildtool_depend>afford_cmake</buildtool_depend>
  <export><build_type>cmake</build_type></export>
</package>
