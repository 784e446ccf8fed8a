cmake_minimum_required(VERSION 3.16)
project(afford_planning VERSION 0.1.0 LANGUAGES CXX)
find_package(afford_cmake REQUIRED)
# The assistive planning stage (paper "Robotic Applications"), plain C++ without DDS:
#   afford_planning             tasks, affordance memory and constraints, the decision to act
#   afford_planning_evaluation  the "Using Affordances" table reproduced on CAD-120 (needs models)
afford_package(DEPENDS afford_dataset)

afford_library(afford_planning
  SOURCES src/tasks.cpp src/affordance_memory.cpp src/planner.cpp
  LIBRARIES afford_dataset::afford_dataset)

afford_add_gtest(test_afford_planning
  SOURCES test/test_tasks.cpp test/test_affordance_memory.cpp test/test_planner.cpp
  LIBRARIES afford_planning)

afford_install_package()
