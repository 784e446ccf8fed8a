cmake_minimum_required(VERSION 3.16)
project(vision_msgs CXX)
find_package(afford_cmake REQUIRED)
# ROS 2 Humble's vision_msgs 4.x: the 3-D detection types the perception component publishes
# (Detection3DArray) and what they hold. The 2-D family (Detection2D, BoundingBox2D, Pose2D,
# Point2D), the box arrays, Classification, LabelInfo, VisionClass and VisionInfo are left out:
# nothing publishes them, and each generated type costs three translation units of build time.
afford_interfaces(
  IDLS msg/ObjectHypothesis.idl msg/ObjectHypothesisWithPose.idl msg/BoundingBox3D.idl
       msg/Detection3D.idl msg/Detection3DArray.idl
  DEPENDS geometry_msgs std_msgs builtin_interfaces)
