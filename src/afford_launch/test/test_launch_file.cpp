// Launch-file parsing: every entity kind, parameter files resolved beside the file or in its
// parent's config/, and malformed files rejected with the file and the entity in the message.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "afford_launch/launch_file.hpp"

namespace fs = std::filesystem;
using afford::launch::load_launch_file;

namespace {
struct TempDir {
  fs::path dir = fs::temp_directory_path() / ("afford_launch_test_" + std::to_string(getpid()));
  TempDir() { fs::create_directories(dir / "bringup"); fs::create_directories(dir / "config"); }
  ~TempDir() { fs::remove_all(dir); }
  std::string write(const std::string& rel, const std::string& text) {
    std::ofstream(dir / rel) << text;
    return (dir / rel).string();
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
  const auto no_names = t.write("nonames.yaml", "launch:\n  - lifecycle_manager: {name: m}\n");
  EXPECT_NE(error_of(no_names).find("node_names"), std::string::npos);
  const auto no_cmd = t.write("nocmd.yaml", "launch:\n  - process: {name: p, cmd: []}\n");
  EXPECT_NE(error_of(no_cmd).find("'cmd'"), std::string::npos);
}
