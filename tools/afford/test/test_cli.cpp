// Runs the installed-to-be `afford` binary as a user would and checks what it prints.
#include <gtest/gtest.h>

#include <afford_test_support/run_command.hpp>
#include <afford_test_support/temp_dir.hpp>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <fstream>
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

// The benchmark verbs refuse bad input before they start any work (no data read, no process or
// DDS participant started), with a message naming what is wrong.
TEST(AffordCli, BenchVerbsExplainThemselves) {
  const auto evaluate = run("bench evaluate --help");
  EXPECT_EQ(evaluate.code, 0);
  for (const char* word : {"FEATURES_FOLDER", "--rows", "--jobs", "--folds", "--cache", "--max-iterations",
                           "--activity-training", "--verbose", "baseline"})
    EXPECT_NE(evaluate.out.find(word), std::string::npos) << word << ": " << evaluate.out;
  const auto bringup = run("bench bringup --help");
  EXPECT_EQ(bringup.code, 0);
  for (const char* word : {"--runs", "--phases", "--launch", "baseline"})
    EXPECT_NE(bringup.out.find(word), std::string::npos) << word << ": " << bringup.out;
}

TEST(AffordCli, BenchEvaluateNamesTheMissingFeaturesFolder) {
  afford::testing::TempDir tmp;
  const auto missing = (tmp.path / "no_such_features").string();
  const auto r = run("bench evaluate " + missing);
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("no CAD-120 features at " + missing), std::string::npos) << r.out;
}

TEST(AffordCli, BenchEvaluateRejectsBadOptions) {
  afford::testing::TempDir tmp;
  const auto rows = run("bench evaluate " + tmp.path.string() + " --rows full,bogus");
  EXPECT_EQ(rows.code, 2) << rows.out;
  EXPECT_NE(rows.out.find("unknown row 'bogus'"), std::string::npos) << rows.out;
  const auto activity = run("bench evaluate " + tmp.path.string() + " --activity-training sometimes");
  EXPECT_EQ(activity.code, 2) << activity.out;
  EXPECT_NE(activity.out.find("--activity-training"), std::string::npos) << activity.out;
  EXPECT_NE(activity.out.find("sometimes"), std::string::npos) << activity.out;
}

TEST(AffordCli, BenchBringupRefusesBadRunsAndLaunchFiles) {
  const auto zero = run("bench bringup --runs 0");
  EXPECT_NE(zero.code, 0);
  EXPECT_NE(zero.out.find("--runs"), std::string::npos) << zero.out;

  afford::testing::TempDir tmp;
  const auto absent = (tmp.path / "absent.yaml").string();
  const auto missing = run("bench bringup --launch " + absent);
  EXPECT_NE(missing.code, 0);
  EXPECT_NE(missing.out.find(absent), std::string::npos) << missing.out;

  // A launch without a lifecycle manager has no bring-up to time.
  const auto unmanaged = (tmp.path / "unmanaged.yaml").string();
  std::ofstream(unmanaged) << "launch:\n  - container:\n      name: c\n";
  const auto r = run("bench bringup --launch " + unmanaged);
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find(unmanaged), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("exactly one lifecycle_manager"), std::string::npos) << r.out;
}

}  // namespace
