cmake_minimum_required(VERSION 3.16)
project(std_srvs CXX)
find_package(afford_cmake REQUIRED)
afford_interfaces(IDLS srv/Trigger.idl)
