<?xml version="1.0"?>
<package format="3">
  <name>afford_interop_tests</name>
  <version>0.1.0</version>
  <description>Cross-vendor interoperability: a Cyclone DDS participant (types generated with Cyclone's idlc from the same IDL) exchanges ROS 2-named topics with an afford_runtime node both ways, and feeds the RGB-D path (skeleton, object tracks, images) whose labels equal those of the recording source.</description>
  <maintainer email="dev@afford.invalid">afford developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>afford_cmake</buildtool_depend>
  <depend>afford_runtime</depend>
  <depend>std_msgs</depend>
  <depend>builtin_interfaces</depend>
  <depend>geometry_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>afford_msgs</depend>
  <depend>afford_raw</depend>
  <depend>afford_streaming</depend>
  <test_depend>afford_tools</test_depend>
  <test_depend>afford_launch</test_depend>
  <test_depend>afford_lifecycle</test_depend>
  <test_depend>afford_components</test_depend>
  <test_depend>cyclonedds-dev</test_depend>
  <test_depend>afford_test_support</test_depend>
  <export><build_type>cmake</build_type></export>
</package>
