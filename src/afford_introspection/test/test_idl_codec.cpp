// The CLI's IDL-driven CDR codec (idl_codec.hpp) against fastddsgen's generated serializers:
// YAML -> bytes must equal what the generated type writes for the same values, bytes -> YAML ->
// bytes must be the identity, for every struct of every IDL in interfaces/, and bad input must
// be refused with the field named.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <dirent.h>

#include <fastdds/dds/topic/TopicDataType.hpp>
#include <rcl_interfaces/msg/ParameterEvent.h>
#include <rcl_interfaces/msg/ParameterEventPubSubTypes.h>
#include <rmw_dds_common/msg/ParticipantEntitiesInfo.h>
#include <rmw_dds_common/msg/ParticipantEntitiesInfoPubSubTypes.h>
#include <sensor_msgs/msg/CameraInfo.h>
#include <sensor_msgs/msg/CameraInfoPubSubTypes.h>
#include <sensor_msgs/msg/PointCloud2.h>
#include <sensor_msgs/msg/PointCloud2PubSubTypes.h>
#include <std_msgs/msg/Header.h>
#include <std_msgs/msg/HeaderPubSubTypes.h>

#include "../src/idl_codec.hpp"

using namespace afford::runtime;
namespace idl = afford::introspection::idl;

namespace {

const std::string kInterfaces = AFFORD_INTERFACES_DIR;

template <class PubSub, class T>
std::vector<uint8_t> generated_bytes(T& msg) {
  PubSub ps;
  eprosima::fastrtps::rtps::SerializedPayload_t p(ps.getSerializedSizeProvider(&msg)());
  EXPECT_TRUE(ps.serialize(&msg, &p));
  return std::vector<uint8_t>(p.data, p.data + p.length);
}

std::vector<uint8_t> from(idl::Registry& reg, const std::string& type, const std::string& yaml) {
  return idl::from_yaml(reg, reg.get(type), YAML::Load(yaml));
}

std::vector<std::string> list(const std::string& dir) {
  std::vector<std::string> out;
  if (DIR* d = opendir(dir.c_str())) {
    while (dirent* e = readdir(d)) {
      if (e->d_name[0] != '.') out.push_back(e->d_name);
    }
    closedir(d);
  }
  return out;
}

}  // namespace

TEST(IdlCodec, HeaderMatchesTheGeneratedSerializer) {
  idl::Registry reg({kInterfaces});
  std_msgs::msg::Header h;
  h.stamp().sec(-7);
  h.stamp().nanosec(123456789);
  h.frame_id("camera_rgb");
  const auto expected = generated_bytes<std_msgs::msg::HeaderPubSubType>(h);
  EXPECT_EQ(from(reg, "std_msgs/msg/Header", "{stamp: {sec: -7, nanosec: 123456789}, frame_id: camera_rgb}"), expected);
  EXPECT_EQ(idl::to_yaml(reg, reg.get("std_msgs/msg/Header"), expected),
            "stamp:\n  sec: -7\n  nanosec: 123456789\nframe_id: 'camera_rgb'\n");
}

TEST(IdlCodec, CameraInfoArraysAndDoublesMatch) {
  idl::Registry reg({kInterfaces});
  sensor_msgs::msg::CameraInfo c;
  c.height(480);
  c.width(640);
  c.distortion_model("plumb_bob");
  c.d({0.1, -0.25, 0.0, 0.001, 0.5});
  c.k({525.0, 0, 319.5, 0, 525.0, 239.5, 0, 0, 1});
  c.roi().do_rectify(true);
  c.roi().width(7);
  const auto expected = generated_bytes<sensor_msgs::msg::CameraInfoPubSubType>(c);
  const auto yaml = idl::to_yaml(reg, reg.get("sensor_msgs/msg/CameraInfo"), expected);
  EXPECT_NE(yaml.find("distortion_model: 'plumb_bob'\n"), std::string::npos) << yaml;
  EXPECT_NE(yaml.find("d:\n- 0.1\n- -0.25\n"), std::string::npos) << yaml;
  EXPECT_NE(yaml.find("  do_rectify: true\n"), std::string::npos) << yaml;
  EXPECT_EQ(from(reg, "sensor_msgs/msg/CameraInfo", yaml), expected) << yaml;
  EXPECT_EQ(from(reg, "sensor_msgs/msg/CameraInfo",
                 "{height: 480, width: 640, distortion_model: plumb_bob, d: [0.1, -0.25, 0, 0.001, 0.5],"
                 " k: [525, 0, 319.5, 0, 525, 239.5, 0, 0, 1], roi: {do_rectify: true, width: 7}}"),
            expected);
}

// As ros2 topic echo (PyYAML's float: Python's repr, ".0" where there is no point); the expected
// texts are what `python3 -c "import yaml; print(yaml.dump([20.0, 0.1, ...]))"` prints.
TEST(IdlCodec, DoublesPrintAsRos2PrintsThem) {
  idl::Registry reg({kInterfaces});
  sensor_msgs::msg::CameraInfo c;
  c.d({20.0, 0.1, 1e-5, 1e16, -0.0, 319.5, 123456789.25, 1.5e-4, 2.5e-300, 1e15});
  const auto bytes = generated_bytes<sensor_msgs::msg::CameraInfoPubSubType>(c);
  const auto yaml = idl::to_yaml(reg, reg.get("sensor_msgs/msg/CameraInfo"), bytes);
  EXPECT_NE(yaml.find("d:\n- 20.0\n- 0.1\n- 1.0e-05\n- 1.0e+16\n- -0.0\n- 319.5\n- 123456789.25\n- 0.00015\n"
                      "- 2.5e-300\n- 1000000000000000.0\n"),
            std::string::npos)
      << yaml;
  EXPECT_EQ(from(reg, "sensor_msgs/msg/CameraInfo", yaml), bytes) << yaml;
}

TEST(IdlCodec, SequencesOfStructsMatch) {
  idl::Registry reg({kInterfaces});
  sensor_msgs::msg::PointCloud2 pc;
  pc.height(1);
  pc.width(2);
  sensor_msgs::msg::PointField x, rgb;
  x.name("x");
  x.datatype(7);
  x.count(1);
  rgb.name("rgb");
  rgb.offset(16);
  rgb.datatype(7);
  rgb.count(1);
  pc.fields({x, rgb});
  pc.point_step(32);
  pc.data({1, 2, 3});
  pc.is_dense(true);
  const auto expected = generated_bytes<sensor_msgs::msg::PointCloud2PubSubType>(pc);
  const auto yaml = idl::to_yaml(reg, reg.get("sensor_msgs/msg/PointCloud2"), expected);
  EXPECT_NE(yaml.find("fields:\n- name: 'x'\n  offset: 0\n"), std::string::npos) << yaml;
  EXPECT_EQ(from(reg, "sensor_msgs/msg/PointCloud2", yaml), expected) << yaml;
}

TEST(IdlCodec, NestedSequencesAndBoundedStringsMatch) {
  idl::Registry reg({kInterfaces});
  rcl_interfaces::msg::ParameterEvent ev;
  ev.node("/talker");
  rcl_interfaces::msg::Parameter p;
  p.name("rate");
  p.value().type(3);
  p.value().double_value(2.5);
  p.value().integer_array_value({-1, 5});
  p.value().string_array_value({"a", ""});
  ev.changed_parameters({p});
  const auto expected = generated_bytes<rcl_interfaces::msg::ParameterEventPubSubType>(ev);
  const auto yaml = idl::to_yaml(reg, reg.get("rcl_interfaces/msg/ParameterEvent"), expected);
  EXPECT_EQ(from(reg, "rcl_interfaces/msg/ParameterEvent", yaml), expected) << yaml;

  rmw_dds_common::msg::ParticipantEntitiesInfo info;
  info.gid().data()[0] = 1;
  info.gid().data()[23] = 0xff;
  rmw_dds_common::msg::NodeEntitiesInfo n;
  n.node_namespace("/");
  n.node_name("cam");
  n.writer_gid_seq().resize(1);
  info.node_entities_info_seq({n});
  const auto bytes = generated_bytes<rmw_dds_common::msg::ParticipantEntitiesInfoPubSubType>(info);
  const auto y2 = idl::to_yaml(reg, reg.get("rmw_dds_common/msg/ParticipantEntitiesInfo"), bytes);
  EXPECT_EQ(from(reg, "rmw_dds_common/msg/ParticipantEntitiesInfo", y2), bytes) << y2;
}

TEST(IdlCodec, EveryInterfaceTypeRoundTrips) {
  // Every struct of every IDL in interfaces/: its zero value survives bytes -> YAML -> bytes,
  // so the reader handles every construct those files use.
  idl::Registry reg({kInterfaces});
  int types = 0;
  for (const auto& pkg : list(kInterfaces)) {
    for (const char* sub : {"msg", "srv"}) {
      for (auto file : list(kInterfaces + "/" + pkg + "/" + sub)) {
        if (file.size() < 5 || file.substr(file.size() - 4) != ".idl") continue;
        file.resize(file.size() - 4);
        std::vector<std::string> names;
        if (std::string(sub) == "srv") {
          names = {pkg + "/srv/" + file + "_Request", pkg + "/srv/" + file + "_Response"};
        } else {
          names = {pkg + "/msg/" + file};
        }
        for (const auto& name : names) {
          SCOPED_TRACE(name);
          const idl::Struct* s = nullptr;
          ASSERT_NO_THROW(s = &reg.get(name));
          const auto zero = idl::from_yaml(reg, *s, YAML::Node());
          const auto yaml = idl::to_yaml(reg, *s, zero);
          EXPECT_EQ(idl::from_yaml(reg, *s, YAML::Load(yaml)), zero) << yaml;
          ++types;
        }
      }
    }
  }
  EXPECT_GT(types, 60);  // the 62 IDL files hold more types than that
}

TEST(IdlCodec, BadInputIsRefusedNamingTheField) {
  idl::Registry reg({kInterfaces});
  auto error = [&](const std::string& type, const std::string& yaml) -> std::string {
    try {
      from(reg, type, yaml);
    } catch (const std::runtime_error& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_NE(error("std_msgs/msg/Header", "{frame: x}").find("field 'frame' is not a field of std_msgs::msg::Header"), std::string::npos);
  EXPECT_NE(error("std_msgs/msg/Header", "{stamp: {sec: 99999999999}}").find("field 'stamp.sec'"), std::string::npos);
  EXPECT_NE(error("std_msgs/msg/Header", "{stamp: {nanosec: -1}}").find("field 'stamp.nanosec'"), std::string::npos);
  EXPECT_NE(error("sensor_msgs/msg/CameraInfo", "{k: [1, 2]}").find("field 'k' has 2 elements; the array needs exactly 9"), std::string::npos);
  EXPECT_NE(error("std_msgs/msg/Bool", "{data: maybe}").find("field 'data' = 'maybe' is not true or false"), std::string::npos);
  EXPECT_NE(error("rmw_dds_common/msg/NodeEntitiesInfo", "{node_name: " + std::string(300, 'n') + "}").find("the type allows 256"), std::string::npos);
  try {
    reg.get("std_msgs/msg/NoSuchType");
    ADD_FAILURE() << "no error for a missing type";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("std_msgs/msg has no NoSuchType.idl"), std::string::npos) << e.what();
  }
  try {
    reg.get("no_such_pkg/msg/T");
    ADD_FAILURE() << "no error for a missing package";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("package no_such_pkg not found"), std::string::npos) << e.what();
  }
  // Truncated bytes are refused, not read past the end.
  auto bytes = from(reg, "std_msgs/msg/Header", "{frame_id: abcdef}");
  bytes.resize(bytes.size() - 6);
  EXPECT_THROW(idl::to_yaml(reg, reg.get("std_msgs/msg/Header"), bytes), std::runtime_error);
}
