<?xml version="1.0"?>
<package format="3">
  <name>afford_perception</name>
  <version>0.1.0</version>
  <description>Object point clouds from CAD-120 RGB-D frames with PCL, after the authors' extractOPC (extractObjectPointclouds.cpp): the table plane, the object's cluster inside its box, its centroid, the few-points fallback and the occlusion flag.</description>
  <maintainer email="dev@afford.invalid">afford developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>afford_cmake</buildtool_depend>
  <depend>afford_raw</depend>
  <depend>eigen</depend>
  <depend>libpcl-dev</depend>
  <depend>libopencv-dev</depend>
  <test_depend>afford_simulator</test_depend>
  <export><build_type>cmake</build_type></export>
</package>
