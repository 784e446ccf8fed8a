<?xml version="1.0"?>
<package format="3">
  <name>afford_raw</name>
  <version>0.1.0</version>
  <description>Readers and writers for the raw CAD-120 recording formats (skeleton, object annotations, label files, global transform, RGB-D frames, segmentation files) and the Kinect camera model, as the authors' released feature code reads and uses them.</description>
  <maintainer email="dev@afford.invalid">afford developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>afford_cmake</buildtool_depend>
  <depend>afford_files</depend>
  <depend>eigen</depend>
  <depend>libopencv-dev</depend>
  <depend>libdeflate-dev</depend>
  <test_depend>afford_test_support</test_depend>
  <export><build_type>cmake</build_type></export>
</package>
