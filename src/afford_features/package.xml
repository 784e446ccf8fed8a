<?xml version="1.0"?>
<package format="3">
  <name>afford_features</name>
  <version>0.1.0</version>
  <description>The six feature maps of the paper's Table 1, as the authors' featgenSeg computes them, on CAD-120 recordings, thermometer binning with getBinStumps fitted on the training folds, output as an afford_dataset Dataset (CAD120.mat layout or the text format).</description>
  <maintainer email="dev@afford.invalid">afford developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>afford_cmake</buildtool_depend>
  <depend>afford_raw</depend>
  <depend>afford_segmentation</depend>
  <depend>afford_dataset</depend>
  <depend>eigen</depend>
  <test_depend>afford_simulator</test_depend>
  <export><build_type>cmake</build_type></export>
</package>
