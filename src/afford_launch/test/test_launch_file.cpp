// Launch-file parsing: every entity kind, parameter files resolved beside the file or in its
// parent's config/, and malformed files rejected with the file and the entity in the message.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "afford_launch/launch_file.hpp"
#include "afford_test_support/temp_dir.hpp"

namespace fs = std::filesystem;
using afford::launch::load_launch_file;

namespace {
// A launch tree (bringup/, config/) in a temporary folder.
struct TempDir : afford::testing::TempDir {
  const fs::path& dir = path;
  TempDir() { fs::create_directories(dir / "bringup"); fs::create_directories(dir / "config"); }
  std::string write(const std::string& rel, const std::string& text) const {
    return afford::testing::TempDir::write(rel, text).string();
  }
};
std::string error_of(const std::string& path) {
  try {
    load_launch_file(path);
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(LaunchFile, ReadsEveryEntityKind) {
  TempDir t;
  t.write("config/talker.yaml", "talker:\n  ros__parameters:\n    period_ms: 50\n");
  const auto f = t.write("bringup/demo.yaml", R"(launch:
  - container:
      name: box
      executor: multi
      arguments: [--keep-memory, 0]
      components:
        - package: afford_composition
          plugin: afford_composition::Talker
          name: talker
          parameters: [config/talker.yaml, {gain: 2.5, nested: {depth: 3}}]
          remaps: {chatter: words}
  - lifecycle_manager:
      name: mgr
      node_names: [talker, listener]
      autostart: true
      bond_timeout: 0.5
  - process:
      name: sleeper
      cmd: [sleep, "10"]
      respawn: true
)");
  const auto d = load_launch_file(f);
  ASSERT_EQ(d.containers.size(), 1u);
  EXPECT_EQ(d.containers[0].executor, "multi");
  EXPECT_EQ(d.containers[0].arguments, (std::vector<std::string>{"--keep-memory", "0"}));
  ASSERT_EQ(d.containers[0].components.size(), 1u);
  const auto& c = d.containers[0].components[0];
  EXPECT_EQ(c.plugin, "afford_composition::Talker");
  ASSERT_EQ(c.parameter_files.size(), 1u);
  EXPECT_TRUE(fs::exists(c.parameter_files[0]));
  EXPECT_EQ(c.inline_parameters.at("gain").get<double>(), 2.5);
  EXPECT_EQ(c.inline_parameters.at("nested.depth").get<int64_t>(), 3);
  ASSERT_EQ(c.remaps.size(), 1u);
  EXPECT_EQ(c.remaps[0].second, "words");
  ASSERT_EQ(d.managers.size(), 1u);
  EXPECT_EQ(d.managers[0].name, "mgr");
  EXPECT_EQ(d.managers[0].parameters.at("node_names").get<std::vector<std::string>>(),
            (std::vector<std::string>{"talker", "listener"}));
  EXPECT_TRUE(d.managers[0].parameters.at("autostart").get<bool>());
  ASSERT_EQ(d.processes.size(), 1u);
  EXPECT_EQ(d.processes[0].cmd, (std::vector<std::string>{"sleep", "10"}));
  EXPECT_TRUE(d.processes[0].respawn);
}

TEST(LaunchFile, MalformedFilesNameTheFileAndTheEntity) {
  TempDir t;
  EXPECT_NE(error_of((t.dir / "missing.yaml").string()).find("cannot read"), std::string::npos);
  const auto bad_yaml = t.write("bad.yaml", "launch: [ {container: {name: x}\n");
  EXPECT_NE(error_of(bad_yaml).find("not valid YAML"), std::string::npos);
  const auto no_list = t.write("nolist.yaml", "container: {}\n");
  EXPECT_NE(error_of(no_list).find("'launch:'"), std::string::npos);
  const auto unknown = t.write("unknown.yaml", "launch:\n  - robot: {name: r}\n");
  const auto e = error_of(unknown);
  EXPECT_NE(e.find("unknown.yaml"), std::string::npos);
  EXPECT_NE(e.find("launch[0]"), std::string::npos);
  EXPECT_NE(e.find("robot"), std::string::npos);
  const auto no_plugin = t.write("noplugin.yaml",
      "launch:\n  - container:\n      name: c\n      components:\n        - package: p\n");
  EXPECT_NE(error_of(no_plugin).find("launch[0].components[0]: missing 'plugin'"), std::string::npos);
  const auto no_file = t.write("nofile.yaml",
      "launch:\n  - container:\n      name: c\n      components:\n        - {package: p, plugin: q, parameters: [nope.yaml]}\n");
  EXPECT_NE(error_of(no_file).find("'nope.yaml' not found"), std::string::npos);
  const auto bad_exec = t.write("badexec.yaml", "launch:\n  - container: {name: c, executor: fast}\n");
  EXPECT_NE(error_of(bad_exec).find("executor 'fast'"), std::string::npos);
  for (const std::string args : {"--keep-memory 0", "{keep: 0}", "[[--keep-memory, 0]]"}) {
    const auto bad_args = t.write("badargs.yaml", "launch:\n  - container: {name: c, arguments: " + args + "}\n");
    EXPECT_NE(error_of(bad_args).find("badargs.yaml: launch[0]: 'arguments' must be a list of strings"),
              std::string::npos) << args << ": " << error_of(bad_args);
  }
  const auto no_names = t.write("nonames.yaml", "launch:\n  - lifecycle_manager: {name: m}\n");
  EXPECT_NE(error_of(no_names).find("node_names"), std::string::npos);
  const auto no_cmd = t.write("nocmd.yaml", "launch:\n  - process: {name: p, cmd: []}\n");
  EXPECT_NE(error_of(no_cmd).find("'cmd'"), std::string::npos);
}

// Found by fuzz_launch_yaml (tools/fuzz.sh): yaml-cpp's own errors escaped without the file's
// name (a document that is a scalar, an entry whose key is a list, a map where a name belongs).
TEST(LaunchFile, YamlShapeErrorsNameTheFileAndTheEntity) {
  TempDir t;
  const auto scalar = t.write("scalar.yaml", "just a line of text\n");
  EXPECT_NE(error_of(scalar).find("scalar.yaml: top level"), std::string::npos) << error_of(scalar);
  const auto list_key = t.write("listkey.yaml", "launch:\n  - [a, b]: {name: x}\n");
  EXPECT_NE(error_of(list_key).find("listkey.yaml: arguments: "), std::string::npos) << error_of(list_key);
  const auto map_name = t.write("mapname.yaml", "launch:\n  - process: {name: {a: 1}, cmd: [x]}\n");
  EXPECT_NE(error_of(map_name).find("mapname.yaml: launch[0]"), std::string::npos) << error_of(map_name);
  // A manager's parameter that is a list holding a map: the runtime's refusal, with file and entity.
  const auto map_in_list = t.write("mapinlist.yaml",
      "launch:\n  - lifecycle_manager:\n      name: m\n      : d%_names: [a, b]\n      node_names: [a]\n");
  const auto e = error_of(map_in_list);
  EXPECT_NE(e.find("mapinlist.yaml: launch[0]: "), std::string::npos) << e;
  EXPECT_NE(e.find("a parameter value must be a scalar or a list"), std::string::npos) << e;
}

TEST(LaunchFile, OnExitShutdownIsReadAndOnlyShutdownIsAccepted) {
  TempDir t;
  const auto f = t.write("bringup/end.yaml",
      "launch:\n  - process: {name: report, cmd: [\"true\"], on_exit: shutdown}\n"
      "  - process: {name: other, cmd: [sleep, \"5\"]}\n");
  const auto d = load_launch_file(f);
  ASSERT_EQ(d.processes.size(), 2u);
  EXPECT_TRUE(d.processes[0].shutdown_on_exit);
  EXPECT_FALSE(d.processes[1].shutdown_on_exit);
  const auto other = t.write("bringup/restart.yaml",
      "launch:\n  - process: {name: p, cmd: [\"true\"], on_exit: restart}\n");
  EXPECT_NE(error_of(other).find("on_exit 'restart'"), std::string::npos) << error_of(other);
  const auto both = t.write("bringup/both.yaml",
      "launch:\n  - process: {name: p, cmd: [\"true\"], on_exit: shutdown, respawn: true}\n");
  EXPECT_NE(error_of(both).find("contradict"), std::string::npos) << error_of(both);
}

TEST(LaunchFile, ArgumentsAreSubstitutedWithDefaultsAndOverrides) {
  TempDir t;
  const auto f = t.write("bringup/args.yaml", R"yaml(launch:
  - arg: {name: subject, default: "1", description: held-out subject}
  - arg: {name: model}
  - arg: {name: videos, default: "[]"}
  - container:
      name: box
      namespace: /robot_$(var subject)
      components:
        - {package: p, plugin: q, name: n, parameters: [{model: "$(var model)", subject: "$(var subject)", number: $(var subject), videos: $(var videos),
                       ids: ['0510175411']}],
           remaps: {features: features_$(var subject)}}
  - process: {name: report, cmd: [afford, assist, report, --subject, "$(var subject)"]}
)yaml");
  const auto d = load_launch_file(f, {{"model", "/m/fold 1.model"}});
  ASSERT_EQ(d.arguments.size(), 3u);
  EXPECT_EQ(d.argument_values.at("subject"), "1");
  EXPECT_EQ(d.containers.at(0).name_space, "/robot_1");
  const auto& c = d.containers.at(0).components.at(0);
  EXPECT_EQ(c.inline_parameters.at("model").get<std::string>(), "/m/fold 1.model");
  EXPECT_EQ(c.inline_parameters.at("subject").get<std::string>(), "1") << "quoted: a string";
  EXPECT_EQ(c.remaps.at(0).second, "features_1");
  EXPECT_TRUE(c.inline_parameters.at("videos").get<std::vector<std::string>>().empty());
  EXPECT_EQ(c.inline_parameters.at("number").get<int64_t>(), 1) << "plain: typed";
  EXPECT_EQ(c.inline_parameters.at("ids").get<std::vector<std::string>>(), (std::vector<std::string>{"0510175411"}));
  EXPECT_EQ(d.processes.at(0).cmd.back(), "1");
  const auto three = load_launch_file(f, {{"model", "m"}, {"subject", "3"}, {"videos", "['0510175411', '1204142616']"}});
  EXPECT_EQ(three.containers.at(0).components.at(0).inline_parameters.at("videos").get<std::vector<std::string>>(),
            (std::vector<std::string>{"0510175411", "1204142616"}));
  EXPECT_EQ(three.containers.at(0).name_space, "/robot_3");
  EXPECT_EQ(three.processes.at(0).cmd.back(), "3");

  // Missing, undeclared and unknown arguments are errors naming them.
  EXPECT_NE(error_of(f).find("'model' has no default"), std::string::npos) << error_of(f);
  std::string e;
  try {
    load_launch_file(f, {{"model", "m"}, {"subjet", "3"}});
  } catch (const std::exception& x) {
    e = x.what();
  }
  EXPECT_NE(e.find("'subjet:=3' given"), std::string::npos) << e;
  const auto unknown = t.write("bringup/unknown.yaml",
      "launch:\n  - process: {name: p, cmd: [echo, \"$(var nope)\"]}\n");
  EXPECT_NE(error_of(unknown).find("no launch argument 'nope'"), std::string::npos) << error_of(unknown);
  EXPECT_EQ(afford::launch::parse_launch_arguments({"a:=1", "b:=x:=y"}).at("b"), "x:=y");
  EXPECT_THROW(afford::launch::parse_launch_arguments({"subject=3"}), std::invalid_argument);
}
