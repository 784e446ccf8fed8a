<?xml version="1.0"?>
<package format="3">
  <name>afford_bag_tests</name>
  <version>0.1.0</version>
  <description>Tests of bags across real processes: `afford bag record` killed with SIGKILL and recovered by `afford bag reindex`; afford's MCAP bags decoded by an independent reader (MCAP's TypeScript reader, Foxglove's ROS 2 CDR deserializer).</description>
  <maintainer email="dev@afford.invalid">afford developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>afford_cmake</buildtool_depend>
  <depend>afford_runtime</depend>
  <depend>afford_bag</depend>
  <depend>afford_bag_transport</depend>
  <depend>afford_introspection</depend>
  <depend>afford_tools</depend>
  <depend>std_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>vision_msgs</depend>
  <depend>afford_msgs</depend>
  <test_depend>afford_test_support</test_depend>
  <export><build_type>cmake</build_type></export>
</package>
