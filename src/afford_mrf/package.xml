<?xml version="1.0"?>
<package format="3">
  <name>afford_mrf</name>
  <version>0.1.0</version>
  <description>The CAD-120 MRF of Koppula et al.: graph, joint feature map Psi (the block layout of the authors' svmstruct_mrf_act.py), normalised loss, ablation switches, per-video potentials.</description>
  <maintainer email="dev@afford.invalid">afford developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>afford_cmake</buildtool_depend>
  <depend>afford_dataset</depend>
  <test_depend>gtest</test_depend>
  <test_depend>afford_test_support</test_depend>
  <export><build_type>cmake</build_type></export>
</package>
