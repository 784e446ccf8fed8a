cmake_minimum_required(VERSION 3.16)
project(afford_learning VERSION 0.1.0 LANGUAGES CXX)
find_package(afford_cmake REQUIRED)
afford_package(DEPENDS Threads afford_files afford_dataset afford_mrf afford_inference)

# The generic learner: knows only the StructuredProblem interface.
afford_library(afford_learning
  SOURCES src/parallel.cpp src/working_set_qp.cpp src/cutting_plane.cpp src/block_coordinate_fw.cpp
          src/multiclass.cpp
  LIBRARIES Threads::Threads afford_mrf::afford_sparse_vector)

# The CAD-120 side: the MRF as a learning problem, model files, the high-level activity SVM.
afford_library(afford_learning_mrf
  SOURCES src/mrf_problem.cpp src/model_file.cpp src/activity_classifier.cpp src/model_training.cpp
          src/node_classifier.cpp src/training_options.cpp src/cross_subject.cpp
          src/model_folder.cpp src/segmentation_combination.cpp
  LIBRARIES afford_learning afford_mrf::afford_mrf afford_inference::afford_inference
            afford_dataset::afford_dataset
  PRIVATE_LIBRARIES afford_files::afford_files)

afford_add_gtest(test_afford_learning
  SOURCES test/test_working_set_qp.cpp test/test_cutting_plane.cpp test/test_block_coordinate_fw.cpp
  LIBRARIES afford_learning)
afford_add_gtest(test_afford_learning_mrf
  SOURCES test/test_model_file.cpp test/test_activity_classifier.cpp test/test_mrf_problem.cpp
          test/test_model_folder.cpp test/test_segmentation_combination.cpp
  LIBRARIES afford_learning_mrf afford_test_support::data)
afford_install_package()
