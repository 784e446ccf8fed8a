cmake_minimum_required(VERSION 3.16)
project(afford_tools VERSION 0.1.0 LANGUAGES CXX)
find_package(afford_cmake REQUIRED)
afford_package(DEPENDS CLI11 afford_files afford_dataset afford_learning afford_evaluation afford_simulator afford_segmentation afford_features afford_perception afford_inference afford_runtime
  afford_introspection afford_lifecycle afford_composition afford_launch afford_msgs std_msgs sensor_msgs afford_assist afford_planning afford_bag afford_bag_transport)

find_package(PkgConfig REQUIRED)
pkg_check_modules(MATIO REQUIRED IMPORTED_TARGET matio)

# Each verb lives in src/verbs/<verb>.cpp and registers itself (verb_registry.hpp); a package
# that brings a verb adds its source and its library here.
set(AFFORD_VERB_SOURCES
  src/verbs/evaluate.cpp
  src/verbs/train.cpp
  src/verbs/label.cpp
  src/verbs/bench_features.cpp
  src/verbs/featurize.cpp
  src/verbs/segment.cpp
  src/verbs/simulate.cpp
  src/verbs/dataset.cpp
  src/verbs/version.cpp
  src/verbs/launch.cpp
  src/verbs/lifecycle.cpp
  src/verbs/component.cpp
  src/verbs/bench.cpp
  src/verbs/bench_inference.cpp
  src/verbs/bench_runtime.cpp
  src/verbs/bench_mat.cpp
  src/verbs/bench_evaluate.cpp
  src/verbs/bench_bringup.cpp
  src/verbs/bench_soak.cpp
  src/verbs/topic.cpp
  src/verbs/service.cpp
  src/verbs/param.cpp
  src/verbs/node.cpp
  src/verbs/assist_report.cpp
  src/verbs/bench_pipeline.cpp
  src/verbs/bench_pipeline_rgbd.cpp
  src/verbs/plan_eval.cpp
  src/verbs/train_detector.cpp
  src/verbs/perceive.cpp
  src/verbs/perception_eval.cpp
  src/verbs/bench_perception.cpp
  src/verbs/bag.cpp
  src/verbs/bag_record_play.cpp
  src/verbs/bench_bag.cpp
)
set(AFFORD_VERB_LIBRARIES
  afford_lifecycle::afford_lifecycle
  afford_composition::afford_composition
  afford_launch::afford_launch
  afford_introspection::afford_introspection
  afford_runtime::afford_runtime
  afford_runtime::afford_runtime_bench
  afford_evaluation::afford_evaluation
  afford_learning::afford_learning_mrf
  afford_features::afford_features
  afford_perception::afford_perception
  afford_segmentation::afford_segmentation
  afford_simulator::afford_simulator
  afford_dataset::afford_dataset
  afford_inference::afford_inference
  afford_assist::afford_assist
  afford_msgs::afford_msgs
  std_msgs::std_msgs
  sensor_msgs::sensor_msgs
  afford_planning::afford_planning_evaluation
  PkgConfig::MATIO   # bench mat: libmatio alone is its baseline
  afford_bag::afford_bag
  afford_bag_transport::afford_bag_transport
  afford_bag_transport::afford_bag_transport_bench
)

afford_executable(afford UNITY
  SOURCES src/main.cpp src/verb_registry.cpp ${AFFORD_VERB_SOURCES}
  LIBRARIES CLI11::CLI11 afford_files::afford_files ${AFFORD_VERB_LIBRARIES})
target_include_directories(afford PRIVATE src)
target_compile_definitions(afford PRIVATE AFFORD_VERSION="${PROJECT_VERSION}")

# test_bag_verbs.cpp: bag play / record processes driven by `afford service call` (domain 214).
afford_add_gtest(test_afford_cli SOURCES test/test_cli.cpp test/test_bag_verbs.cpp
  LIBRARIES afford_bag::afford_bag TIMEOUT 120
  DEFINITIONS "AFFORD_BIN=\"$<TARGET_FILE:afford>\""
    "AFFORD_INTERFACES_DIR=\"${CMAKE_CURRENT_SOURCE_DIR}/../../interfaces\"")
afford_add_gtest(test_afford_dataset_verb SOURCES test/test_dataset_verb.cpp
  DEFINITIONS "AFFORD_BIN=\"$<TARGET_FILE:afford>\"")
afford_add_gtest(test_afford_learning_verbs SOURCES test/test_learning_verbs.cpp
  LIBRARIES afford_learning::afford_learning_mrf
  DEFINITIONS "AFFORD_BIN=\"$<TARGET_FILE:afford>\"")
afford_add_gtest(test_afford_plan_eval_verb SOURCES test/test_plan_eval_verb.cpp
  LIBRARIES afford_learning::afford_learning_mrf afford_dataset::afford_dataset
  DEFINITIONS "AFFORD_BIN=\"$<TARGET_FILE:afford>\"")
afford_install_package()
