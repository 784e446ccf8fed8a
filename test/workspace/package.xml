<?xml version="1.0"?>
<package format="3">
  <name>afford_workspace_tests</name>
  <version>0.1.0</version>
  <description>Checks of the workspace itself: every package has its build options in colcon.meta, CI runs the README's test command, the setup script is complete and idempotent.</description>
  <maintainer email="dev@afford.invalid">afford developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>afford_cmake</buildtool_depend>
  <test_depend>afford_test_support</test_depend>
  <export><build_type>cmake</build_type></export>
</package>
