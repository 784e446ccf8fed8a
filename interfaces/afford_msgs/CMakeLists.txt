cmake_minimum_required(VERSION 3.16)
project(afford_msgs CXX)
find_package(afford_cmake REQUIRED)
afford_interfaces(
  IDLS msg/Labels.idl msg/Skeleton.idl msg/ObjectDetection.idl msg/ObjectDetectionArray.idl
       msg/ObjectTrack.idl msg/ObjectTrackArray.idl msg/TemporalSegment.idl
       msg/ObjectAffordance.idl msg/SegmentLabels.idl msg/ActivityEstimate.idl
       msg/ObjectConstraint.idl msg/AssistiveTask.idl msg/FeatureBits.idl
       msg/SegmentFeatures.idl msg/LabelUpdate.idl
  DEPENDS geometry_msgs std_msgs
  # the hand-written header-only helpers (ROS name mapping, safe deserialization)
  INCLUDE_DIRS include)

if(BUILD_TESTING OR NOT DEFINED BUILD_TESTING)
  # Here, at directory level: afford_interfaces enables testing in its own function scope only,
  # which leaves ctest without a test file for this package.
  enable_testing()
  # Test-only dependencies (package.xml <test_depend>): every interface package, so that the
  # malformed-payload test covers every generated type, and afford_dataset for the label order.
  set(_test_interfaces sensor_msgs rcl_interfaces std_srvs rmw_dds_common lifecycle_msgs
      composition_interfaces tf2_msgs nav2_msgs bond rosgraph_msgs vision_msgs)
  set(_test_targets)
  foreach(_pkg IN LISTS _test_interfaces)
    find_package(${_pkg} REQUIRED)
    list(APPEND _test_targets ${_pkg}::${_pkg})
  endforeach()
  find_package(afford_dataset REQUIRED)

  afford_add_gtest(test_ros_names SOURCES test/test_ros_names.cpp LIBRARIES afford_msgs)
  afford_add_gtest(test_labels SOURCES test/test_labels.cpp
                   LIBRARIES afford_msgs afford_dataset::afford_dataset)
  afford_add_gtest(test_wire_layout SOURCES test/test_wire_layout.cpp
                   LIBRARIES afford_msgs ${_test_targets})
  afford_add_gtest(test_dds_roundtrip SOURCES test/test_dds_roundtrip.cpp test/test_fill.cpp
                   LIBRARIES afford_msgs ${_test_targets} TIMEOUT 120)
  afford_add_gtest(test_malformed_cdr SOURCES test/test_malformed_cdr.cpp test/test_fill.cpp
                   LIBRARIES afford_msgs ${_test_targets} TIMEOUT 120)
endif()
