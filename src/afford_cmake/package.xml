<?xml version="1.0"?>
<package format="3">
  <name>afford_cmake</name>
  <version>0.1.0</version>
  <description>CMake logic every afford package shares: warnings, C++ standard, targets, tests, install and export rules, IDL generation.</description>
  <maintainer email="dev@afford.invalid">afford developers</maintainer>
  <license>BSD-3-Clause</license>
  <export><build_type>cmake</build_type></export>
</package>
