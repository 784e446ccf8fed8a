cmake_minimum_required(VERSION 3.16)
project(afford_planning VERSION 0.1.0 LANGUAGES CXX)
find_package(afford_cmake REQUIRED)
# The assistive planning stage (paper "Robotic Applications"), plain C++ without DDS:
#   afford_planning             tasks, affordance memory and constraints, the decision to act
#   afford_planning_evaluation  the "Using Affordances" table reproduced on CAD-120 with saved
#                               fold models (needs the learning libraries; the planner does not)
afford_package(DEPENDS afford_dataset afford_mrf afford_inference afford_learning)

afford_library(afford_planning
  SOURCES src/tasks.cpp src/affordance_memory.cpp src/planner.cpp
  LIBRARIES afford_dataset::afford_dataset)

afford_library(afford_planning_evaluation
  SOURCES src/plan_evaluation.cpp src/plan_report.cpp
  LIBRARIES afford_planning afford_learning::afford_learning_mrf afford_mrf::afford_mrf
            afford_dataset::afford_dataset)

afford_add_gtest(test_afford_planning
  SOURCES test/test_tasks.cpp test/test_affordance_memory.cpp test/test_planner.cpp
  LIBRARIES afford_planning)
# Synthetic videos with hand-counted results, and the real annotations and features (skipped
# without ../shared/cad120).
afford_add_gtest(test_plan_evaluation
  SOURCES test/test_plan_evaluation.cpp test/test_plan_evaluation_cad120.cpp
  LIBRARIES afford_planning_evaluation)

afford_install_package()
