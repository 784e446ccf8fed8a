<?xml version="1.0"?>
<package format="3">
  <name>afford_simulator</name>
  <version>0.1.0</version>
  <description>Writes realistic CAD-120 style recordings (skeleton, object tracks, RGB-D frames, labels) of the 10 high-level activities, deterministic for a seed: the test fixture of the raw-data pipeline.</description>
  <maintainer email="dev@afford.invalid">afford developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>afford_cmake</buildtool_depend>
  <depend>afford_raw</depend>
  <depend>afford_dataset</depend>
  <depend>eigen</depend>
  <test_depend>afford_test_support</test_depend>
  <export><build_type>cmake</build_type></export>
</package>
