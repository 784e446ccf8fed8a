<?xml version="1.0"?>
<package format="3">
  <name>afford_runtime</name>
  <version>0.1.0</version>
  <description>The afford component framework on Fast DDS: context, nodes, publishers, subscriptions, services, clients, timers, executors, QoS profiles, parameters and graph discovery, speaking ROS 2's wire conventions.</description>
  <maintainer email="dev@afford.invalid">afford developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>afford_cmake</buildtool_depend>
  <depend>builtin_interfaces</depend>
  <depend>std_msgs</depend>
  <depend>std_srvs</depend>
  <depend>sensor_msgs</depend>
  <depend>rcl_interfaces</depend>
  <depend>rmw_dds_common</depend>
  <depend>yaml-cpp</depend>
  <test_depend>afford_test_support</test_depend>
  <export><build_type>cmake</build_type></export>
</package>
