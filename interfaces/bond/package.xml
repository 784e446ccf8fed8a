<?xml version="1.0"?>
<package format="3">
  <name>bond</name>
  <version>0.1.0</version>
  <description>ROS 2 bond/msg/Status (the bond heartbeat nav2's lifecycle manager uses) with ROS 2's wire layout, generated with fastddsgen -typeros2.</description>
  <maintainer email="dev@afford.invalid">afford developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>afford_cmake</buildtool_depend>
  <depend>std_msgs</depend>
  <depend>builtin_interfaces</depend>
  <export><build_type>cmake</build_type></export>
</package>
