<?xml version="1.0"?>
<package format="3">
  <name>afford_pipeline_tests</name>
  <version>0.1.0</version>
  <description>The assistive pipeline across processes: bringup/assist.yaml launched for real on real CAD-120 videos ending by itself with its summary, a plain Fast DDS participant reading activity and assist under their ROS 2 names, faults (malformed CDR, wrong sizes, out of order, videos that never end, a killed container) handled with the components staying Active.</description>
  <maintainer email="dev@afford.invalid">afford developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>afford_cmake</buildtool_depend>
  <depend>afford_runtime</depend>
  <depend>afford_lifecycle</depend>
  <depend>afford_launch</depend>
  <depend>afford_msgs</depend>
  <depend>std_msgs</depend>
  <depend>afford_learning</depend>
  <depend>afford_mrf</depend>
  <depend>afford_dataset</depend>
  <depend>afford_assist</depend>
  <depend>afford_components</depend>
  <depend>afford_streaming</depend>
  <depend>afford_tools</depend>
  <test_depend>afford_test_support</test_depend>
  <export><build_type>cmake</build_type></export>
</package>
