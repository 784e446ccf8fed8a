<?xml version="1.0"?>
<package format="3">
  <name>afford_bag</name>
  <version>0.1.0</version>
  <description>rosbag2-compatible bag storage without DDS: MCAP (ros2 profile, chunked, lz4/zstd, summary and indexes) and sqlite3 (schema 3 and 4) readers and writers, metadata.yaml, and what `afford bag info / reindex / convert` do.</description>
  <maintainer email="dev@afford.invalid">afford developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>afford_cmake</buildtool_depend>
  <depend>afford_files</depend>
  <depend>yaml-cpp</depend>
  <depend>libzstd-dev</depend>
  <depend>liblz4-dev</depend>
  <depend>libsqlite3-dev</depend>
  <depend>zlib</depend>
  <test_depend>afford_test_support</test_depend>
  <export><build_type>cmake</build_type></export>
</package>
