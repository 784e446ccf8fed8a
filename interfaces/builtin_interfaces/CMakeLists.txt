cmake_minimum_required(VERSION 3.16)
project(builtin_interfaces CXX)
find_package(afford_cmake REQUIRED)
afford_interfaces(IDLS msg/Time.idl msg/Duration.idl)
