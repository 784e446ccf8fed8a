<?xml version="1.0"?>
<package format="3">
  <name>afford_lifecycle</name>
  <version>0.1.0</version>
  <description>Managed (lifecycle) nodes with ROS 2's state machine, the lifecycle_msgs services and transition_event topic, lifecycle publishers, the bond heartbeat and a lifecycle manager with nav2's semantics.</description>
  <maintainer email="dev@afford.invalid">afford developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>afford_cmake</buildtool_depend>
  <depend>afford_runtime</depend>
  <depend>lifecycle_msgs</depend>
  <depend>nav2_msgs</depend>
  <depend>std_srvs</depend>
  <depend>std_msgs</depend>
  <depend>bond</depend>
  <test_depend>afford_test_support</test_depend>
  <export><build_type>cmake</build_type></export>
</package>
