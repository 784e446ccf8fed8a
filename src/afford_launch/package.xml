<?xml version="1.0"?>
<package format="3">
  <name>afford_launch</name>
  <version>0.1.0</version>
  <description>YAML launch files: containers with components (parameter files, remaps), lifecycle managers and plain processes, started, supervised and torn down on Ctrl-C with no process left behind.</description>
  <maintainer email="dev@afford.invalid">afford developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>afford_cmake</buildtool_depend>
  <depend>afford_runtime</depend>
  <depend>afford_composition</depend>
  <depend>afford_lifecycle</depend>
  <depend>composition_interfaces</depend>
  <depend>rcl_interfaces</depend>
  <depend>yaml-cpp</depend>
  <test_depend>afford_test_support</test_depend>
  <export><build_type>cmake</build_type></export>
</package>
