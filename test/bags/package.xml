<?xml version="1.0"?>
<package format="3">
  <name>afford_bag_tests</name>
  <version>0.1.0</version>
  <description>Tests of bags across real processes: `afford bag record` killed with SIGKILL and recovered by `afford bag reindex`.</description>
  <maintainer email="dev@afford.invalid">afford developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>afford_cmake</buildtool_depend>
  <depend>afford_runtime</depend>
  <depend>afford_bag</depend>
  <depend>afford_tools</depend>
  <depend>std_msgs</depend>
  <depend>sensor_msgs</depend>
  <test_depend>afford_test_support</test_depend>
  <export><build_type>cmake</build_type></export>
</package>
