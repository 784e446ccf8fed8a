<?xml version="1.0"?>
<package format="3">
  <name>afford_components</name>
  <version>0.1.0</version>
  <description>The lifecycle components of the assistive pipeline (feature and recording sources, labeling, activity, planner), each a thin adapter from one stage library to topics and parameters, registered for the component container.</description>
  <maintainer email="dev@afford.invalid">afford developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>afford_cmake</buildtool_depend>
  <depend>afford_runtime</depend>
  <depend>afford_lifecycle</depend>
  <depend>afford_composition</depend>
  <depend>afford_msgs</depend>
  <depend>std_msgs</depend>
  <depend>afford_dataset</depend>
  <depend>afford_learning</depend>
  <depend>afford_inference</depend>
  <depend>afford_streaming</depend>
  <depend>afford_planning</depend>
  <depend>afford_assist</depend>
  <depend>sensor_msgs</depend>
  <depend>rosgraph_msgs</depend>
  <depend>afford_raw</depend>
  <depend>afford_segmentation</depend>
  <depend>afford_features</depend>
  <depend>afford_perception</depend>
  <depend>vision_msgs</depend>
  <test_depend>afford_simulator</test_depend>
  <test_depend>afford_test_support</test_depend>
  <export><build_type>cmake</build_type></export>
</package>
