<?xml version="1.0"?>
<package format="3">
  <name>afford_streaming</name>
  <version>0.1.0</version>
  <description>Streaming the labeling stage without DDS: the playback plan of a features folder (which videos, in which order, each segment with its frames and its stamp at the recording's pace) and the online labeler (each video's MRF grown segment by segment, exact MAP after every segment, over the video so far or a window, with the labels that changed, per-class scores and the engine's certificate).</description>
  <maintainer email="dev@afford.invalid">afford developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>afford_cmake</buildtool_depend>
  <depend>afford_dataset</depend>
  <depend>afford_mrf</depend>
  <depend>afford_inference</depend>
  <depend>afford_learning</depend>
  <depend>afford_raw</depend>
  <depend>afford_features</depend>
  <depend>afford_assist</depend>
  <test_depend>afford_test_support</test_depend>
  <export><build_type>cmake</build_type></export>
</package>
