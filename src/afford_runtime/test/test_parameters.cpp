// Parameters: YAML files (/** and node keys, nested names), -p on the command line, descriptors
// (range, read-only), validation callbacks, and run-time changes through the rcl_interfaces
// services with /parameter_events announcements.
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "afford_runtime/ros_types.hpp"
#include "afford_runtime/testing.hpp"
#include "afford_runtime/test_watchdog.hpp"
#include "afford_test_support/wait_until.hpp"

using namespace afford::runtime;
using namespace afford::runtime::testing;
using afford::testing::scaled;
namespace fs = std::filesystem;

namespace {
constexpr int kDomain = 61;

struct TempFile {
  fs::path path;
  explicit TempFile(const std::string& text) {
    path = fs::temp_directory_path() /
           ("afford_params_" + std::to_string(getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name() + ".yaml");
    std::ofstream(path) << text;
  }
  ~TempFile() { fs::remove(path); }
};

const char* kYaml = R"(
/**:
  ros__parameters:
    shared_rate: 10.0
    who: everyone
camera:
  ros__parameters:
    who: camera
    exposure: 12
    resolution: [640, 480]
    nested:
      gain: 1.5
/robot1/planner:
  ros__parameters:
    horizon: 4
other_node:
  ros__parameters:
    who: nobody
)";
}  // namespace

TEST(ParameterFiles, WildcardAndNodeKeysApply) {
  TempFile f(kYaml);
  auto cam = load_parameter_file(f.path.string(), "/camera");
  EXPECT_EQ(cam.at("who"), ParameterValue("camera"));  // node key beats /**
  EXPECT_EQ(cam.at("shared_rate"), ParameterValue(10.0));
  EXPECT_EQ(cam.at("exposure"), ParameterValue(int64_t{12}));
  EXPECT_EQ(cam.at("resolution"), ParameterValue(std::vector<int64_t>{640, 480}));
  EXPECT_EQ(cam.at("nested.gain"), ParameterValue(1.5));
  auto planner = load_parameter_file(f.path.string(), "/robot1/planner");
  EXPECT_EQ(planner.at("horizon"), ParameterValue(int64_t{4}));
  EXPECT_EQ(planner.at("who"), ParameterValue("everyone"));
  EXPECT_EQ(planner.count("exposure"), 0u);
}

TEST(ParameterFiles, BadFilesGiveClearErrors) {
  TempFile bad("camera: [unclosed\n");
  try {
    load_parameter_file(bad.path.string(), "/camera");
    FAIL() << "malformed YAML accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(bad.path.string()), std::string::npos);
  }
  EXPECT_THROW(load_parameter_file("/nonexistent/afford.yaml", "/camera"), std::runtime_error);
  TempFile shape("camera: 5\n");
  EXPECT_THROW(load_parameter_file(shape.path.string(), "/camera"), std::runtime_error);
}

// Found by fuzz_parameter_yaml (tools/fuzz.sh): ros__parameters holding a list was iterated as a
// map and yaml-cpp's anonymous "invalid node" escaped without the file's name.
TEST(ParameterFiles, RosParametersThatAreNotAMapNameTheFile) {
  TempFile list("/**:\n  ros__parameters:\n   - eker\n");
  try {
    load_parameter_file(list.path.string(), "/camera");
    FAIL() << "a list under ros__parameters accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(list.path.string()), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("'/**': ros__parameters must map parameter names to values"),
              std::string::npos) << e.what();
  }
}

// Found by fuzz_parameter_yaml: a number beyond a double's range threw std::stod's bare
// "stod". rcl_yaml_param_parser's strtod check fails on ERANGE and keeps the text, so here too:
// a string parameter; an integer beyond int64 but within a double's range is a double.
TEST(ParameterFiles, NumbersOutOfRangeAreStringsAsInRos2) {
  TempFile f("/**:\n  ros__parameters:\n    huge: 60.1e3080\n    tiny: 1.0e-400\n"
             "    long_int: 123456789012345678901234567890\n    longer: 1" + std::string(400, '0') + "\n");
  const auto p = load_parameter_file(f.path.string(), "/node");
  ASSERT_EQ(p.at("huge").type(), ParameterType::String);
  EXPECT_EQ(p.at("huge").get<std::string>(), "60.1e3080");
  ASSERT_EQ(p.at("tiny").type(), ParameterType::String);
  ASSERT_EQ(p.at("long_int").type(), ParameterType::Double);
  EXPECT_DOUBLE_EQ(p.at("long_int").get<double>(), 1.2345678901234568e29);
  ASSERT_EQ(p.at("longer").type(), ParameterType::String);
  EXPECT_EQ(parse_parameter_value("1e999").type(), ParameterType::String);
  EXPECT_DOUBLE_EQ(parse_parameter_value("2.5e3").get<double>(), 2500.0);
}

TEST(Parameters, YamlThenCommandLineThenDeclare) {
  TempFile f(kYaml);
  auto ctx = make_context(kDomain, {"--ros-args", "--params-file", f.path.string(), "-p",
                                    "exposure:=20", "-p", "mode:=fast"});
  auto node = std::make_shared<Node>(ctx, "camera");
  EXPECT_EQ(node->declare_parameter<int64_t>("exposure", 1), 20);  // -p beats the file
  EXPECT_EQ(node->declare_parameter<std::string>("mode", "slow"), "fast");
  EXPECT_EQ(node->declare_parameter<std::string>("who", "x"), "camera");
  EXPECT_DOUBLE_EQ(node->declare_parameter<double>("nested.gain", 0.0), 1.5);
  EXPECT_EQ(node->declare_parameter<int64_t>("not_in_file", 7), 7);
  // An override of the wrong type is refused at declaration, naming the parameter.
  auto ctx2 = make_context(kDomain, {"--ros-args", "-p", "exposure:=bright"});
  auto node2 = std::make_shared<Node>(ctx2, "camera2");
  EXPECT_THROW(node2->declare_parameter<int64_t>("exposure", 1), std::invalid_argument);
}

TEST(Parameters, DescriptorsAndCallbacksRejectBadValues) {
  auto ctx = make_context(kDomain);
  auto node = std::make_shared<Node>(ctx, "validated");
  ParameterDescriptor range;
  range.integer_range = IntegerRange{0, 100, 1};
  node->declare_parameter<int64_t>("percent", 50, range);
  ParameterDescriptor ro;
  ro.read_only = true;
  node->declare_parameter<std::string>("model", "svm", ro);
  auto handle = node->add_on_set_parameters_callback([](const std::vector<Parameter>& ps) {
    for (const auto& p : ps) {
      if (p.name == "percent" && p.value == ParameterValue(int64_t{13})) {
        return SetParametersResult{false, "13 is unlucky"};
      }
    }
    return SetParametersResult{true, ""};
  });
  EXPECT_TRUE(node->set_parameter({"percent", int64_t{70}}).successful);
  EXPECT_FALSE(node->set_parameter({"percent", int64_t{170}}).successful);
  EXPECT_FALSE(node->set_parameter({"percent", std::string("lots")}).successful);
  auto r = node->set_parameter({"percent", int64_t{13}});
  EXPECT_FALSE(r.successful);
  EXPECT_EQ(r.reason, "13 is unlucky");
  EXPECT_FALSE(node->set_parameter({"model", std::string("crf")}).successful);
  EXPECT_FALSE(node->set_parameter({"undeclared", int64_t{1}}).successful);
  EXPECT_EQ(node->get_parameter_as<int64_t>("percent"), 70);
  node->remove_on_set_parameters_callback(handle);
  EXPECT_TRUE(node->set_parameter({"percent", int64_t{13}}).successful);
}

TEST(Parameters, RemoteServicesGetSetListDescribeAndEvents) {
  auto srv_ctx = make_context(kDomain);
  auto node = std::make_shared<Node>(srv_ctx, "remote_params", in_namespace(unique_topic()));
  ParameterDescriptor range;
  range.floating_point_range = FloatingPointRange{0.0, 1.0, 0.0};
  node->declare_parameter<double>("threshold", 0.5, range);
  node->declare_parameter<int64_t>("a.b", 1);
  Executor exec(srv_ctx);
  exec.add_node(node);
  SpinningThread spinner(exec);

  auto ctx = make_context(kDomain);
  auto tool = std::make_shared<Node>(ctx, "param_tool");
  std::mutex m;
  std::vector<rcl_interfaces::msg::ParameterEvent> events;
  SubscriptionOptions so;
  so.on_listener_thread = true;
  auto events_sub = tool->create_subscription<rcl_interfaces::msg::ParameterEvent>(
      "/parameter_events", QoS::parameter_events(),
      [&](const rcl_interfaces::msg::ParameterEvent& e, const MessageInfo&) {
        std::lock_guard<std::mutex> lock(m);
        if (e.node() == node->get_fully_qualified_name()) events.push_back(e);
      },
      so);
  const std::string base = node->get_fully_qualified_name();
  auto set = tool->create_client<rcl_interfaces::srv::SetParameters>(base + "/set_parameters");
  auto get = tool->create_client<rcl_interfaces::srv::GetParameters>(base + "/get_parameters");
  auto list = tool->create_client<rcl_interfaces::srv::ListParameters>(base + "/list_parameters");
  auto describe = tool->create_client<rcl_interfaces::srv::DescribeParameters>(base + "/describe_parameters");
  ASSERT_TRUE(set->wait_for_service(scaled(3s)));
  ASSERT_TRUE(get->wait_for_service(scaled(3s)));
  ASSERT_TRUE(list->wait_for_service(scaled(3s)));
  ASSERT_TRUE(describe->wait_for_service(scaled(3s)));
  // Both sides of /parameter_events must have matched before the change: the tool's reader the
  // node's writer, and the node's participant the tool's reader (a VOLATILE writer sends nothing
  // to a reader it has not matched yet, so an event written in between would be lost).
  ASSERT_TRUE(wait_until([&] { return events_sub->publisher_count() > 0; }));
  ASSERT_TRUE(wait_until([&] {
    for (const auto& e : srv_ctx->graph().endpoints_of("rt/parameter_events"))
      if (!e.is_writer && !e.local) return true;
    return false;
  }));

  rcl_interfaces::srv::SetParameters::Request req;
  rcl_interfaces::msg::Parameter good, bad;
  good.name("threshold");
  good.value(to_msg(ParameterValue(0.75)));
  bad.name("threshold");
  bad.value(to_msg(ParameterValue(7.5)));  // outside [0, 1]
  req.parameters({good, bad});
  auto resp = set->call(req, 2s);
  ASSERT_TRUE(resp.has_value());
  ASSERT_EQ(resp->results().size(), 2u);
  EXPECT_TRUE(resp->results()[0].successful());
  EXPECT_FALSE(resp->results()[1].successful());
  EXPECT_NE(resp->results()[1].reason().find("outside"), std::string::npos);
  EXPECT_DOUBLE_EQ(node->get_parameter_as<double>("threshold"), 0.75);

  rcl_interfaces::srv::GetParameters::Request greq;
  greq.names({"threshold", "missing"});
  auto gresp = get->call(greq, 2s);
  ASSERT_TRUE(gresp.has_value());
  ASSERT_EQ(gresp->values().size(), 2u);
  EXPECT_EQ(from_msg(gresp->values()[0]), ParameterValue(0.75));
  EXPECT_EQ(gresp->values()[1].type(), 0);  // NOT_SET for an unknown name

  auto lresp = list->call(rcl_interfaces::srv::ListParameters::Request(), 2s);
  ASSERT_TRUE(lresp.has_value());
  EXPECT_EQ(lresp->result().names(), (std::vector<std::string>{"a.b", "threshold"}));
  EXPECT_EQ(lresp->result().prefixes(), (std::vector<std::string>{"a"}));

  rcl_interfaces::srv::DescribeParameters::Request dreq;
  dreq.names({"threshold"});
  auto dresp = describe->call(dreq, 2s);
  ASSERT_TRUE(dresp.has_value());
  ASSERT_EQ(dresp->descriptors().size(), 1u);
  EXPECT_EQ(dresp->descriptors()[0].type(), 3);  // DOUBLE
  ASSERT_EQ(dresp->descriptors()[0].floating_point_range().size(), 1u);
  EXPECT_DOUBLE_EQ(dresp->descriptors()[0].floating_point_range()[0].to_value(), 1.0);

  // The accepted change was announced on /parameter_events; the rejected one was not.
  ASSERT_TRUE(wait_until([&] {
    std::lock_guard<std::mutex> lock(m);
    for (const auto& e : events) {
      for (const auto& p : e.changed_parameters()) {
        if (p.name() == "threshold" && p.value().double_value() == 0.75) return true;
      }
    }
    return false;
  }));
  {
    std::lock_guard<std::mutex> lock(m);
    for (const auto& e : events) {
      for (const auto& p : e.changed_parameters()) EXPECT_NE(p.value().double_value(), 7.5);
    }
  }
  spinner.join();
}
