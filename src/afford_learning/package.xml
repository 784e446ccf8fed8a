<?xml version="1.0"?>
<package format="3">
  <name>afford_learning</name>
  <version>0.1.0</version>
  <description>Structured learning: the 1-slack cutting-plane structural SVM (Joachims, Finley, Yu 2009) over an abstract problem interface, the multiclass SVM, the CAD-120 MRF learning problem, model files and the high-level activity classifier.</description>
  <maintainer email="dev@afford.invalid">afford developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>afford_cmake</buildtool_depend>
  <depend>afford_files</depend>
  <depend>afford_dataset</depend>
  <depend>afford_mrf</depend>
  <depend>afford_inference</depend>
  <test_depend>afford_test_support</test_depend>
  <export><build_type>cmake</build_type></export>
</package>
