#include "test_fill.hpp"

#include <cstdint>
#include <string>

#include <afford_msgs/msg/Labels.h>

namespace afford::msgs::test {

namespace {

std_msgs::msg::Header header(const std::string& frame_id, std::int32_t sec) {
  std_msgs::msg::Header h;
  h.stamp().sec(sec);
  h.stamp().nanosec(123456789u);
  h.frame_id(frame_id);
  return h;
}

rcl_interfaces::msg::Parameter parameter(const std::string& name, std::uint8_t type) {
  rcl_interfaces::msg::Parameter p;
  p.name(name);
  auto& v = p.value();
  v.type(type);
  v.bool_value(true);
  v.integer_value(-42);
  v.double_value(2.5);
  v.string_value("value of " + name);
  v.byte_array_value({0x00, 0x7f, 0xff});
  v.bool_array_value({true, false, true});
  v.integer_array_value({1, -2, 3});
  v.double_array_value({0.5, -1.25});
  v.string_array_value({"a", "bc", ""});
  return p;
}

}  // namespace

sensor_msgs::msg::Image filled_image(std::size_t data_bytes) {
  sensor_msgs::msg::Image image;
  image.header(header("camera_rgb_optical_frame", 1700000000));
  const std::uint32_t height = 256;
  const std::uint32_t step = static_cast<std::uint32_t>(data_bytes / height);
  image.height(height);
  image.width(step / 3);
  image.encoding("rgb8");
  image.is_bigendian(1);
  image.step(step);
  std::vector<std::uint8_t> data(data_bytes);
  for (std::size_t i = 0; i < data.size(); ++i) {
    data[i] = static_cast<std::uint8_t>((i * 131u + (i >> 8) * 7u + 1u) & 0xffu);
  }
  image.data(std::move(data));
  return image;
}

afford_msgs::msg::Skeleton filled_skeleton() {
  namespace K = afford_msgs::msg::Skeleton_Constants;
  afford_msgs::msg::Skeleton s;
  s.header(header("openni_depth_frame", 1234));
  s.video_id("0510175411");
  s.frame(417);
  for (int j = 0; j < K::NUM_JOINTS; ++j) {
    s.position()[j].x(100.5 + j);
    s.position()[j].y(-200.25 - j);
    s.position()[j].z(2000.125 + 10 * j);
    s.position_confidence()[j] = (j % 2 == 0) ? 1.0 : 0.5;
  }
  for (int j = 0; j < K::NUM_ORIENTED_JOINTS; ++j) {
    for (int k = 0; k < 9; ++k) s.orientation()[j][k] = 0.01 * (9 * j + k) - 0.3;
    s.orientation_confidence()[j] = (j % 3 == 0) ? 0.0 : 1.0;
  }
  return s;
}

rcl_interfaces::srv::GetParameters_Request filled_get_parameters_request() {
  rcl_interfaces::srv::GetParameters_Request r;
  r.names({"use_sim_time", "segmentation.method", "labeling.engine", std::string(300, 'x'), ""});
  return r;
}

rcl_interfaces::msg::ParameterEvent filled_parameter_event() {
  rcl_interfaces::msg::ParameterEvent e;
  e.stamp().sec(7);
  e.stamp().nanosec(8);
  e.node("/afford/labeling");
  e.new_parameters({parameter("a", 1), parameter("b", 9)});
  e.changed_parameters({parameter("c", 3)});
  e.deleted_parameters({parameter("d", 0)});
  return e;
}

rmw_dds_common::msg::ParticipantEntitiesInfo filled_participant_entities_info() {
  rmw_dds_common::msg::ParticipantEntitiesInfo info;
  for (std::size_t i = 0; i < info.gid().data().size(); ++i) {
    info.gid().data()[i] = static_cast<std::uint8_t>(i + 1);
  }
  for (int n = 0; n < 3; ++n) {
    rmw_dds_common::msg::NodeEntitiesInfo node;
    node.node_namespace("/afford");
    node.node_name("node" + std::to_string(n));
    rmw_dds_common::msg::Gid g;
    g.data()[0] = static_cast<std::uint8_t>(n);
    node.reader_gid_seq({g, g});
    node.writer_gid_seq({g});
    info.node_entities_info_seq().push_back(node);
  }
  return info;
}

tf2_msgs::msg::TFMessage filled_tf_message() {
  tf2_msgs::msg::TFMessage m;
  for (int i = 0; i < 3; ++i) {
    geometry_msgs::msg::TransformStamped t;
    t.header(header("world", i));
    t.child_frame_id("kinect" + std::to_string(i));
    t.transform().translation().x(1.0 * i);
    t.transform().translation().y(2.0);
    t.transform().translation().z(-3.0);
    t.transform().rotation().x(0.5);
    t.transform().rotation().w(0.5);
    m.transforms().push_back(t);
  }
  return m;
}

afford_msgs::msg::SegmentLabels filled_segment_labels() {
  namespace L = afford_msgs::msg::Labels_Constants;
  afford_msgs::msg::SegmentLabels s;
  s.header(header("", 99));
  s.segment().video_id("1204142858");
  s.segment().segmentation("groundtruth");
  s.segment().index(3);
  s.segment().start_frame(40);
  s.segment().end_frame(77);
  s.segment().sampled_frames({40, 45, 50, 55});
  s.segment().last_in_video(true);
  s.sub_activity(L::SUB_ACTIVITY_POURING);
  s.sub_activity_scores(std::vector<double>(L::NUM_SUB_ACTIVITIES, -0.5));
  for (std::uint32_t k = 1; k <= 2; ++k) {
    afford_msgs::msg::ObjectAffordance a;
    a.track_id(k);
    a.object_type(k == 1 ? "milk" : "bowl");
    a.affordance(k == 1 ? L::AFFORDANCE_POURABLE : L::AFFORDANCE_POURTO);
    a.scores(std::vector<double>(L::NUM_AFFORDANCES, 0.25 * k));
    s.objects().push_back(a);
  }
  return s;
}

afford_msgs::msg::AssistiveTask filled_assistive_task() {
  namespace L = afford_msgs::msg::Labels_Constants;
  afford_msgs::msg::AssistiveTask t;
  t.header(header("world", 5));
  t.video_id("1204142858");
  t.task(afford_msgs::msg::AssistiveTask_Constants::TASK_CLEAR_TABLE);
  t.description("clear the table");
  t.activity(L::ACTIVITY_HAVING_MEAL);
  t.activity_score(1.75);
  afford_msgs::msg::ObjectConstraint c;
  c.track_id(2);
  c.object_type("cup");
  c.affordances({L::AFFORDANCE_MOVABLE, L::AFFORDANCE_DRINKABLE});
  c.movable(true);
  c.keep_upright(true);
  c.is_target(true);
  c.position().x(10.0);
  t.objects({c, c});
  return t;
}

}  // namespace afford::msgs::test
