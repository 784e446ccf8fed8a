cmake_minimum_required(VERSION 3.16)
project(nav2_msgs CXX)
find_package(afford_cmake REQUIRED)
afford_interfaces(IDLS srv/ManageLifecycleNodes.idl)
