<?xml version="1.0"?>
<package format="3">
  <name>afford_inference</name>
  <version>0.1.0</version>
  <description>MAP inference engines for the afford MRF: certified exact solver, the paper's GLPK MIP, the half-integral LP relaxation (GLPK) and QPBO roof duality, with loss-augmented variants.</description>
  <maintainer email="dev@afford.invalid">afford developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>afford_cmake</buildtool_depend>
  <depend>afford_mrf</depend>
  <depend>glpk</depend>
  <test_depend>gtest</test_depend>
  <test_depend>afford_test_support</test_depend>
  <export><build_type>cmake</build_type></export>
</package>
