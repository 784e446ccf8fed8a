<?xml version="1.0"?>
<package format="3">
  <name>afford_files</name>
  <version>0.1.0</version>
  <description>Writing a file so that a reader sees the old file or the whole new one, never half of it: a temporary name in the same folder, fsync, rename. The one place every writer of results, models, features and bag metadata goes through.</description>
  <maintainer email="dev@afford.invalid">afford developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>afford_cmake</buildtool_depend>
  <test_depend>afford_test_support</test_depend>
  <export><build_type>cmake</build_type></export>
</package>
