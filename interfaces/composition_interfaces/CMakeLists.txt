cmake_minimum_required(VERSION 3.16)
project(composition_interfaces CXX)
find_package(afford_cmake REQUIRED)
afford_interfaces(IDLS srv/LoadNode.idl srv/UnloadNode.idl srv/ListNodes.idl
                  DEPENDS rcl_interfaces builtin_interfaces)
