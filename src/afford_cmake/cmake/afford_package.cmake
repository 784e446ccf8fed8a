# The shared shape of an afford package. A package's CMakeLists.txt reads:
#
#   project(afford_thing CXX)
#   find_package(afford_cmake REQUIRED)
#   afford_package(DEPENDS afford_dataset Eigen3)     # find_package()s them, once
#   afford_library(afford_thing SOURCES src/a.cpp LIBRARIES afford_dataset::afford_dataset)
#   afford_executable(afford_thing_tool SOURCES ... LIBRARIES ...)
#   afford_add_gtest(test_thing SOURCES test/test_thing.cpp LIBRARIES afford_thing)
#   afford_install_package()                          # Config file + exported targets
#
# Other packages then find_package(afford_thing) and link afford_thing::afford_thing.

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
# Here, at file level, so that its script path variable lives in the calling directory's scope
# (included from a function, gtest_discover_tests would run an empty script and find no tests).
include(GoogleTest)

set(_AFFORD_CMAKE_DIR "${CMAKE_CURRENT_LIST_DIR}")

macro(afford_package)
  cmake_parse_arguments(_AP "" "" "DEPENDS" ${ARGN})
  if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
  endif()
  if(NOT CMAKE_CXX_STANDARD)
    set(CMAKE_CXX_STANDARD 17)
  endif()
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  set(CMAKE_CXX_EXTENSIONS OFF)
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
  # Installed binaries find our libraries in colcon's per-package prefixes without a sourced
  # setup file (the RPATH keeps the directories they were linked against).
  set(CMAKE_INSTALL_RPATH_USE_LINK_PATH ON)
  list(APPEND CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
  option(AFFORD_WARNINGS "Build with -Wall -Wextra" ON)
  # Build time: CI compiles the whole workspace from scratch on 2 cores, and most of a small
  # source file's cost is parsing the heavy headers it includes (Fast DDS, Eigen, CLI11) and
  # compiling the inline code they bring. A unity build compiles a target's sources in batches
  # (one translation unit per AFFORD_UNITY_BATCH_SIZE files), so those are parsed once a batch.
  # Generated interface code always is (afford_interfaces.cmake); a library or executable of ours
  # opts in with UNITY (afford_library, afford_executable): the sources of one batch share a
  # translation unit, so their file-local names (anonymous namespaces, static functions,
  # namespace aliases, `using namespace`) must not clash. -DAFFORD_UNITY_BUILD=OFF turns it off.
  # Tests (afford_add_gtest) are never batched.
  option(AFFORD_UNITY_BUILD "Compile interface code and UNITY targets in unity batches" ON)
  set(AFFORD_UNITY_BATCH_SIZE 8 CACHE STRING "Source files per unity translation unit")
  set(AFFORD_INTERFACES_UNITY_BATCH_SIZE 24 CACHE STRING
    "Generated interface source files per unity translation unit (3 per type)")
  option(AFFORD_PRECOMPILED_HEADERS "Precompile the headers every test of a package parses" ON)
  set(AFFORD_PACKAGE_DEPENDS ${_AP_DEPENDS})
  foreach(_dep IN LISTS _AP_DEPENDS)
    find_package(${_dep} REQUIRED)
  endforeach()
  if(BUILD_TESTING OR NOT DEFINED BUILD_TESTING)
    enable_testing()
    find_package(GTest REQUIRED)
    # Every test links afford_test_support::core (afford_add_gtest); the package itself is the
    # one that defines it.
    if(NOT PROJECT_NAME STREQUAL "afford_test_support")
      find_package(afford_test_support QUIET)
    endif()
  endif()
endmacro()

# Warnings for our own code (never for generated code, see afford_interfaces.cmake).
function(afford_target_warnings target)
  if(AFFORD_WARNINGS)
    target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
  endif()
endfunction()

# Compiles the target's sources in unity batches (see afford_package).
function(afford_target_unity target)
  set_target_properties(${target} PROPERTIES UNITY_BUILD ${AFFORD_UNITY_BUILD}
    UNITY_BUILD_BATCH_SIZE ${AFFORD_UNITY_BATCH_SIZE})
endfunction()

function(afford_library name)
  cmake_parse_arguments(_AL "UNITY" "" "SOURCES;LIBRARIES;PRIVATE_LIBRARIES" ${ARGN})
  add_library(${name} SHARED ${_AL_SOURCES})
  if(_AL_UNITY)
    afford_target_unity(${name})
  endif()
  add_library(${PROJECT_NAME}::${name} ALIAS ${name})
  target_include_directories(${name} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(${name} PUBLIC ${_AL_LIBRARIES} PRIVATE ${_AL_PRIVATE_LIBRARIES})
  afford_target_warnings(${name})
  install(TARGETS ${name} EXPORT ${PROJECT_NAME}Targets
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/include")
    install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  endif()
  set_property(GLOBAL APPEND PROPERTY AFFORD_${PROJECT_NAME}_EXPORTED ${name})
endfunction()

function(afford_executable name)
  cmake_parse_arguments(_AE "NO_INSTALL;UNITY" "" "SOURCES;LIBRARIES" ${ARGN})
  add_executable(${name} ${_AE_SOURCES})
  if(_AE_UNITY)
    afford_target_unity(${name})
  endif()
  target_link_libraries(${name} PRIVATE ${_AE_LIBRARIES})
  afford_target_warnings(${name})
  if(NOT _AE_NO_INSTALL)
    install(TARGETS ${name} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  endif()
endfunction()

# ctest's TIMEOUT times $AFFORD_TEST_TIME_SCALE as it is when the package is configured (a number
# >= 1, rounded up; 1 when unset or not such a number): the factor afford_test_support's waits
# take at run time (wait_until.hpp). tools/sanitize.sh sets it for the build and the tests alike,
# so a test whose scaled waits outlast its unscaled ctest limit is not killed by ctest first.
function(_afford_scaled_timeout var)
  set(_scale "$ENV{AFFORD_TEST_TIME_SCALE}")
  if(NOT _scale MATCHES "^([0-9]+)(\\.([0-9]*))?$" OR CMAKE_MATCH_1 LESS 1)
    return()
  endif()
  set(_factor "${CMAKE_MATCH_1}")
  set(_fraction "${CMAKE_MATCH_3}")
  if(_fraction MATCHES "[1-9]")
    math(EXPR _factor "${_factor} + 1")
  endif()
  math(EXPR _scaled "${${var}} * ${_factor}")
  set(${var} ${_scaled} PARENT_SCOPE)
endfunction()

# A GoogleTest binary whose tests ctest discovers one by one, so colcon's summary names them.
# Each links afford_test_support::core (temporary folders, run_command, wait_until, the CAD-120
# skip helper). Tests find the real data through afford_test_support/cad120.hpp
# ($AFFORD_CAD120_DIR at run time, else ../shared/cad120 beside the workspace, compiled in here). DEFINITIONS are added as compile
# definitions (e.g. the path of a binary under test: AFFORD_BIN="$<TARGET_FILE:afford>").
# PROPERTIES are more ctest properties of every discovered test (e.g. FIXTURES_REQUIRED name).
function(afford_add_gtest name)
  cmake_parse_arguments(_AT "" "TIMEOUT" "SOURCES;LIBRARIES;DEFINITIONS;PROPERTIES" ${ARGN})
  if(DEFINED BUILD_TESTING AND NOT BUILD_TESTING)
    return()
  endif()
  if(NOT _AT_TIMEOUT)
    set(_AT_TIMEOUT 300)
  endif()
  _afford_scaled_timeout(_AT_TIMEOUT)
  # Listing the tests runs the binary once at build time: slow under a sanitizer, so scaled too.
  set(_discovery_timeout 60)
  _afford_scaled_timeout(_discovery_timeout)
  add_executable(${name} ${_AT_SOURCES})
  target_link_libraries(${name} PRIVATE ${_AT_LIBRARIES} GTest::gtest GTest::gtest_main GTest::gmock)
  # A package whose tests include its headers lists <test_depend>afford_test_support</test_depend>
  # (so colcon builds it first); one that does not need not.
  if(TARGET afford_test_support::core)
    target_link_libraries(${name} PRIVATE afford_test_support::core)
  endif()
  # colcon's build dirs sit at <ws>/build/<pkg>; the data sits beside the workspace.
  get_filename_component(_data "${CMAKE_BINARY_DIR}/../../../shared/cad120" ABSOLUTE)
  target_compile_definitions(${name} PRIVATE AFFORD_DEFAULT_CAD120_DIR="${_data}" ${_AT_DEFINITIONS})
  afford_target_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT ${_discovery_timeout} PROPERTIES TIMEOUT ${_AT_TIMEOUT} ${_AT_PROPERTIES})
  # The package's tests share one precompiled gtest/gmock header (decided once the directory is
  # read, see _afford_gtest_pch).
  get_property(_tests DIRECTORY PROPERTY AFFORD_GTESTS)
  if(NOT _tests)
    cmake_language(DEFER CALL _afford_gtest_pch)
  endif()
  set_property(DIRECTORY APPEND PROPERTY AFFORD_GTESTS ${name})
endfunction()

# Every test source parses gtest and gmock: among the tests of a directory compiled with the same
# definitions, the first precompiles them and the others reuse its header (GCC refuses a header
# precompiled under other macros, so tests with DEFINITIONS of their own get their own). A test
# alone in its group gains nothing and precompiles nothing.
function(_afford_gtest_pch)
  if(NOT AFFORD_PRECOMPILED_HEADERS)
    return()
  endif()
  get_property(_tests DIRECTORY PROPERTY AFFORD_GTESTS)
  set(_owners)
  foreach(_t IN LISTS _tests)
    get_target_property(_defs ${_t} COMPILE_DEFINITIONS)
    string(MD5 _key "${_defs}")
    if(NOT DEFINED _owner_${_key})
      set(_owner_${_key} ${_t})
      set(_group_${_key} "")
      list(APPEND _owners ${_key})
    else()
      list(APPEND _group_${_key} ${_t})
    endif()
  endforeach()
  foreach(_key IN LISTS _owners)
    if(_group_${_key})
      target_precompile_headers(${_owner_${_key}} PRIVATE <gtest/gtest.h> <gmock/gmock.h>)
      foreach(_t IN LISTS _group_${_key})
        target_precompile_headers(${_t} REUSE_FROM ${_owner_${_key}})
      endforeach()
    endif()
  endforeach()
endfunction()

# Writes <pkg>Config.cmake and the exported targets so other packages find_package() this one.
function(afford_install_package)
  get_property(_targets GLOBAL PROPERTY AFFORD_${PROJECT_NAME}_EXPORTED)
  set(_cfgdir "${CMAKE_INSTALL_DATADIR}/${PROJECT_NAME}/cmake")
  if(_targets)
    install(EXPORT ${PROJECT_NAME}Targets NAMESPACE ${PROJECT_NAME}:: DESTINATION ${_cfgdir})
  else()
    file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/${PROJECT_NAME}Targets.cmake" "# no targets\n")
    install(FILES "${CMAKE_CURRENT_BINARY_DIR}/${PROJECT_NAME}Targets.cmake" DESTINATION ${_cfgdir})
  endif()
  configure_file("${_AFFORD_CMAKE_DIR}/afford_package_config.cmake.in"
    "${CMAKE_CURRENT_BINARY_DIR}/${PROJECT_NAME}Config.cmake" @ONLY)
  install(FILES "${CMAKE_CURRENT_BINARY_DIR}/${PROJECT_NAME}Config.cmake" DESTINATION ${_cfgdir})
endfunction()
