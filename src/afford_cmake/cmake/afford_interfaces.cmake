# IDL interface packages, generated at build time with fastddsgen -typeros2 so that DDS type
# names are ROS 2's (`pkg::msg::dds_::Type_`). An interface package's CMakeLists.txt reads:
#
#   project(sensor_msgs CXX)
#   find_package(afford_cmake REQUIRED)
#   afford_interfaces(IDLS msg/Image.idl msg/PointField.idl DEPENDS std_msgs
#                     [INCLUDE_DIRS include])   # hand-written headers installed beside the types
#
# It builds the shared library target `sensor_msgs` (exported as sensor_msgs::sensor_msgs) with
# the generated types and their PubSubTypes, installs the headers as
# <sensor_msgs/msg/Image.h> / <sensor_msgs/msg/ImagePubSubTypes.h> and the IDL files under
# share/sensor_msgs/msg so that packages depending on it can #include them.

find_program(AFFORD_FASTDDSGEN fastddsgen REQUIRED)

function(afford_interfaces)
  cmake_parse_arguments(_AI "" "" "IDLS;DEPENDS;INCLUDE_DIRS" ${ARGN})
  afford_package(DEPENDS fastcdr fastrtps ${_AI_DEPENDS})
  set(_pkg ${PROJECT_NAME})
  set(_idl_root "${CMAKE_CURRENT_BINARY_DIR}/idl")     # <root>/<pkg>/msg/X.idl
  set(_gen_root "${CMAKE_CURRENT_BINARY_DIR}/include") # <root>/<pkg>/msg/X.h

  # Include paths for fastddsgen: our own IDL copy, then the installed IDL roots of every
  # dependency and of theirs (<pkg>_IDL_DIRS is transitive, see the config written below).
  set(_includes -I "${_idl_root}")
  set(_idl_dirs)
  foreach(_dep IN LISTS _AI_DEPENDS)
    list(APPEND _idl_dirs ${${_dep}_IDL_DIRS})
  endforeach()
  list(REMOVE_DUPLICATES _idl_dirs)
  foreach(_dir IN LISTS _idl_dirs)
    list(APPEND _includes -I "${_dir}")
  endforeach()

  set(_sources)
  set(_headers)
  foreach(_idl IN LISTS _AI_IDLS)
    get_filename_component(_name "${_idl}" NAME_WE)
    get_filename_component(_sub "${_idl}" DIRECTORY)          # msg or srv
    configure_file("${CMAKE_CURRENT_SOURCE_DIR}/${_idl}" "${_idl_root}/${_pkg}/${_idl}" COPYONLY)
    # fastddsgen also writes the types an IDL includes; generate in a scratch folder and keep
    # only this IDL's own four files, so each type is compiled once, in its own package.
    set(_tmp "${CMAKE_CURRENT_BINARY_DIR}/fastddsgen/${_sub}/${_name}")
    set(_out "${_gen_root}/${_pkg}/${_sub}")
    set(_files "${_out}/${_name}.h" "${_out}/${_name}.cxx"
               "${_out}/${_name}PubSubTypes.h" "${_out}/${_name}PubSubTypes.cxx")
    add_custom_command(
      OUTPUT ${_files}
      COMMAND ${CMAKE_COMMAND} -E make_directory "${_tmp}" "${_out}"
      COMMAND ${AFFORD_FASTDDSGEN} -typeros2 -replace ${_includes} -d "${_tmp}"
              "${_idl_root}/${_pkg}/${_idl}" > "${_tmp}/fastddsgen.log"
      COMMAND ${CMAKE_COMMAND} -E copy "${_tmp}/${_name}.h" "${_tmp}/${_name}.cxx"
              "${_tmp}/${_name}PubSubTypes.h" "${_tmp}/${_name}PubSubTypes.cxx" "${_out}"
      DEPENDS "${_idl_root}/${_pkg}/${_idl}"
      COMMENT "fastddsgen -typeros2 ${_pkg}/${_idl}"
      VERBATIM)
    list(APPEND _sources "${_out}/${_name}.cxx" "${_out}/${_name}PubSubTypes.cxx")
    list(APPEND _headers "${_out}/${_name}.h" "${_out}/${_name}PubSubTypes.h")
    install(FILES "${CMAKE_CURRENT_SOURCE_DIR}/${_idl}" DESTINATION share/${_pkg}/${_sub})
    install(FILES "${_out}/${_name}.h" "${_out}/${_name}PubSubTypes.h"
            DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/${_pkg}/${_sub})
  endforeach()

  add_library(${_pkg} SHARED ${_sources})
  add_library(${_pkg}::${_pkg} ALIAS ${_pkg})
  # The generated sources include their own header as "X.h" and dependencies as "pkg/msg/X.h".
  target_include_directories(${_pkg} PUBLIC
    $<BUILD_INTERFACE:${_gen_root}>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  set(_dep_targets)
  foreach(_dep IN LISTS _AI_DEPENDS)
    list(APPEND _dep_targets ${_dep}::${_dep})
  endforeach()
  target_link_libraries(${_pkg} PUBLIC fastcdr fastrtps ${_dep_targets})
  foreach(_dir IN LISTS _AI_INCLUDE_DIRS)
    target_include_directories(${_pkg} PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/${_dir}>)
    install(DIRECTORY ${_dir}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  endforeach()
  # Generated code is not ours to fix: no warnings flags on it.
  install(TARGETS ${_pkg} EXPORT ${_pkg}Targets LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  set_property(GLOBAL APPEND PROPERTY AFFORD_${_pkg}_EXPORTED ${_pkg})
  # Dependent interface packages find our IDL files, and our dependencies', through
  # <pkg>_IDL_DIRS (our dependencies' configs have run by then: find_dependency comes first).
  set(AFFORD_PACKAGE_EXTRA_CONFIG
    "get_filename_component(${_pkg}_IDL_DIR \"\${CMAKE_CURRENT_LIST_DIR}/../..\" ABSOLUTE)\nset(${_pkg}_IDL_DIRS \"\${${_pkg}_IDL_DIR}\")")
  foreach(_dep IN LISTS _AI_DEPENDS)
    string(APPEND AFFORD_PACKAGE_EXTRA_CONFIG "\nlist(APPEND ${_pkg}_IDL_DIRS \${${_dep}_IDL_DIRS})")
  endforeach()
  set(AFFORD_PACKAGE_EXTRA_CONFIG "${AFFORD_PACKAGE_EXTRA_CONFIG}" PARENT_SCOPE)
  afford_install_package()
endfunction()
