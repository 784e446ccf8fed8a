<?xml version="1.0"?>
<package format="3">
  <name>afford_bag_transport</name>
  <version>0.1.0</version>
  <description>The DDS side of bags, as rosbag2_transport: a recorder of live topics (any type, offered QoS kept, definitions embedded, writes off the DDS threads) and a player (rate, loop, offset, topics, remap, /clock, QoS from the bag or overrides, pause / resume / step / burst / rate / seek, served as rosbag2_interfaces services) and snapshot mode.</description>
  <maintainer email="dev@afford.invalid">afford developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>afford_cmake</buildtool_depend>
  <depend>afford_bag</depend>
  <depend>afford_introspection</depend>
  <depend>afford_runtime</depend>
  <depend>rosbag2_interfaces</depend>
  <depend>sensor_msgs</depend>
  <depend>afford_msgs</depend>
  <depend>std_msgs</depend>
  <depend>rosgraph_msgs</depend>
  <test_depend>afford_test_support</test_depend>
  <export><build_type>cmake</build_type></export>
</package>
