<?xml version="1.0"?>
<package format="3">
  <name>afford_planning</name>
  <version>0.1.0</version>
  <description>The assistive planning stage: the paper's pre-programmed responses to detected activities, each object's manipulation constraint from its inferred affordances (aggregated over observations), the decision to act and why; and the "Using Affordances" table reproduced on CAD-120. Plain C++, no DDS.</description>
  <maintainer email="dev@afford.invalid">afford developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>afford_cmake</buildtool_depend>
  <depend>afford_dataset</depend>
  <depend>afford_mrf</depend>
  <depend>afford_inference</depend>
  <depend>afford_learning</depend>
  <test_depend>gtest</test_depend>
  <test_depend>afford_test_support</test_depend>
  <export><build_type>cmake</build_type></export>
</package>
