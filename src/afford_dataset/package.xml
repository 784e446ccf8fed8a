<?xml version="1.0"?>
<package format="3">
  <name>afford_dataset</name>
  <version>0.1.0</version>
  <description>CAD-120 data: the released CAD120.mat features (libmatio), the authors' per-segment text format, the label files, label maps and folds, as typed per-video data with clear errors.</description>
  <maintainer email="dev@afford.invalid">afford developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>afford_cmake</buildtool_depend>
  <depend>afford_files</depend>
  <build_depend>libmatio-dev</build_depend>
  <build_depend>zlib</build_depend>
  <test_depend>gtest</test_depend>
  <test_depend>afford_test_support</test_depend>
  <export><build_type>cmake</build_type></export>
</package>
