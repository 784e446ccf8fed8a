cmake_minimum_required(VERSION 3.16)
project(sensor_msgs CXX)
find_package(afford_cmake REQUIRED)
afford_interfaces(
  IDLS msg/Image.idl msg/RegionOfInterest.idl msg/CameraInfo.idl msg/PointField.idl
       msg/PointCloud2.idl
  DEPENDS std_msgs builtin_interfaces)
