cmake_minimum_required(VERSION 3.16)
project(geometry_msgs CXX)
find_package(afford_cmake REQUIRED)
afford_interfaces(
  IDLS msg/Point.idl msg/Vector3.idl msg/Quaternion.idl msg/Pose.idl msg/Transform.idl
       msg/TransformStamped.idl msg/PoseWithCovariance.idl
  DEPENDS std_msgs builtin_interfaces)
