cmake_minimum_required(VERSION 3.16)
project(rmw_dds_common CXX)
find_package(afford_cmake REQUIRED)
afford_interfaces(IDLS msg/Gid.idl msg/NodeEntitiesInfo.idl msg/ParticipantEntitiesInfo.idl)
