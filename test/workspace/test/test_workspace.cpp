// The workspace's own promises: colcon.meta gives every package the build options, .ci/run runs
// the README's test command exactly, and the setup script knows what it installs.
#include <gtest/gtest.h>

#include <afford_test_support/run_command.hpp>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

const fs::path kWorkspace = AFFORD_WORKSPACE_DIR;

std::string read(const fs::path& p) {
  std::ifstream in(p);
  EXPECT_TRUE(in.good()) << "cannot read " << p;
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Names of every colcon package in the workspace (folders with a package.xml, outside build dirs).
std::vector<std::string> package_names() {
  std::vector<std::string> names;
  const std::regex name_re("<name>([^<]+)</name>");
  for (const char* top : {"src", "interfaces", "tools", "test"}) {
    for (auto it = fs::recursive_directory_iterator(kWorkspace / top);
         it != fs::recursive_directory_iterator(); ++it) {
      if (it->path().filename() != "package.xml") continue;
      std::smatch m;
      const std::string xml = read(it->path());
      if (std::regex_search(xml, m, name_re)) names.push_back(m[1]);
    }
  }
  return names;
}

std::string run(const std::string& cmd, int* code) {
  auto r = afford::testing::run_command(cmd);
  *code = r.code;
  return r.out;
}

TEST(Workspace, EveryPackageHasBuildOptionsInColconMeta) {
  const std::string meta = read(kWorkspace / "colcon.meta");
  const auto names = package_names();
  ASSERT_GE(names.size(), 3u) << "found too few packages under " << kWorkspace;
  for (const auto& name : names) {
    const auto at = meta.find("\"" + name + "\"");
    ASSERT_NE(at, std::string::npos) << name << " is missing from colcon.meta";
    const auto entry = meta.substr(at, meta.find('}', at) - at);
    EXPECT_NE(entry.find("-DCMAKE_BUILD_TYPE=Release"), std::string::npos) << name;
    EXPECT_NE(entry.find("-DAFFORD_WARNINGS=ON"), std::string::npos) << name;
    EXPECT_NE(entry.find("-DCMAKE_CXX_STANDARD=17"), std::string::npos) << name;
  }
}

TEST(Workspace, CiRunsTheReadmeTestCommandExactly) {
  const std::string readme = read(kWorkspace / "README.md");
  const std::string ci = read(kWorkspace / ".ci/run");
  // Command 2 is the README's command line that runs colcon test.
  std::istringstream lines(readme);
  std::string line, command;
  while (std::getline(lines, line)) {
    if (line.find("colcon test") != std::string::npos && line.find("bash tools/setup.sh") != std::string::npos) {
      command = line.substr(line.find_first_not_of(' '));
      break;
    }
  }
  ASSERT_FALSE(command.empty()) << "README.md has no test command line";
  EXPECT_NE(ci.find("\n" + command + "\n"), std::string::npos)
      << ".ci/run does not run the README's command:\n  " << command;
}

TEST(Workspace, SetupScriptListsTheCorePackages) {
  int code = -1;
  const std::string list = run("bash " + (kWorkspace / "tools/setup.sh").string() + " --list", &code);
  ASSERT_EQ(code, 0) << list;
  for (const char* pkg : {"libfastrtps-dev", "fastddsgen", "libglpk-dev", "libmatio-dev",
                          "libpcl-dev", "libopencv-dev", "libeigen3-dev", "libgtest-dev",
                          "libbenchmark-dev", "libcli11-dev", "python3-colcon-ros"}) {
    EXPECT_NE(list.find(std::string(pkg) + "\n"), std::string::npos) << pkg << " not in setup.sh";
  }
}

TEST(Workspace, SetupScriptIsQuickWhenEverythingIsInstalled) {
  // The tests run after setup, so every package is present: the script must only check.
  int code = -1;
  const std::string out = run("bash " + (kWorkspace / "tools/setup.sh").string(), &code);
  EXPECT_EQ(code, 0) << out;
  EXPECT_NE(out.find("all "), std::string::npos) << out;
  EXPECT_EQ(out.find("installing"), std::string::npos) << out;
}

}  // namespace
