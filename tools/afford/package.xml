<?xml version="1.0"?>
<package format="3">
  <name>afford_tools</name>
  <version>0.1.0</version>
  <description>The afford command line: offline jobs (evaluate, train, label, segment, featurize, simulate, bench) and the runtime verbs ROS 2 users know (topic, service, param, node, lifecycle, component, launch).</description>
  <maintainer email="dev@afford.invalid">afford developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>afford_cmake</buildtool_depend>
  <depend>afford_files</depend>
  <build_depend>libmatio-dev</build_depend>
  <depend>afford_runtime</depend>
  <depend>afford_introspection</depend>
  <depend>afford_lifecycle</depend>
  <depend>afford_composition</depend>
  <depend>afford_launch</depend>
  <depend>afford_dataset</depend>
  <depend>afford_inference</depend>
  <depend>afford_evaluation</depend>
  <depend>afford_learning</depend>
  <depend>afford_features</depend>
  <depend>afford_perception</depend>
  <depend>afford_segmentation</depend>
  <depend>afford_simulator</depend>
  <depend>afford_msgs</depend>
  <depend>std_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>afford_assist</depend>
  <depend>afford_planning</depend>
  <test_depend>afford_test_support</test_depend>
  <depend>afford_bag</depend>
  <depend>afford_bag_transport</depend>
  <export><build_type>cmake</build_type></export>
</package>
