<?xml version="1.0"?>
<package format="3">
  <name>afford_segmentation</name>
  <version>0.1.0</version>
  <description>Temporal segmentation of CAD-120 recordings (the paper's Section "Temporal Segmentation", and the authors' segment tool, segmentation_skel.cpp, and mergeAndSampleSegments.pl): ground truth, uniform, graph-based (Felzenszwalb on the skeleton chain, methods 1 and 2), the merge of short segments and the frame sampling.</description>
  <maintainer email="dev@afford.invalid">afford developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>afford_cmake</buildtool_depend>
  <depend>afford_raw</depend>
  <depend>eigen</depend>
  <test_depend>afford_test_support</test_depend>
  <export><build_type>cmake</build_type></export>
</package>
