// Name expansion and remapping (rcl's rules), and --ros-args parsing, alone and on real nodes.
#include "afford_runtime/testing.hpp"
#include "afford_runtime/test_watchdog.hpp"

using namespace afford::runtime;
using namespace afford::runtime::testing;

TEST(Names, ExpandRelativePrivateAbsolute) {
  EXPECT_EQ(expand_name("chatter", "/", "talker"), "/chatter");
  EXPECT_EQ(expand_name("chatter", "/robot1", "talker"), "/robot1/chatter");
  EXPECT_EQ(expand_name("~/status", "/robot1", "talker"), "/robot1/talker/status");
  EXPECT_EQ(expand_name("~", "/", "talker"), "/talker");
  EXPECT_EQ(expand_name("/abs/x", "/robot1", "talker"), "/abs/x");
  EXPECT_EQ(dds_topic_name("rt", "/robot1/cam/image"), "rt/robot1/cam/image");
}

TEST(Names, InvalidNamesAreRejectedWithTheReason) {
  EXPECT_THROW(expand_name("", "/", "n"), std::invalid_argument);
  EXPECT_THROW(expand_name("a//b", "/", "n"), std::invalid_argument);
  EXPECT_THROW(expand_name("1abc", "/", "n"), std::invalid_argument);
  EXPECT_THROW(expand_name("~x", "/", "n"), std::invalid_argument);
  EXPECT_THROW(validate_node_name("bad-name"), std::invalid_argument);
  EXPECT_EQ(normalize_namespace("robot1/"), "/robot1");
  try {
    expand_name("a b", "/", "n");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("a b"), std::string::npos);
  }
}

TEST(Names, RemapRulesGlobalAndNodeSpecific) {
  std::vector<RemapRule> rules{parse_remap_rule("chatter:=/other"),
                               parse_remap_rule("talker:chatter:=mine")};
  // The node-specific rule wins for "talker"; other nodes get the global one.
  EXPECT_EQ(apply_remaps("/chatter", rules, "/", "talker"), "/mine");
  EXPECT_EQ(apply_remaps("/chatter", rules, "/", "listener"), "/other");
  EXPECT_EQ(apply_remaps("/unrelated", rules, "/", "listener"), "/unrelated");
  EXPECT_THROW(parse_remap_rule("no_separator"), std::invalid_argument);
}

TEST(Names, RosArgsParsing) {
  auto a = parse_arguments({"user", "--ros-args", "-r", "a:=b", "-p", "rate:=2.5", "-p",
                            "name:='x'", "--log-level", "warn", "--", "tail"});
  ASSERT_EQ(a.remaps.size(), 1u);
  EXPECT_EQ(a.remaps[0].from, "a");
  EXPECT_EQ(a.params.at("rate"), ParameterValue(2.5));
  EXPECT_EQ(a.params.at("name"), ParameterValue(std::string("x")));
  EXPECT_EQ(a.unparsed, (std::vector<std::string>{"user", "tail"}));
  EXPECT_THROW(parse_arguments({"--ros-args", "-r"}), std::invalid_argument);
  EXPECT_THROW(parse_arguments({"--ros-args", "--bogus"}), std::invalid_argument);
  EXPECT_THROW(parse_arguments({"--ros-args", "-p", "novalue"}), std::invalid_argument);
}

TEST(Names, CommandLineRemapMovesARealTopic) {
  auto ctx = make_context(60, {"--ros-args", "-r", "chatter:=" + unique_topic("remapped"), "-r",
                               "talker:__node:=renamed", "-r", "__ns:=/robot1"});
  auto node = std::make_shared<Node>(ctx, "talker");
  EXPECT_EQ(node->get_name(), "renamed");
  EXPECT_EQ(node->get_fully_qualified_name(), "/robot1/renamed");
  auto pub = node->create_publisher<std_msgs::msg::String>("chatter", QoS());
  EXPECT_EQ(pub->topic_name(), unique_topic("remapped"));
  EXPECT_EQ(pub->dds_topic_name(), "rt" + unique_topic("remapped"));

  // A subscriber on the remapped name receives what the publisher sends to "chatter".
  auto listener = std::make_shared<Node>(ctx, "listener");
  std::atomic<int> got{0};
  auto sub = listener->create_subscription<std_msgs::msg::String>(
      unique_topic("remapped"), QoS(), [&](const std_msgs::msg::String&) { ++got; });
  Executor exec(ctx);
  exec.add_node(listener);
  ASSERT_TRUE(wait_until([&] { return pub->subscription_count() > 0; }));
  pub->publish(text("hi"));
  EXPECT_TRUE(exec.spin_until([&] { return got > 0; }, 2s));
}
