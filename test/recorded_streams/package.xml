<?xml version="1.0"?>
<package format="3">
  <name>afford_recorded_stream_tests</name>
  <version>0.1.0</version>
  <description>The pipeline tested on recorded streams: the inputs of a live run (CAD-120 real features; a simulated RGB-D recording) recorded with `afford bag record`, played with `afford bag play` at 1x and as fast as it goes into the pipeline's stages, and the labels, activities and plans compared message for message with the live run and with offline labeling; a bag that lacks a topic the pipeline needs fails with a clear message.</description>
  <maintainer email="dev@afford.invalid">afford developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>afford_cmake</buildtool_depend>
  <depend>afford_runtime</depend>
  <depend>afford_lifecycle</depend>
  <depend>afford_launch</depend>
  <depend>afford_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>std_msgs</depend>
  <depend>afford_bag</depend>
  <depend>afford_bag_transport</depend>
  <depend>afford_introspection</depend>
  <depend>afford_learning</depend>
  <depend>afford_mrf</depend>
  <depend>afford_dataset</depend>
  <depend>afford_raw</depend>
  <depend>afford_streaming</depend>
  <depend>afford_components</depend>
  <depend>afford_tools</depend>
  <test_depend>afford_test_support</test_depend>
  <test_depend>afford_pipeline_tests</test_depend>
  <test_depend>afford_interop_tests</test_depend>
  <export><build_type>cmake</build_type></export>
</package>
