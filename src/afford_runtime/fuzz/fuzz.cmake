# afford_runtime's harness (tools/fuzz/CMakeLists.txt): ROS 2 parameter files. Only the parameter
# sources are compiled: they know nothing of DDS.
afford_fuzz_library(afford_runtime SOURCES src/parameter.cpp src/parameter_yaml.cpp
  LIBRARIES yaml-cpp)
afford_fuzz_harness(fuzz_parameter_yaml LIBRARIES fuzz_afford_runtime DICT fuzz/fuzz_parameter_yaml.dict)

# Every generated type of interfaces/ (fastddsgen's C++ in colcon's build folder, compiled here
# with the sanitizers) behind the runtime's SafeType, as subscriptions deserialize them.
# cdr_types.inc lists them (AFFORD_FUZZ_TYPE(pkg, sub, Type) lines), one per PubSubType class;
# cdr_headers.inc includes their PubSubTypes headers.
set(_cdr_sources)
set(_cdr_includes)
set(_cdr_list "")
file(GLOB _interface_dirs LIST_DIRECTORIES true "${AFFORD_ROOT}/interfaces/*")
foreach(_dir IN LISTS _interface_dirs)
  get_filename_component(_pkg "${_dir}" NAME)
  set(_gen "${AFFORD_COLCON_BUILD}/${_pkg}/include")
  if(NOT IS_DIRECTORY "${_dir}" OR NOT EXISTS "${_dir}/package.xml")
    continue()
  endif()
  if(NOT IS_DIRECTORY "${_gen}/${_pkg}")
    message(FATAL_ERROR "no generated code of ${_pkg} in ${_gen}: build the workspace with colcon "
      "first, or set AFFORD_COLCON_BUILD (tools/fuzz.sh --colcon-build DIR)")
  endif()
  list(APPEND _cdr_includes "${_gen}")
  file(GLOB _headers "${_gen}/${_pkg}/*/*PubSubTypes.h")
  list(SORT _headers)
  foreach(_h IN LISTS _headers)
    get_filename_component(_sub_dir "${_h}" DIRECTORY)
    get_filename_component(_sub "${_sub_dir}" NAME)
    string(REGEX REPLACE "PubSubTypes\\.h$" "" _base "${_h}")
    list(APPEND _cdr_sources "${_base}.cxx" "${_base}PubSubTypes.cxx")
    file(STRINGS "${_h}" _classes REGEX "class [A-Za-z0-9_]+PubSubType ")
    foreach(_c IN LISTS _classes)
      string(REGEX REPLACE ".*class ([A-Za-z0-9_]+)PubSubType .*" "\\1" _t "${_c}")
      string(APPEND _cdr_list "AFFORD_FUZZ_TYPE(${_pkg}, ${_sub}, ${_t})\n")
    endforeach()
  endforeach()
endforeach()
file(CONFIGURE OUTPUT "${CMAKE_BINARY_DIR}/generated/cdr_types.inc" CONTENT "${_cdr_list}" @ONLY)
file(GLOB _cdr_includes_h RELATIVE "${AFFORD_COLCON_BUILD}" "${AFFORD_COLCON_BUILD}/*/include/*/*/*PubSubTypes.h")
set(_inc "")
foreach(_h IN LISTS _cdr_includes_h)
  string(REGEX REPLACE "^[^/]+/include/" "" _h "${_h}")
  string(APPEND _inc "#include \"${_h}\"\n")
endforeach()
file(CONFIGURE OUTPUT "${CMAKE_BINARY_DIR}/generated/cdr_headers.inc" CONTENT "${_inc}" @ONLY)

find_package(fastcdr REQUIRED)
find_package(fastrtps REQUIRED)
add_library(fuzz_interfaces STATIC ${_cdr_sources} "${AFFORD_ROOT}/src/afford_runtime/src/safe_type.cpp")
# Generated code in batches, as afford_interfaces.cmake compiles it.
set_target_properties(fuzz_interfaces PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 24)
set_source_files_properties("${AFFORD_ROOT}/src/afford_runtime/src/safe_type.cpp"
  PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
target_include_directories(fuzz_interfaces PUBLIC ${_cdr_includes} "${CMAKE_BINARY_DIR}/generated")
target_link_libraries(fuzz_interfaces PUBLIC fastrtps fastcdr)
afford_fuzz_harness(fuzz_cdr_types LIBRARIES fuzz_interfaces)
