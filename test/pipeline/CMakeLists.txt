cmake_minimum_required(VERSION 3.16)
project(afford_pipeline_tests VERSION 0.1.0 LANGUAGES CXX)
find_package(afford_cmake REQUIRED)
afford_package(DEPENDS afford_runtime afford_lifecycle afford_launch afford_msgs std_msgs
  afford_learning afford_mrf afford_dataset afford_assist afford_components afford_streaming afford_tools fastrtps)

# The assistive pipeline across processes: the installed `afford` and the launch files.
get_filename_component(_afford_bin "${afford_tools_DIR}/../../../bin/afford" ABSOLUTE)
get_filename_component(_bringup "${CMAKE_CURRENT_SOURCE_DIR}/../../bringup" ABSOLUTE)
set(_defs AFFORD_BIN="${_afford_bin}" AFFORD_BRINGUP_DIR="${_bringup}"
  AFFORD_PIPELINE_LAUNCH_DIR="${CMAKE_CURRENT_SOURCE_DIR}/launch"
  AFFORD_TEST_MODEL_DIR="${CMAKE_CURRENT_BINARY_DIR}")
set(_libs afford_runtime::afford_runtime afford_msgs::afford_msgs afford_learning::afford_learning_mrf
  afford_mrf::afford_mrf afford_dataset::afford_dataset fastrtps fastcdr)

# Domain 121: bringup/assist.yaml on three real videos, a plain Fast DDS reader, offline check.
afford_add_gtest(test_assist_pipeline SOURCES test/test_assist_pipeline.cpp LIBRARIES ${_libs}
  TIMEOUT 600 DEFINITIONS ${_defs})
# Domain 122: faults on the features path of the launched stages.
afford_add_gtest(test_assist_faults SOURCES test/test_assist_faults.cpp
  LIBRARIES ${_libs} afford_components::afford_components_segment_messages TIMEOUT 300 DEFINITIONS ${_defs})
# Domain 123.
afford_add_gtest(test_activity_faults SOURCES test/test_activity_faults.cpp LIBRARIES ${_libs}
  afford_test_support::data TIMEOUT 180 DEFINITIONS ${_defs})

# Domain 161: bringup/assist.yaml on one real video with DDS Security on (a keystore of
# tools/security/create_keystore.sh), a plain participant without credentials.
get_filename_component(_create_keystore "${CMAKE_CURRENT_SOURCE_DIR}/../../tools/security/create_keystore.sh" ABSOLUTE)
afford_add_gtest(test_assist_secure SOURCES test/test_assist_secure.cpp LIBRARIES ${_libs} TIMEOUT 400
  DEFINITIONS ${_defs} AFFORD_CREATE_KEYSTORE="${_create_keystore}")

afford_install_package()
