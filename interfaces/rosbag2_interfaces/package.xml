<?xml version="1.0"?>
<package format="3">
  <name>rosbag2_interfaces</name>
  <version>0.1.0</version>
  <description>ROS 2 rosbag2_interfaces services (the player's Pause, Resume, TogglePaused, IsPaused, PlayNext, Burst, SetRate, GetRate, Seek; the recorder's Snapshot) with ROS 2's wire layout, generated with fastddsgen -typeros2.</description>
  <maintainer email="dev@afford.invalid">afford developers</maintainer>
  <license>Apache-2.0</license>
  <buildtool_depend>afford_cmake</buildtool_depend>
  <depend>builtin_interfaces</depend>
  <export><build_type>cmake</build_type></export>
</package>
