<?xml version="1.0"?>
<package format="3">
  <name>afford_network_tests</name>
  <version>0.1.0</version>
  <description>Two hosts on one machine: network namespaces joined by a veth pair. bringup/talker_listener.yaml runs in one; from the other, the afford CLI and a Cyclone DDS participant receive its samples, read its lifecycle state and list its parameters over UDP when FASTRTPS_DEFAULT_PROFILES_FILE names config/fastdds_network.xml, and see nothing with the default profile.</description>
  <maintainer email="dev@afford.invalid">afford developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>afford_cmake</buildtool_depend>
  <depend>std_msgs</depend>
  <depend>builtin_interfaces</depend>
  <test_depend>afford_tools</test_depend>
  <test_depend>afford_launch</test_depend>
  <test_depend>afford_composition</test_depend>
  <test_depend>afford_lifecycle</test_depend>
  <test_depend>afford_components</test_depend>
  <test_depend>cyclonedds-dev</test_depend>
  <test_depend>iproute2</test_depend>
  <test_depend>afford_test_support</test_depend>
  <export><build_type>cmake</build_type></export>
</package>
