// Every type the interface packages generate, for tests that must cover all of them.
// Written from the interfaces/*/msg|srv/*.idl files: add a line here when adding a type.
#pragma once

#include <afford_msgs/msg/ActivityEstimatePubSubTypes.h>
#include <afford_msgs/msg/AssistiveTaskPubSubTypes.h>
#include <afford_msgs/msg/FeatureBitsPubSubTypes.h>
#include <afford_msgs/msg/LabelUpdatePubSubTypes.h>
#include <afford_msgs/msg/LabelsPubSubTypes.h>
#include <afford_msgs/msg/ObjectAffordancePubSubTypes.h>
#include <afford_msgs/msg/ObjectConstraintPubSubTypes.h>
#include <afford_msgs/msg/ObjectDetectionPubSubTypes.h>
#include <afford_msgs/msg/ObjectDetectionArrayPubSubTypes.h>
#include <afford_msgs/msg/ObjectTrackPubSubTypes.h>
#include <afford_msgs/msg/ObjectTrackArrayPubSubTypes.h>
#include <afford_msgs/msg/SegmentFeaturesPubSubTypes.h>
#include <afford_msgs/msg/SegmentLabelsPubSubTypes.h>
#include <afford_msgs/msg/SkeletonPubSubTypes.h>
#include <afford_msgs/msg/TemporalSegmentPubSubTypes.h>
#include <bond/msg/StatusPubSubTypes.h>
#include <builtin_interfaces/msg/DurationPubSubTypes.h>
#include <builtin_interfaces/msg/TimePubSubTypes.h>
#include <composition_interfaces/srv/ListNodesPubSubTypes.h>
#include <composition_interfaces/srv/LoadNodePubSubTypes.h>
#include <composition_interfaces/srv/UnloadNodePubSubTypes.h>
#include <geometry_msgs/msg/PointPubSubTypes.h>
#include <geometry_msgs/msg/PosePubSubTypes.h>
#include <geometry_msgs/msg/PoseWithCovariancePubSubTypes.h>
#include <geometry_msgs/msg/QuaternionPubSubTypes.h>
#include <geometry_msgs/msg/TransformPubSubTypes.h>
#include <geometry_msgs/msg/TransformStampedPubSubTypes.h>
#include <geometry_msgs/msg/Vector3PubSubTypes.h>
#include <lifecycle_msgs/msg/StatePubSubTypes.h>
#include <lifecycle_msgs/msg/TransitionPubSubTypes.h>
#include <lifecycle_msgs/msg/TransitionDescriptionPubSubTypes.h>
#include <lifecycle_msgs/msg/TransitionEventPubSubTypes.h>
#include <lifecycle_msgs/srv/ChangeStatePubSubTypes.h>
#include <lifecycle_msgs/srv/GetAvailableStatesPubSubTypes.h>
#include <lifecycle_msgs/srv/GetAvailableTransitionsPubSubTypes.h>
#include <lifecycle_msgs/srv/GetStatePubSubTypes.h>
#include <nav2_msgs/srv/ManageLifecycleNodesPubSubTypes.h>
#include <rosgraph_msgs/msg/ClockPubSubTypes.h>
#include <rcl_interfaces/msg/FloatingPointRangePubSubTypes.h>
#include <rcl_interfaces/msg/IntegerRangePubSubTypes.h>
#include <rcl_interfaces/msg/ListParametersResultPubSubTypes.h>
#include <rcl_interfaces/msg/LogPubSubTypes.h>
#include <rcl_interfaces/msg/ParameterPubSubTypes.h>
#include <rcl_interfaces/msg/ParameterDescriptorPubSubTypes.h>
#include <rcl_interfaces/msg/ParameterEventPubSubTypes.h>
#include <rcl_interfaces/msg/ParameterTypePubSubTypes.h>
#include <rcl_interfaces/msg/ParameterValuePubSubTypes.h>
#include <rcl_interfaces/msg/SetParametersResultPubSubTypes.h>
#include <rcl_interfaces/srv/DescribeParametersPubSubTypes.h>
#include <rcl_interfaces/srv/GetParameterTypesPubSubTypes.h>
#include <rcl_interfaces/srv/GetParametersPubSubTypes.h>
#include <rcl_interfaces/srv/ListParametersPubSubTypes.h>
#include <rcl_interfaces/srv/SetParametersPubSubTypes.h>
#include <rcl_interfaces/srv/SetParametersAtomicallyPubSubTypes.h>
#include <rmw_dds_common/msg/GidPubSubTypes.h>
#include <rmw_dds_common/msg/NodeEntitiesInfoPubSubTypes.h>
#include <rmw_dds_common/msg/ParticipantEntitiesInfoPubSubTypes.h>
#include <sensor_msgs/msg/CameraInfoPubSubTypes.h>
#include <sensor_msgs/msg/ImagePubSubTypes.h>
#include <sensor_msgs/msg/PointCloud2PubSubTypes.h>
#include <sensor_msgs/msg/PointFieldPubSubTypes.h>
#include <sensor_msgs/msg/RegionOfInterestPubSubTypes.h>
#include <std_msgs/msg/BoolPubSubTypes.h>
#include <std_msgs/msg/HeaderPubSubTypes.h>
#include <std_msgs/msg/StringPubSubTypes.h>
#include <std_srvs/srv/TriggerPubSubTypes.h>
#include <tf2_msgs/msg/TFMessagePubSubTypes.h>
#include <vision_msgs/msg/BoundingBox3DPubSubTypes.h>
#include <vision_msgs/msg/Detection3DPubSubTypes.h>
#include <vision_msgs/msg/Detection3DArrayPubSubTypes.h>
#include <vision_msgs/msg/ObjectHypothesisPubSubTypes.h>
#include <vision_msgs/msg/ObjectHypothesisWithPosePubSubTypes.h>

namespace afford::msgs::test {

template <class PubSubType>
struct TypeTag {
  using type = PubSubType;
};

// Calls f(TypeTag<PubSubType>{}, "pkg/msg/Type") for every generated type.
template <class F>
void for_each_interface_type(F&& f) {
  f(TypeTag<afford_msgs::msg::ActivityEstimatePubSubType>{}, "afford_msgs/msg/ActivityEstimate");
  f(TypeTag<afford_msgs::msg::AssistiveTaskPubSubType>{}, "afford_msgs/msg/AssistiveTask");
  f(TypeTag<afford_msgs::msg::FeatureBitsPubSubType>{}, "afford_msgs/msg/FeatureBits");
  f(TypeTag<afford_msgs::msg::LabelUpdatePubSubType>{}, "afford_msgs/msg/LabelUpdate");
  f(TypeTag<afford_msgs::msg::LabelsPubSubType>{}, "afford_msgs/msg/Labels");
  f(TypeTag<afford_msgs::msg::ObjectAffordancePubSubType>{}, "afford_msgs/msg/ObjectAffordance");
  f(TypeTag<afford_msgs::msg::ObjectConstraintPubSubType>{}, "afford_msgs/msg/ObjectConstraint");
  f(TypeTag<afford_msgs::msg::ObjectDetectionPubSubType>{}, "afford_msgs/msg/ObjectDetection");
  f(TypeTag<afford_msgs::msg::ObjectDetectionArrayPubSubType>{}, "afford_msgs/msg/ObjectDetectionArray");
  f(TypeTag<afford_msgs::msg::ObjectTrackPubSubType>{}, "afford_msgs/msg/ObjectTrack");
  f(TypeTag<afford_msgs::msg::ObjectTrackArrayPubSubType>{}, "afford_msgs/msg/ObjectTrackArray");
  f(TypeTag<afford_msgs::msg::SegmentFeaturesPubSubType>{}, "afford_msgs/msg/SegmentFeatures");
  f(TypeTag<afford_msgs::msg::SegmentLabelsPubSubType>{}, "afford_msgs/msg/SegmentLabels");
  f(TypeTag<afford_msgs::msg::SkeletonPubSubType>{}, "afford_msgs/msg/Skeleton");
  f(TypeTag<afford_msgs::msg::TemporalSegmentPubSubType>{}, "afford_msgs/msg/TemporalSegment");
  f(TypeTag<bond::msg::StatusPubSubType>{}, "bond/msg/Status");
  f(TypeTag<builtin_interfaces::msg::DurationPubSubType>{}, "builtin_interfaces/msg/Duration");
  f(TypeTag<builtin_interfaces::msg::TimePubSubType>{}, "builtin_interfaces/msg/Time");
  f(TypeTag<composition_interfaces::srv::ListNodes_RequestPubSubType>{}, "composition_interfaces/srv/ListNodes_Request");
  f(TypeTag<composition_interfaces::srv::ListNodes_ResponsePubSubType>{}, "composition_interfaces/srv/ListNodes_Response");
  f(TypeTag<composition_interfaces::srv::LoadNode_RequestPubSubType>{}, "composition_interfaces/srv/LoadNode_Request");
  f(TypeTag<composition_interfaces::srv::LoadNode_ResponsePubSubType>{}, "composition_interfaces/srv/LoadNode_Response");
  f(TypeTag<composition_interfaces::srv::UnloadNode_RequestPubSubType>{}, "composition_interfaces/srv/UnloadNode_Request");
  f(TypeTag<composition_interfaces::srv::UnloadNode_ResponsePubSubType>{}, "composition_interfaces/srv/UnloadNode_Response");
  f(TypeTag<geometry_msgs::msg::PointPubSubType>{}, "geometry_msgs/msg/Point");
  f(TypeTag<geometry_msgs::msg::PosePubSubType>{}, "geometry_msgs/msg/Pose");
  f(TypeTag<geometry_msgs::msg::PoseWithCovariancePubSubType>{}, "geometry_msgs/msg/PoseWithCovariance");
  f(TypeTag<geometry_msgs::msg::QuaternionPubSubType>{}, "geometry_msgs/msg/Quaternion");
  f(TypeTag<geometry_msgs::msg::TransformPubSubType>{}, "geometry_msgs/msg/Transform");
  f(TypeTag<geometry_msgs::msg::TransformStampedPubSubType>{}, "geometry_msgs/msg/TransformStamped");
  f(TypeTag<geometry_msgs::msg::Vector3PubSubType>{}, "geometry_msgs/msg/Vector3");
  f(TypeTag<lifecycle_msgs::msg::StatePubSubType>{}, "lifecycle_msgs/msg/State");
  f(TypeTag<lifecycle_msgs::msg::TransitionPubSubType>{}, "lifecycle_msgs/msg/Transition");
  f(TypeTag<lifecycle_msgs::msg::TransitionDescriptionPubSubType>{}, "lifecycle_msgs/msg/TransitionDescription");
  f(TypeTag<lifecycle_msgs::msg::TransitionEventPubSubType>{}, "lifecycle_msgs/msg/TransitionEvent");
  f(TypeTag<lifecycle_msgs::srv::ChangeState_RequestPubSubType>{}, "lifecycle_msgs/srv/ChangeState_Request");
  f(TypeTag<lifecycle_msgs::srv::ChangeState_ResponsePubSubType>{}, "lifecycle_msgs/srv/ChangeState_Response");
  f(TypeTag<lifecycle_msgs::srv::GetAvailableStates_RequestPubSubType>{}, "lifecycle_msgs/srv/GetAvailableStates_Request");
  f(TypeTag<lifecycle_msgs::srv::GetAvailableStates_ResponsePubSubType>{}, "lifecycle_msgs/srv/GetAvailableStates_Response");
  f(TypeTag<lifecycle_msgs::srv::GetAvailableTransitions_RequestPubSubType>{}, "lifecycle_msgs/srv/GetAvailableTransitions_Request");
  f(TypeTag<lifecycle_msgs::srv::GetAvailableTransitions_ResponsePubSubType>{}, "lifecycle_msgs/srv/GetAvailableTransitions_Response");
  f(TypeTag<lifecycle_msgs::srv::GetState_RequestPubSubType>{}, "lifecycle_msgs/srv/GetState_Request");
  f(TypeTag<lifecycle_msgs::srv::GetState_ResponsePubSubType>{}, "lifecycle_msgs/srv/GetState_Response");
  f(TypeTag<nav2_msgs::srv::ManageLifecycleNodes_RequestPubSubType>{}, "nav2_msgs/srv/ManageLifecycleNodes_Request");
  f(TypeTag<nav2_msgs::srv::ManageLifecycleNodes_ResponsePubSubType>{}, "nav2_msgs/srv/ManageLifecycleNodes_Response");
  f(TypeTag<rosgraph_msgs::msg::ClockPubSubType>{}, "rosgraph_msgs/msg/Clock");
  f(TypeTag<rcl_interfaces::msg::FloatingPointRangePubSubType>{}, "rcl_interfaces/msg/FloatingPointRange");
  f(TypeTag<rcl_interfaces::msg::IntegerRangePubSubType>{}, "rcl_interfaces/msg/IntegerRange");
  f(TypeTag<rcl_interfaces::msg::ListParametersResultPubSubType>{}, "rcl_interfaces/msg/ListParametersResult");
  f(TypeTag<rcl_interfaces::msg::LogPubSubType>{}, "rcl_interfaces/msg/Log");
  f(TypeTag<rcl_interfaces::msg::ParameterPubSubType>{}, "rcl_interfaces/msg/Parameter");
  f(TypeTag<rcl_interfaces::msg::ParameterDescriptorPubSubType>{}, "rcl_interfaces/msg/ParameterDescriptor");
  f(TypeTag<rcl_interfaces::msg::ParameterEventPubSubType>{}, "rcl_interfaces/msg/ParameterEvent");
  f(TypeTag<rcl_interfaces::msg::ParameterTypePubSubType>{}, "rcl_interfaces/msg/ParameterType");
  f(TypeTag<rcl_interfaces::msg::ParameterValuePubSubType>{}, "rcl_interfaces/msg/ParameterValue");
  f(TypeTag<rcl_interfaces::msg::SetParametersResultPubSubType>{}, "rcl_interfaces/msg/SetParametersResult");
  f(TypeTag<rcl_interfaces::srv::DescribeParameters_RequestPubSubType>{}, "rcl_interfaces/srv/DescribeParameters_Request");
  f(TypeTag<rcl_interfaces::srv::DescribeParameters_ResponsePubSubType>{}, "rcl_interfaces/srv/DescribeParameters_Response");
  f(TypeTag<rcl_interfaces::srv::GetParameterTypes_RequestPubSubType>{}, "rcl_interfaces/srv/GetParameterTypes_Request");
  f(TypeTag<rcl_interfaces::srv::GetParameterTypes_ResponsePubSubType>{}, "rcl_interfaces/srv/GetParameterTypes_Response");
  f(TypeTag<rcl_interfaces::srv::GetParameters_RequestPubSubType>{}, "rcl_interfaces/srv/GetParameters_Request");
  f(TypeTag<rcl_interfaces::srv::GetParameters_ResponsePubSubType>{}, "rcl_interfaces/srv/GetParameters_Response");
  f(TypeTag<rcl_interfaces::srv::ListParameters_RequestPubSubType>{}, "rcl_interfaces/srv/ListParameters_Request");
  f(TypeTag<rcl_interfaces::srv::ListParameters_ResponsePubSubType>{}, "rcl_interfaces/srv/ListParameters_Response");
  f(TypeTag<rcl_interfaces::srv::SetParameters_RequestPubSubType>{}, "rcl_interfaces/srv/SetParameters_Request");
  f(TypeTag<rcl_interfaces::srv::SetParameters_ResponsePubSubType>{}, "rcl_interfaces/srv/SetParameters_Response");
  f(TypeTag<rcl_interfaces::srv::SetParametersAtomically_RequestPubSubType>{}, "rcl_interfaces/srv/SetParametersAtomically_Request");
  f(TypeTag<rcl_interfaces::srv::SetParametersAtomically_ResponsePubSubType>{}, "rcl_interfaces/srv/SetParametersAtomically_Response");
  f(TypeTag<rmw_dds_common::msg::GidPubSubType>{}, "rmw_dds_common/msg/Gid");
  f(TypeTag<rmw_dds_common::msg::NodeEntitiesInfoPubSubType>{}, "rmw_dds_common/msg/NodeEntitiesInfo");
  f(TypeTag<rmw_dds_common::msg::ParticipantEntitiesInfoPubSubType>{}, "rmw_dds_common/msg/ParticipantEntitiesInfo");
  f(TypeTag<sensor_msgs::msg::CameraInfoPubSubType>{}, "sensor_msgs/msg/CameraInfo");
  f(TypeTag<sensor_msgs::msg::ImagePubSubType>{}, "sensor_msgs/msg/Image");
  f(TypeTag<sensor_msgs::msg::PointCloud2PubSubType>{}, "sensor_msgs/msg/PointCloud2");
  f(TypeTag<sensor_msgs::msg::PointFieldPubSubType>{}, "sensor_msgs/msg/PointField");
  f(TypeTag<sensor_msgs::msg::RegionOfInterestPubSubType>{}, "sensor_msgs/msg/RegionOfInterest");
  f(TypeTag<std_msgs::msg::BoolPubSubType>{}, "std_msgs/msg/Bool");
  f(TypeTag<std_msgs::msg::HeaderPubSubType>{}, "std_msgs/msg/Header");
  f(TypeTag<std_msgs::msg::StringPubSubType>{}, "std_msgs/msg/String");
  f(TypeTag<std_srvs::srv::Trigger_RequestPubSubType>{}, "std_srvs/srv/Trigger_Request");
  f(TypeTag<std_srvs::srv::Trigger_ResponsePubSubType>{}, "std_srvs/srv/Trigger_Response");
  f(TypeTag<tf2_msgs::msg::TFMessagePubSubType>{}, "tf2_msgs/msg/TFMessage");
  f(TypeTag<vision_msgs::msg::BoundingBox3DPubSubType>{}, "vision_msgs/msg/BoundingBox3D");
  f(TypeTag<vision_msgs::msg::Detection3DPubSubType>{}, "vision_msgs/msg/Detection3D");
  f(TypeTag<vision_msgs::msg::Detection3DArrayPubSubType>{}, "vision_msgs/msg/Detection3DArray");
  f(TypeTag<vision_msgs::msg::ObjectHypothesisPubSubType>{}, "vision_msgs/msg/ObjectHypothesis");
  f(TypeTag<vision_msgs::msg::ObjectHypothesisWithPosePubSubType>{}, "vision_msgs/msg/ObjectHypothesisWithPose");
}

inline constexpr int kNumInterfaceTypes = 87;

}  // namespace afford::msgs::test
