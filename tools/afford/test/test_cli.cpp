// Runs the installed-to-be `afford` binary as a user would and checks what it prints.
#include <gtest/gtest.h>

#include <afford_test_support/run_command.hpp>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace {

using Run = afford::testing::CommandResult;

Run run(const std::string& args) {
  return afford::testing::run_command(std::string(AFFORD_BIN) + " " + args);
}

TEST(AffordCli, VersionFlagPrintsVersion) {
  auto r = run("--version");
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.out.find("afford 0."), std::string::npos) << r.out;
}

TEST(AffordCli, HelpListsVerbs) {
  auto r = run("--help");
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.out.find("version"), std::string::npos) << r.out;
}

TEST(AffordCli, NoVerbIsAnErrorWithUsage) {
  auto r = run("");
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.out.find("subcommand"), std::string::npos) << r.out;
}

TEST(AffordCli, UnknownVerbIsRejected) {
  auto r = run("frobnicate");
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.out.find("frobnicate"), std::string::npos) << r.out;
}

TEST(AffordCli, EveryVerbHasHelp) {
  auto r = run("version --help");
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.out.find("Usage"), std::string::npos) << r.out;
}

}  // namespace
