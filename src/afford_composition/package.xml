<?xml version="1.0"?>
<package format="3">
  <name>afford_composition</name>
  <version>0.1.0</version>
  <description>Components loaded at run time: registration macro, component index installed by CMake, the afford_component_container process (single-threaded, multi-threaded, isolated executors) with the composition_interfaces services, and example talker/listener components.</description>
  <maintainer email="dev@afford.invalid">afford developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>afford_cmake</buildtool_depend>
  <depend>afford_runtime</depend>
  <depend>afford_lifecycle</depend>
  <depend>composition_interfaces</depend>
  <depend>rcl_interfaces</depend>
  <depend>std_msgs</depend>
  <depend>sensor_msgs</depend>
  <test_depend>afford_test_support</test_depend>
  <export><build_type>cmake</build_type></export>
</package>
