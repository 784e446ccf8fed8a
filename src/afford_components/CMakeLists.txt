cmake_minimum_required(VERSION 3.16)
project(afford_components VERSION 0.1.0 LANGUAGES CXX)
find_package(afford_cmake REQUIRED)
# The pipeline's lifecycle components: thin adapters from the stage libraries to topics and
# parameters. Each component is a shared library of its own, listed in the component index, so a
# container loads only what a launch file names.
afford_package(DEPENDS afford_runtime afford_lifecycle afford_composition afford_msgs std_msgs
  afford_dataset afford_learning sensor_msgs rosgraph_msgs afford_raw afford_segmentation afford_features)

# afford_pipeline_component(<target> CLASS <pkg::Class> SOURCES ... [LIBRARIES ...])
function(afford_pipeline_component target)
  cmake_parse_arguments(_PC "" "CLASS" "SOURCES;LIBRARIES" ${ARGN})
  afford_library(${target} SOURCES ${_PC_SOURCES}
    LIBRARIES afford_lifecycle::afford_lifecycle afford_composition::afford_composition
      afford_msgs::afford_msgs ${_PC_LIBRARIES})
  afford_register_components(${target} ${_PC_CLASS})
endfunction()

# --- sources: feature source, recording source ------------------------------------------------
find_package(afford_streaming REQUIRED)
# afford_msgs <-> dataset::Segment / streaming::Update, shared by FeatureSource and Labeling.
afford_library(afford_components_segment_messages SOURCES src/segment_messages.cpp
  LIBRARIES afford_msgs::afford_msgs afford_streaming::afford_streaming afford_dataset::afford_dataset)
afford_pipeline_component(afford_feature_source_component CLASS afford_components::FeatureSource
  SOURCES src/feature_source.cpp
  LIBRARIES afford_components_segment_messages std_msgs::std_msgs afford_dataset::afford_dataset)
# Recording types <-> Skeleton, ObjectTrackArray, Image, CameraInfo: shared by the recording
# source and the segmentation and features stages that read its topics.
afford_library(afford_components_recording_messages SOURCES src/recording_messages.cpp
  LIBRARIES afford_msgs::afford_msgs sensor_msgs::sensor_msgs afford_streaming::afford_streaming
    afford_raw::afford_raw)
afford_pipeline_component(afford_recording_source_component CLASS afford_components::RecordingSource
  SOURCES src/recording_source.cpp
  LIBRARIES afford_components_recording_messages std_msgs::std_msgs rosgraph_msgs::rosgraph_msgs)

# --- segmentation ----------------------------------------------------------------------------
afford_pipeline_component(afford_segmentation_component CLASS afford_components::Segmentation
  SOURCES src/segmentation.cpp
  LIBRARIES afford_components_recording_messages afford_segmentation::afford_segmentation)

# --- features --------------------------------------------------------------------------------
afford_pipeline_component(afford_features_component CLASS afford_components::Features
  SOURCES src/features.cpp
  LIBRARIES afford_components_recording_messages afford_components_segment_messages
    afford_features::afford_features afford_learning::afford_learning_mrf)

# --- labeling --------------------------------------------------------------------------------
afford_pipeline_component(afford_labeling_component CLASS afford_components::Labeling
  SOURCES src/labeling.cpp
  LIBRARIES afford_components_segment_messages afford_learning::afford_learning_mrf)

# --- activity --------------------------------------------------------------------------------
find_package(afford_assist REQUIRED)
afford_pipeline_component(afford_activity_component CLASS afford_components::Activity
  SOURCES src/activity_component.cpp
  LIBRARIES afford_assist::afford_assist afford_dataset::afford_dataset)

# --- planner ---------------------------------------------------------------------------------
# afford_components::Planner: labels + activity -> assist (afford_planning's decision).
find_package(afford_planning REQUIRED)
list(APPEND AFFORD_PACKAGE_DEPENDS afford_planning)
afford_pipeline_component(afford_planner_component CLASS afford_components::Planner
  SOURCES src/planner_component.cpp LIBRARIES afford_planning::afford_planning)

# --- perception ------------------------------------------------------------------------------
# afford_components::Perception: RGB-D + skeleton -> object tracks (afford_perception's Perceiver).
find_package(afford_perception REQUIRED)
find_package(vision_msgs REQUIRED)
list(APPEND AFFORD_PACKAGE_DEPENDS afford_perception vision_msgs)
# Images -> RgbdFrame, frame pairing, object slots, ObjectTrackArray / Detection3DArray: no DDS.
afford_library(afford_components_perception_messages SOURCES src/perception_messages.cpp
  LIBRARIES afford_msgs::afford_msgs sensor_msgs::sensor_msgs vision_msgs::vision_msgs
    afford_perception::afford_perception afford_raw::afford_raw)
afford_pipeline_component(afford_perception_component CLASS afford_components::Perception
  SOURCES src/perception.cpp
  LIBRARIES afford_components_perception_messages afford_components_recording_messages
    afford_perception::afford_perception)

# --- tests -----------------------------------------------------------------------------------
# activity (domain 120): loads the component library (dlopen, as a container does).
afford_add_gtest(test_activity_component SOURCES test/test_activity_component.cpp
  LIBRARIES afford_activity_component afford_learning::afford_learning_mrf afford_test_support::data afford_runtime::testing ${CMAKE_DL_LIBS}
    TIMEOUT 120
  DEFINITIONS "AFFORD_ACTIVITY_LIBRARY=\"$<TARGET_FILE:afford_activity_component>\"")
# streaming (feature source + labeling): DDS domains 110-119.
afford_add_gtest(test_segment_messages SOURCES test/test_segment_messages.cpp
  LIBRARIES afford_components_segment_messages afford_learning::afford_learning_mrf afford_test_support::data)
afford_add_gtest(test_streamed_labeling SOURCES test/test_streamed_labeling.cpp
  LIBRARIES afford_feature_source_component afford_labeling_component afford_components_segment_messages
    afford_learning::afford_learning_mrf TIMEOUT 600)
afford_add_gtest(test_feature_source SOURCES test/test_feature_source.cpp
  LIBRARIES afford_feature_source_component afford_components_segment_messages TIMEOUT 120)
afford_add_gtest(test_labeling_faults SOURCES test/test_labeling_faults.cpp
  LIBRARIES afford_labeling_component afford_components_segment_messages
    afford_learning::afford_learning_mrf afford_test_support::data TIMEOUT 120)
# Planner: real DDS on domain 130 (the component loaded with dlopen, as a container does).
afford_add_gtest(test_planner_component SOURCES test/test_planner_component.cpp
  LIBRARIES afford_composition::afford_composition afford_lifecycle::afford_lifecycle
    afford_msgs::afford_msgs afford_dataset::afford_dataset ${CMAKE_DL_LIBS} TIMEOUT 120
  DEFINITIONS AFFORD_PLANNER_LIBRARY="$<TARGET_FILE:afford_planner_component>")
afford_add_gtest(test_planner_ids SOURCES test/test_planner_ids.cpp
  LIBRARIES afford_planning::afford_planning afford_msgs::afford_msgs)
# rgbd (recording source, segmentation, features): DDS domains 150-159, 170.
find_package(afford_simulator REQUIRED)
afford_add_gtest(test_recording_source SOURCES test/test_recording_source.cpp
  LIBRARIES afford_recording_source_component afford_components_recording_messages
    afford_simulator::afford_simulator TIMEOUT 120)
afford_add_gtest(test_segmentation SOURCES test/test_segmentation.cpp
  LIBRARIES afford_recording_source_component afford_segmentation_component
    afford_components_recording_messages afford_simulator::afford_simulator TIMEOUT 300)
afford_add_gtest(test_features SOURCES test/test_features.cpp
  LIBRARIES afford_recording_source_component afford_segmentation_component afford_features_component
    afford_components_recording_messages afford_components_segment_messages
    afford_learning::afford_learning_mrf afford_simulator::afford_simulator TIMEOUT 300)

# perception (domains 200-209).
afford_add_gtest(test_perception_messages SOURCES test/test_perception_messages.cpp
  LIBRARIES afford_components_perception_messages afford_components_recording_messages)
afford_add_gtest(test_perception_component SOURCES test/test_perception_component.cpp
  LIBRARIES afford_perception_component afford_recording_source_component afford_segmentation_component
    afford_features_component afford_labeling_component afford_components_recording_messages
    afford_components_segment_messages afford_learning::afford_learning_mrf
    afford_simulator::afford_simulator TIMEOUT 600)

afford_install_package()
