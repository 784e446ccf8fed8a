# Entry point: find_package(afford_cmake REQUIRED) in every afford package.
include("${CMAKE_CURRENT_LIST_DIR}/afford_package.cmake")
include("${CMAKE_CURRENT_LIST_DIR}/afford_interfaces.cmake")
