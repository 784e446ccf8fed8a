<?xml version="1.0"?>
<package format="3">
  <name>afford_assist</name>
  <version>0.1.0</version>
  <description>The assistive pipeline's DDS-free pieces: a streamed video's labeling (new and changed segments, first and current labels), the high-level activity of the labels so far, and the scoring of a pipeline run (true vs estimated activity, task planned, causal and final labeling accuracy).</description>
  <maintainer email="dev@afford.invalid">afford developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>afford_cmake</buildtool_depend>
  <depend>afford_dataset</depend>
  <depend>afford_mrf</depend>
  <depend>afford_learning</depend>
  <depend>afford_raw</depend>
  <depend>afford_segmentation</depend>
  <test_depend>afford_test_support</test_depend>
  <export><build_type>cmake</build_type></export>
</package>
