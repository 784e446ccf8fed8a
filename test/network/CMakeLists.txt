cmake_minimum_required(VERSION 3.16)
project(afford_network_tests CXX C)
find_package(afford_cmake REQUIRED)
afford_package(DEPENDS std_msgs builtin_interfaces)
find_package(CycloneDDS REQUIRED)
# The installed `afford` binary of afford_tools (a package without exported targets); it runs
# `afford launch` with the components of afford_composition and afford_lifecycle.
find_package(afford_tools REQUIRED)
find_program(AFFORD_BIN afford HINTS "${afford_tools_DIR}/../../../bin" NO_DEFAULT_PATH REQUIRED)
get_filename_component(_repo "${CMAKE_CURRENT_SOURCE_DIR}/../.." ABSOLUTE)

# The other robot's independent vendor: a Cyclone DDS reader of std_msgs/String, its types made
# by idlc from Cyclone-flavoured copies of the installed IDL (test/interop's approach and script).
set(_cyc_root "${CMAKE_CURRENT_BINARY_DIR}/cyclone_idl")
set(_cyc_idls)
foreach(_pair "std_msgs;msg/String")
  list(GET _pair 0 _pkg)
  list(GET _pair 1 _rel)
  set(_in "${${_pkg}_IDL_DIR}/${_pkg}/${_rel}.idl")
  set(_out "${_cyc_root}/cyclone/${_pkg}/${_rel}.idl")
  # idlc_generate needs the file at configure time; rewritten again when the IDL changes.
  execute_process(COMMAND ${CMAKE_COMMAND} -DIN=${_in} -DOUT=${_out}
    -P "${_repo}/test/interop/cmake/cyclone_idl.cmake")
  add_custom_command(OUTPUT "${_out}"
    COMMAND ${CMAKE_COMMAND} -DIN=${_in} -DOUT=${_out} -P "${_repo}/test/interop/cmake/cyclone_idl.cmake"
    DEPENDS "${_in}" "${_repo}/test/interop/cmake/cyclone_idl.cmake")
  list(APPEND _cyc_idls "${_out}")
endforeach()
add_custom_target(network_cyclone_idl_copies DEPENDS ${_cyc_idls})
idlc_generate(TARGET network_cyclone_types FILES ${_cyc_idls} INCLUDES "${_cyc_root}" BASE_DIR "${_cyc_root}"
  DEFAULT_EXTENSIBILITY final)
add_dependencies(network_cyclone_types network_cyclone_idl_copies)
afford_executable(cyclone_string_reader NO_INSTALL SOURCES test/cyclone_string_reader.cpp
  LIBRARIES network_cyclone_types CycloneDDS::ddsc)

# Domains 100 (network profile), 101 (default profile), 102 (static peers), 220 (the assistive
# pipeline on one host, its summary on both), inside namespaces of their own. The pipeline case
# trains its small model once into this build folder.
afford_add_gtest(test_two_hosts SOURCES test/test_two_hosts.cpp test/test_pipeline_two_hosts.cpp TIMEOUT 420
  DEFINITIONS "AFFORD_BIN=\"${AFFORD_BIN}\"" "AFFORD_REPO_ROOT=\"${_repo}\""
    "CYCLONE_READER_BIN=\"$<TARGET_FILE:cyclone_string_reader>\""
    "AFFORD_TEST_MODEL_DIR=\"${CMAKE_CURRENT_BINARY_DIR}\"")
if(TARGET test_two_hosts)
  add_dependencies(test_two_hosts cyclone_string_reader)
endif()
afford_install_package()
