cmake_minimum_required(VERSION 3.16)
project(afford_recorded_stream_tests VERSION 0.1.0 LANGUAGES CXX)
find_package(afford_cmake REQUIRED)
afford_package(DEPENDS afford_runtime afford_lifecycle afford_launch afford_msgs std_msgs sensor_msgs
  afford_bag afford_bag_transport afford_introspection afford_learning afford_mrf afford_dataset afford_raw afford_streaming
  afford_components afford_tools fastrtps)

# The pipeline on recorded streams, across processes: the installed `afford` (launch, bag record,
# bag play, assist report) and the launch files.
get_filename_component(_afford_bin "${afford_tools_DIR}/../../../bin/afford" ABSOLUTE)
get_filename_component(_repo "${CMAKE_CURRENT_SOURCE_DIR}/../.." ABSOLUTE)
# The fixtures other packages' tests make once per build folder are shared, not made again (CI's
# time): test/pipeline's cheap fold-1 model of the real features, test/interop's simulated
# recordings with their thresholds and model. Their lock files make whichever test comes first
# make them and the others wait.
get_filename_component(_pipeline_fixtures "${CMAKE_BINARY_DIR}/../afford_pipeline_tests" ABSOLUTE)
get_filename_component(_interop_fixtures "${CMAKE_BINARY_DIR}/../afford_interop_tests" ABSOLUTE)
# One executable (README.md): test_recorded_features.cpp (domain 216), test_recorded_rgbd.cpp
# (domain 217).
afford_add_gtest(test_recorded_streams
  SOURCES test/test_recorded_features.cpp test/test_recorded_rgbd.cpp
  LIBRARIES afford_runtime::afford_runtime afford_msgs::afford_msgs std_msgs::std_msgs sensor_msgs::sensor_msgs
    afford_bag::afford_bag afford_bag_transport::afford_bag_transport afford_learning::afford_learning_mrf afford_mrf::afford_mrf afford_dataset::afford_dataset
    afford_raw::afford_raw afford_streaming::afford_streaming afford_components::afford_components_segment_messages
    fastrtps fastcdr
  TIMEOUT 600
  DEFINITIONS AFFORD_BIN="${_afford_bin}" AFFORD_REPO_ROOT="${_repo}"
    AFFORD_RECORDED_LAUNCH_DIR="${CMAKE_CURRENT_SOURCE_DIR}/launch"
    AFFORD_TEST_MODEL_DIR="${_pipeline_fixtures}" AFFORD_SIM_FIXTURE_DIR="${_interop_fixtures}/cyclone_rgbd")
if(TARGET test_recorded_streams)
  target_include_directories(test_recorded_streams PRIVATE "${_repo}/test/pipeline/test")
endif()
afford_install_package()
