cmake_minimum_required(VERSION 3.16)
project(rcl_interfaces CXX)
find_package(afford_cmake REQUIRED)
afford_interfaces(
  IDLS msg/ParameterType.idl msg/ParameterValue.idl msg/Parameter.idl msg/FloatingPointRange.idl
       msg/IntegerRange.idl msg/ParameterDescriptor.idl msg/ParameterEvent.idl
       msg/SetParametersResult.idl msg/Log.idl msg/ListParametersResult.idl
       srv/GetParameters.idl srv/SetParameters.idl srv/SetParametersAtomically.idl
       srv/ListParameters.idl srv/DescribeParameters.idl srv/GetParameterTypes.idl
  DEPENDS builtin_interfaces)
