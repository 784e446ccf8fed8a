<?xml version="1.0"?>
<package format="3">
  <name>afford_test_support</name>
  <version>0.1.0</version>
  <description>What the tests of every afford package share, header-only: temporary folders, running a command, polling, the CAD-120 skip helper (core); synthetic videos and random MRF models (data). Depends on nothing but afford_cmake, so it builds first and orders no package after a heavy one.</description>
  <maintainer email="dev@afford.invalid">afford developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>afford_cmake</buildtool_depend>
  <export><build_type>cmake</build_type></export>
</package>
