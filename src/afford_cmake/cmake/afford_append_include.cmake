# cmake -DHEADER=<file> -DINCLUDE=<name> -P afford_append_include.cmake
# Appends `#include "<name>"` to a freshly generated header (afford_interfaces: a type's header
# includes its afford_runtime registration).
if(NOT HEADER OR NOT INCLUDE)
  message(FATAL_ERROR "afford_append_include.cmake: HEADER and INCLUDE are required")
endif()
file(APPEND "${HEADER}" "\n// Added by afford_interfaces: the type's afford_runtime registration.\n#include \"${INCLUDE}\"\n")
