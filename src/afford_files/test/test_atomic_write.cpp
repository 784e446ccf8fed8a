// write_file_atomically on real file systems: a replaced file is whole, and a write that fails
// — a full disk (a 64 KiB tmpfs), a read-only folder (a read-only tmpfs), a missing folder —
// throws an error naming the final path and the system's reason, leaves the final name as it
// was and leaves no temporary behind. The mounts live in a private mount namespace of a forked
// child (as root; skipped with a message otherwise), so nothing outside the test sees them.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "afford_files/atomic_write.hpp"
#include "afford_test_support/mounts.hpp"
#include "afford_test_support/temp_dir.hpp"

namespace fs = std::filesystem;
using afford::files::AtomicFile;
using afford::files::FileWriteError;
using afford::files::write_file_atomically;

namespace {

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::size_t entries(const fs::path& dir) {
  return static_cast<std::size_t>(std::distance(fs::directory_iterator(dir), fs::directory_iterator()));
}

}  // namespace

TEST(AtomicWrite, WritesAndReplacesWholeLeavingNoTemporary) {
  afford::testing::TempDir d;
  const auto file = d / "results.csv";
  write_file_atomically(file, "old\n");
  EXPECT_EQ(read(file), "old\n");
  AtomicFile f(file);
  f.stream() << "new," << 42 << "\n";
  EXPECT_EQ(read(file), "old\n") << "nothing is written before commit";
  f.commit();
  EXPECT_EQ(read(file), "new,42\n");
  EXPECT_EQ(entries(d.path), 1u);
}

TEST(AtomicWrite, AnUncommittedFileWritesNothing) {
  afford::testing::TempDir d;
  { AtomicFile f(d / "model.txt"); f.stream() << "half"; }
  EXPECT_EQ(entries(d.path), 0u);
}

TEST(AtomicWrite, AMissingFolderIsAnErrorNamingThePath) {
  afford::testing::TempDir d;
  const auto file = d / "no_such_folder" / "x.txt";
  try {
    write_file_atomically(file, "x");
    FAIL() << "no error";
  } catch (const FileWriteError& e) {
    EXPECT_EQ(e.file(), file);
    EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("No such file or directory"), std::string::npos) << e.what();
  }
}

TEST(AtomicWrite, AFullDiskFailsClearlyAndKeepsTheOldFile) {
  const auto why = afford::testing::why_no_private_mounts();
  if (!why.empty()) GTEST_SKIP() << why;
  afford::testing::TempDir d;
  const int status = afford::testing::in_private_mount(d.path, "size=64k", false, [&] {
    const auto file = d / "model.txt";
    write_file_atomically(file, "the previous model\n");
    try {
      write_file_atomically(file, std::string(1 << 20, 'w'));  // 1 MiB onto 64 KiB
      return 10;
    } catch (const FileWriteError& e) {
      if (std::string(e.what()).find(file.string()) == std::string::npos) return 11;
      if (e.reason() != "No space left on device") return 12;
    }
    if (read(file) != "the previous model\n") return 13;
    if (entries(d.path) != 1) return 14;  // no temporary left
    return 0;
  });
  EXPECT_EQ(status, 0) << "10: no error, 11: path not named, 12: wrong reason, 13: old file "
                          "changed, 14: temporary left (9x: the mount could not be made)";
}

TEST(AtomicWrite, AReadOnlyFolderFailsClearlyAndCreatesNothing) {
  const auto why = afford::testing::why_no_private_mounts();
  if (!why.empty()) GTEST_SKIP() << why;
  afford::testing::TempDir d;
  const int status = afford::testing::in_private_mount(d.path, "size=64k", true, [&] {
    try {
      write_file_atomically(d / "results.csv", "x\n");
      return 10;
    } catch (const FileWriteError& e) {
      if (e.reason() != "Read-only file system") return 12;
    }
    return entries(d.path) == 0 ? 0 : 14;
  });
  EXPECT_EQ(status, 0);
}

TEST(AtomicWrite, ShellHelpersMakeAFullAndAReadOnlyFolder) {
  const auto why = afford::testing::why_no_private_mounts();
  if (!why.empty()) GTEST_SKIP() << why;
  afford::testing::TempDir d;
  using afford::testing::run_command;
  const auto full = run_command(afford::testing::on_full_disk(
      d.path.string(), 64, "head -c 1000000 /dev/zero > '" + d.path.string() + "/big'"));
  EXPECT_NE(full.code, 0);
  EXPECT_NE(full.out.find("No space left on device"), std::string::npos) << full.out;
  const auto ro = run_command(afford::testing::on_read_only(
      d.path.string(), "touch '" + d.path.string() + "/x'"));
  EXPECT_NE(ro.code, 0);
  EXPECT_NE(ro.out.find("Read-only file system"), std::string::npos) << ro.out;
  EXPECT_EQ(entries(d.path), 0u) << "the mounts were private to the command";
}
