# afford_register_components(<library target> <pkg::Class>...)
# Lists the classes a component library registers (AFFORD_COMPONENT_REGISTER_NODE) in the
# component index: installs share/ament_index/resource_index/afford_components/${PROJECT_NAME}
# with one line per class, "pkg::Class;lib/lib<target>.so" (as rclcpp_components_register_nodes
# does for the ament resource `rclcpp_components`). Call it once per library; the lines of all
# calls of a package go into one file.
function(afford_register_components target)
  set(_file "${CMAKE_BINARY_DIR}/afford_components/${PROJECT_NAME}")
  get_property(_started GLOBAL PROPERTY AFFORD_COMPONENTS_${PROJECT_NAME}_STARTED)
  if(NOT _started)
    file(WRITE "${_file}" "")
    set_property(GLOBAL PROPERTY AFFORD_COMPONENTS_${PROJECT_NAME}_STARTED TRUE)
    install(FILES "${_file}" DESTINATION share/ament_index/resource_index/afford_components)
  endif()
  foreach(_class IN LISTS ARGN)
    file(APPEND "${_file}" "${_class};lib/lib${target}.so\n")
  endforeach()
endfunction()
