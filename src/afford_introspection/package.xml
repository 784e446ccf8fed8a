<?xml version="1.0"?>
<package format="3">
  <name>afford_introspection</name>
  <version>0.1.0</version>
  <description>What the afford CLI's graph verbs do over a live ROS 2 graph: topic, service and node listings, echo/publish/call of any interface type through its IDL, remote parameters, typed service calls. Linked by the CLI and tests only, not by components.</description>
  <maintainer email="dev@afford.invalid">afford developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>afford_cmake</buildtool_depend>
  <depend>afford_runtime</depend>
  <depend>std_msgs</depend>
  <depend>std_srvs</depend>
  <depend>sensor_msgs</depend>
  <depend>rcl_interfaces</depend>
  <depend>rmw_dds_common</depend>
  <depend>yaml-cpp</depend>
  <test_depend>afford_test_support</test_depend>
  <export><build_type>cmake</build_type></export>
</package>
