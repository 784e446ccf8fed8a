// The report writers: results.csv long form, Markdown table, confusion CSV and PNG.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <random>
#include <sstream>

#include "afford_evaluation/results.hpp"
#include "afford_test_support/mounts.hpp"
#include "afford_test_support/temp_dir.hpp"

using namespace afford::evaluation;
namespace fs = std::filesystem;

namespace {

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// A row with two folds: affordance micro 0.8 and 0.9; sub-activity absent; high-level 0.5, 0.7.
RowResult two_fold_row() {
  RowResult r;
  r.name = "object only";
  r.key = "object_only";
  for (double a : {0.8, 0.9}) {
    FoldResult f;
    Scores s;
    s.micro_p = s.micro_r = a;
    s.macro_p = a - 0.1;
    s.macro_r = a - 0.2;
    s.macro_f1 = a - 0.3;
    f.scores[kAffordance] = s;
    Scores h;
    h.micro_p = h.micro_r = a - 0.3;
    f.scores[kHighLevel] = h;
    f.confusion = {ConfusionMatrix(2), ConfusionMatrix(2), ConfusionMatrix(2)};
    f.confusion[kAffordance].add(0, 0);
    f.confusion[kAffordance].add(1, 0);
    r.folds.push_back(f);
  }
  return r;
}

using afford::testing::TempDir;

}  // namespace

TEST(Results, FiguresInPercentWithStandardError) {
  const auto fs_ = figures(two_fold_row());
  // affordance: 4 metrics; sub-activity absent; high-level: 4 metrics.
  ASSERT_EQ(fs_.size(), 8u);
  EXPECT_EQ(fs_[0].task, "affordance");
  EXPECT_EQ(fs_[0].metric, "micro");
  EXPECT_NEAR(fs_[0].value.mean, 85.0, 1e-9);
  EXPECT_NEAR(fs_[0].value.se, 5.0 / std::sqrt(2.0), 1e-9);  // pop SD 5, / sqrt(2)
  EXPECT_EQ(fs_[3].metric, "macro_f1");
  EXPECT_NEAR(fs_[3].value.mean, 55.0, 1e-9);
  EXPECT_EQ(fs_[4].task, "high-level");
}

TEST(Results, CsvMarkdownAndTable) {
  TempDir tmp;
  const std::vector<RowResult> rows{two_fold_row()};
  write_results_csv(tmp.path / "results.csv", rows);
  const auto csv = slurp(tmp.path / "results.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "row,task,metric,mean,se");
  EXPECT_NE(csv.find("object only,affordance,micro,85.0000,3.5355"), std::string::npos) << csv;
  EXPECT_EQ(csv.find("sub-activity"), std::string::npos);

  const auto md = markdown_table(rows);
  EXPECT_NE(md.find("| object only | 85.0 ± 3.5 | 75.0 ± 3.5 | 65.0 ± 3.5 | - | - | - | 55.0 ± 3.5"),
            std::string::npos) << md;
  std::ostringstream table;
  print_table(table, rows);
  // Every row line starts with its name.
  EXPECT_NE(table.str().find("\nobject only "), std::string::npos) << table.str();
}

TEST(Results, ConfusionCsvAndPng) {
  TempDir tmp;
  ConfusionMatrix m(3);
  m.add(0, 0);
  m.add(0, 2);  // truly 0, predicted 2
  m.add(1, -1);
  const std::vector<std::string> names{"a", "b", "c"};
  write_confusion_csv(tmp.path / "c.csv", m, names);
  const auto csv = slurp(tmp.path / "c.csv");
  EXPECT_NE(csv.find("rows = predicted, columns = true"), std::string::npos);
  EXPECT_NE(csv.find("predicted\\true,a,b,c\n"), std::string::npos);
  EXPECT_NE(csv.find("\nc,1,0,0\n"), std::string::npos) << csv;  // row c = predicted c
  EXPECT_NE(csv.find("\n(none),0,1,0\n"), std::string::npos) << csv;
  write_confusion_png(tmp.path / "c.png", m, names, "test");
  const auto png = slurp(tmp.path / "c.png");
  ASSERT_GT(png.size(), 8u);
  EXPECT_EQ(png.substr(1, 3), "PNG");
  EXPECT_THROW(write_confusion_csv(tmp.path / "x.csv", m, {"a"}), std::invalid_argument);
}

// Results on a full disk (a tiny tmpfs, filled) or in a read-only folder: each writer throws an
// error naming its file and the reason, and no file is left under the final name.
TEST(Results, AFullDiskOrReadOnlyFolderLeavesNoResultFile) {
  const auto why = afford::testing::why_no_private_mounts();
  if (!why.empty()) GTEST_SKIP() << why;
  TempDir tmp;
  ConfusionMatrix m(3);
  m.add(0, 0);
  const std::vector<std::string> names{"a", "b", "c"};
  const std::vector<RowResult> rows{two_fold_row()};
  for (const bool read_only : {false, true}) {
    const int status = afford::testing::in_private_mount(tmp.path, "size=4k", read_only, [&] {
      if (!read_only) {  // fill the 4 KiB
        std::ofstream fill(tmp.path / "fill", std::ios::binary);
        fill << std::string(8192, 'x');
      }
      const std::string reason = read_only ? "Read-only file system" : "No space left on device";
      int code = 20;
      for (const auto& [name, write] : std::vector<std::pair<std::string, std::function<void()>>>{
               {"results.csv", [&] { write_results_csv(tmp.path / "results.csv", rows); }},
               {"c.csv", [&] { write_confusion_csv(tmp.path / "c.csv", m, names); }},
               {"c.png", [&] { write_confusion_png(tmp.path / "c.png", m, names, "t"); }}}) {
        ++code;
        try {
          write();
          return code;  // 21..23: written
        } catch (const std::runtime_error& e) {
          const std::string what = e.what();
          if (what.find((tmp.path / name).string()) == std::string::npos) return code + 10;
          if (what.find(reason) == std::string::npos) return code + 20;
        }
        if (fs::exists(tmp.path / name)) return code + 30;
      }
      return 0;
    });
    EXPECT_EQ(status, 0) << (read_only ? "read-only" : "full")
                         << ": 2k written, 3k path not named, 4k wrong reason, 5k file left "
                            "(k = 1 results.csv, 2 c.csv, 3 c.png), 9x mount failed";
  }
}
