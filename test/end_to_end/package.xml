<?xml version="1.0"?>
<package format="3">
  <name>afford_end_to_end_tests</name>
  <version>0.1.0</version>
  <description>End-to-end test of the raw-data pipeline: afford simulate (40 videos) -> afford segment (every method) -> afford featurize -> afford evaluate.</description>
  <maintainer email="dev@afford.invalid">afford developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>afford_cmake</buildtool_depend>
  <test_depend>afford_tools</test_depend>
  <test_depend>afford_dataset</test_depend>
  <test_depend>afford_test_support</test_depend>
  <export><build_type>cmake</build_type></export>
</package>
