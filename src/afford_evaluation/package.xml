<?xml version="1.0"?>
<package format="3">
  <name>afford_evaluation</name>
  <version>0.1.0</version>
  <description>The paper's evaluation: labeling metrics (micro/macro P/R, macro-F1, segmental F1), the 4-fold leave-one-subject-out protocol over the baselines and ablations, results.csv, the Markdown table and confusion matrices (CSV, PNG via OpenCV).</description>
  <maintainer email="dev@afford.invalid">afford developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>afford_cmake</buildtool_depend>
  <depend>afford_files</depend>
  <depend>afford_dataset</depend>
  <depend>afford_mrf</depend>
  <depend>afford_inference</depend>
  <depend>afford_learning</depend>
  <depend>libopencv-dev</depend>
  <test_depend>afford_test_support</test_depend>
  <export><build_type>cmake</build_type></export>
</package>
