cmake_minimum_required(VERSION 3.16)
project(afford_composition VERSION 0.1.0 LANGUAGES CXX)
find_package(afford_cmake REQUIRED)
afford_package(DEPENDS afford_runtime afford_lifecycle composition_interfaces rcl_interfaces std_msgs sensor_msgs)
include(cmake/afford_composition_register.cmake)

afford_library(afford_composition
  SOURCES src/component_registry.cpp src/component_index.cpp src/component_manager.cpp
    src/memory_keeper.cpp
  LIBRARIES afford_runtime::afford_runtime composition_interfaces::composition_interfaces
    rcl_interfaces::rcl_interfaces
  PRIVATE_LIBRARIES ${CMAKE_DL_LIBS})

afford_executable(afford_component_container SOURCES src/component_container_main.cpp
  LIBRARIES afford_composition)

# The lifecycle manager (afford_lifecycle) as a loadable component. It lives here, not in
# afford_lifecycle, because afford_composition depends on afford_lifecycle and the registry
# (AFFORD_COMPONENT_REGISTER_NODE) is ours; afford_lifecycle_manager, the executable, is unchanged.
afford_library(afford_lifecycle_manager_component SOURCES src/lifecycle_manager_component.cpp
  LIBRARIES afford_composition afford_lifecycle::afford_lifecycle)
afford_register_components(afford_lifecycle_manager_component afford::lifecycle::LifecycleManager)

# The example components, one library each (the tests load two shared libraries).
foreach(_ex talker listener)
  afford_library(afford_example_${_ex} SOURCES examples/${_ex}_component.cpp
    LIBRARIES afford_composition afford_lifecycle::afford_lifecycle std_msgs::std_msgs)
endforeach()
afford_register_components(afford_example_talker afford_composition::Talker)
afford_register_components(afford_example_listener afford_composition::Listener afford_composition::Throwing)
# The image relay `afford bench soak` streams RGB-D through.
afford_library(afford_example_relay SOURCES examples/relay_component.cpp
  LIBRARIES afford_composition afford_lifecycle::afford_lifecycle sensor_msgs::sensor_msgs)
afford_register_components(afford_example_relay afford_composition::ImageRelay)

# Other packages: find_package(afford_composition) gives afford_register_components().
install(FILES cmake/afford_composition_register.cmake DESTINATION share/${PROJECT_NAME}/cmake)
set(AFFORD_PACKAGE_EXTRA_CONFIG "include(\"\${CMAKE_CURRENT_LIST_DIR}/afford_composition_register.cmake\")")

# Domain 72. The index is read from the install prefix (colcon installs before it tests).
afford_add_gtest(test_composition_container SOURCES test/test_container.cpp
  LIBRARIES afford_composition afford_lifecycle::afford_lifecycle std_msgs::std_msgs TIMEOUT 90
  DEFINITIONS AFFORD_COMPONENT_PREFIX="${CMAKE_INSTALL_PREFIX}")

afford_add_gtest(test_composition_memory_keeper SOURCES test/test_memory_keeper.cpp
  LIBRARIES afford_composition TIMEOUT 60
  DEFINITIONS AFFORD_CONTAINER_BIN="$<TARGET_FILE:afford_component_container>")

afford_install_package()
