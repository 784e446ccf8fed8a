<?xml version="1.0"?>
<package format="3">
  <name>afford_launch_tests</name>
  <version>0.1.0</version>
  <description>Launch test (a container with two example components and a lifecycle manager from a YAML file: Active in order, messages, clean SIGINT tear-down).</description>
  <maintainer email="dev@afford.invalid">afford developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>afford_cmake</buildtool_depend>
  <depend>afford_runtime</depend>
  <depend>afford_lifecycle</depend>
  <depend>afford_composition</depend>
  <depend>afford_launch</depend>
  <depend>std_msgs</depend>
  <test_depend>afford_test_support</test_depend>
  <export><build_type>cmake</build_type></export>
</package>
