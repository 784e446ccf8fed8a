// `afford dataset info|labels` as a user runs it: on the real data it prints the README's counts,
// on a bad path it fails with a clear message and a non-zero exit.
#include <array>
#include <cstdio>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include <afford_test_support/run_command.hpp>

#include <afford_test_support/cad120.hpp>

namespace {

using Result = afford::testing::CommandResult;

Result run(const std::string& args) {
  return afford::testing::run_command(std::string(AFFORD_BIN) + " " + args);
}

bool contains(const std::string& s, const std::string& what) { return s.find(what) != std::string::npos; }

}  // namespace

TEST(DatasetVerb, InfoOnGroundTruth) {
  AFFORD_REQUIRE_CAD120(folder, "features/groundtruth");
  const Result r = run("dataset info '" + folder.string() + "'");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_TRUE(contains(r.out, "videos     125")) << r.out;
  EXPECT_TRUE(contains(r.out, "segments   1194")) << r.out;
  EXPECT_TRUE(contains(r.out, "1: 36  2: 51  3: 24  4: 10  5: 4")) << r.out;
  EXPECT_TRUE(contains(r.out, "0505003751")) << r.out;  // in no subject, noted
  EXPECT_TRUE(contains(r.out, "making_cereal")) << r.out;
}

TEST(DatasetVerb, LabelsOnAnnotations) {
  AFFORD_REQUIRE_CAD120(folder, "annotations");
  const Result r = run("dataset labels '" + folder.string() + "'");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_TRUE(contains(r.out, "videos     124")) << r.out;
  EXPECT_TRUE(contains(r.out, "segments   1191")) << r.out;
}

TEST(DatasetVerb, BadPaths) {
  Result r = run("dataset info /nonexistent/features");
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_TRUE(contains(r.out, "no such file or folder: /nonexistent/features")) << r.out;
  // A file that is not a MAT file.
  const std::string junk = ::testing::TempDir() + "afford_not_a.mat";
  std::ofstream(junk) << "hello";
  r = run("dataset info " + junk);
  EXPECT_EQ(r.code, 1) << r.out;
  EXPECT_TRUE(contains(r.out, "not a MATLAB v5 file")) << r.out;
  std::remove(junk.c_str());
  r = run("dataset --help");
  EXPECT_EQ(r.code, 0);
  EXPECT_TRUE(contains(r.out, "info")) << r.out;
}
