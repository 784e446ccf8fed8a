// The container's MemoryKeeper, measured on this process's own /proc/self/status: freed heap
// pages go back to the OS (not while the heap holds less free than the threshold), a mapped Fast DDS segment is claimed whole (and only Fast DDS's), a
// mapping longer than its file is read no further than the file, and the thread stops at once;
// the container refuses a period that is not seconds.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <malloc.h>
#include <sys/mman.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <thread>
#include <string>
#include <vector>

#include "afford_composition/memory_keeper.hpp"
#include "afford_test_support/run_command.hpp"

using namespace std::chrono_literals;
using afford::composition::is_fastdds_shared_memory;
using afford::composition::keep_memory_once;
using afford::composition::MemoryKeeper;
using afford::composition::MemoryKeeperOptions;

namespace {

constexpr size_t kMiB = 1 << 20;

// A field of /proc/self/status in KiB.
long status_kib(const std::string& key) {
  std::ifstream in("/proc/self/status");
  std::string word;
  while (in >> word) {
    if (word == key) {
      long kib = 0;
      in >> kib;
      return kib;
    }
    std::getline(in, word);
  }
  ADD_FAILURE() << "no " << key << " in /proc/self/status";
  return 0;
}

// A file in /dev/shm of `bytes`, mapped read-only and shared (as Fast DDS maps a peer's segment),
// never touched; removed with the object.
struct MappedShmFile {
  std::string path;
  void* data = MAP_FAILED;
  size_t mapped = 0;
  MappedShmFile(const std::string& name, size_t file_bytes, size_t mapped_bytes)
      : path("/dev/shm/" + name + std::to_string(::getpid())), mapped(mapped_bytes) {
    const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_TRUNC, 0600);
    if (fd < 0 || ::ftruncate(fd, static_cast<off_t>(file_bytes)) != 0) {
      ADD_FAILURE() << "cannot create " << path << ": " << std::strerror(errno);
    } else {
      data = ::mmap(nullptr, mapped, PROT_READ, MAP_SHARED, fd, 0);
      EXPECT_NE(data, MAP_FAILED) << std::strerror(errno);
    }
    if (fd >= 0) ::close(fd);
  }
  ~MappedShmFile() {
    if (data != MAP_FAILED) ::munmap(data, mapped);
    ::unlink(path.c_str());
  }
};

MemoryKeeperOptions only_segments() {
  MemoryKeeperOptions o;
  o.trim_heap = false;
  return o;
}

}  // namespace

TEST(MemoryKeeper, KnowsFastddsSharedMemoryByName) {
  EXPECT_TRUE(is_fastdds_shared_memory("/dev/shm/fastrtps_3a5bd4c1f7e2a901"));
  EXPECT_TRUE(is_fastdds_shared_memory("/dev/shm/fastrtps_port7413"));
  EXPECT_TRUE(is_fastdds_shared_memory("/dev/shm/fast_datasharing_01.0f.78.fd_0.0.11.3"));
  EXPECT_FALSE(is_fastdds_shared_memory("/dev/shm/fastrtps_3a5bd4c1f7e2a901 (deleted)"));
  EXPECT_FALSE(is_fastdds_shared_memory("/dev/shm/sem.fastrtps_port7413_mutex"));
  EXPECT_FALSE(is_fastdds_shared_memory("/dev/shm/pulse-shm-1234"));
  EXPECT_FALSE(is_fastdds_shared_memory("/tmp/fastrtps_3a5bd4c1f7e2a901"));
  EXPECT_FALSE(is_fastdds_shared_memory("[heap]"));
  EXPECT_FALSE(is_fastdds_shared_memory(""));
}

TEST(MemoryKeeper, ClaimsAMappedFastddsSegmentWholeAndNothingElse) {
  MappedShmFile segment("fastrtps_afford_test_", 8 * kMiB, 8 * kMiB);
  MappedShmFile other("afford_test_other_", 8 * kMiB, 8 * kMiB);
  ASSERT_NE(segment.data, MAP_FAILED);
  ASSERT_NE(other.data, MAP_FAILED);
  const long before = status_kib("RssShmem:");
  const auto round = keep_memory_once(only_segments());
  const long after = status_kib("RssShmem:");
  const size_t pages = 8 * kMiB / static_cast<size_t>(::sysconf(_SC_PAGESIZE));
  EXPECT_GE(round.segments, 1u);
  EXPECT_GE(round.pages_touched, pages);
  // The segment's 8 MiB now count; the other file's would make it 16.
  EXPECT_GE(after - before, 8 * 1024 - 64);
  EXPECT_LT(after - before, 12 * 1024);
  EXPECT_FALSE(round.trimmed);
  // A second round finds the pages there: nothing more counts.
  keep_memory_once(only_segments());
  EXPECT_LT(status_kib("RssShmem:") - after, 1024);
}

TEST(MemoryKeeper, LeavesTheAnonymousMappingAfterASegmentAlone) {
  // /proc/self/maps lists an anonymous mapping without a path; read as the segment before it,
  // a thread stack beside a segment was read whole (9 stacks, 72 MB, in a soak).
  MappedShmFile segment("fastrtps_afford_test_beside_", 8 * kMiB, 8 * kMiB);
  ASSERT_NE(segment.data, MAP_FAILED);
  ASSERT_EQ(::munmap(segment.data, segment.mapped), 0);
  // 16 MiB anonymous, untouched, then the segment mapped over its first half.
  void* both = ::mmap(nullptr, 16 * kMiB, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  ASSERT_NE(both, MAP_FAILED);
  const int fd = ::open(segment.path.c_str(), O_RDONLY);
  ASSERT_GE(fd, 0);
  segment.data = ::mmap(both, 8 * kMiB, PROT_READ, MAP_SHARED | MAP_FIXED, fd, 0);
  ::close(fd);
  ASSERT_EQ(segment.data, both);
  const long before = status_kib("RssAnon:");
  keep_memory_once(only_segments());
  EXPECT_LT(status_kib("RssAnon:") - before, 2 * 1024);
  ::munmap(static_cast<char*>(both) + 8 * kMiB, 8 * kMiB);
}

TEST(MemoryKeeper, ReadsAMappingNoFurtherThanItsFile) {
  // Two pages mapped over a one-page file: the second page would be SIGBUS if read.
  const size_t page = static_cast<size_t>(::sysconf(_SC_PAGESIZE));
  MappedShmFile segment("fastrtps_afford_test_short_", page, 2 * page);
  ASSERT_NE(segment.data, MAP_FAILED);
  const auto round = keep_memory_once(only_segments());  // would die here if it read too far
  EXPECT_GE(round.segments, 1u);
  EXPECT_GE(round.pages_touched, 1u);
}

TEST(MemoryKeeper, GivesFreedHeapPagesBack) {
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
  // Their allocator replaces glibc's malloc: mallopt and malloc_trim have nothing to act on.
  GTEST_SKIP() << "built with ASan or TSan, whose allocator replaces glibc's malloc here";
#endif
  // As the container: large blocks stay in the heap and glibc trims nothing on its own.
  ASSERT_EQ(mallopt(M_MMAP_THRESHOLD, 16 << 20), 1);
  ASSERT_EQ(mallopt(M_TRIM_THRESHOLD, 256 << 20), 1);
  std::vector<char*> blocks;
  for (int i = 0; i < 40; ++i) {
    blocks.push_back(static_cast<char*>(std::malloc(kMiB)));
    ASSERT_NE(blocks.back(), nullptr);
    std::memset(blocks.back(), 1, kMiB);
  }
  // A block above them, so the freed ones are inside the heap, not at its top.
  char* keep = static_cast<char*>(std::malloc(4096));
  std::memset(keep, 1, 4096);
  const long in_use = status_kib("RssAnon:");
  for (char* b : blocks) std::free(b);
  const long freed = status_kib("RssAnon:");
  EXPECT_GT(freed, in_use - 8 * 1024) << "glibc returned the blocks by itself: the test shows nothing";
  MemoryKeeperOptions o;
  o.claim_shared_segments = false;
  // Less free than the threshold: left alone.
  o.trim_above_bytes = size_t{1} << 40;
  const auto kept = keep_memory_once(o);
  EXPECT_FALSE(kept.trimmed);
  EXPECT_GE(kept.heap_free_bytes, 40 * kMiB);
  EXPECT_GT(status_kib("RssAnon:"), freed - 2 * 1024);
  o.trim_above_bytes = 8 * kMiB;
  const auto round = keep_memory_once(o);
  const long trimmed = status_kib("RssAnon:");
  EXPECT_TRUE(round.trimmed);
  EXPECT_EQ(round.segments, 0u);
  EXPECT_LT(trimmed, freed - 30 * 1024) << "RssAnon " << freed << " -> " << trimmed << " KiB";
  std::free(keep);
}

TEST(MemoryKeeper, StopsAtOnceWhenDestroyed) {
  const auto start = std::chrono::steady_clock::now();
  {
    MemoryKeeperOptions o;
    o.period = std::chrono::hours(1);
    MemoryKeeper keeper(o);
    std::this_thread::sleep_for(20ms);
  }
  EXPECT_LT(std::chrono::steady_clock::now() - start, 2s);
}

TEST(MemoryKeeper, RefusesAPeriodThatIsNotPositive) {
  for (const auto period : {std::chrono::milliseconds(0), std::chrono::milliseconds(-5)}) {
    MemoryKeeperOptions o;
    o.period = period;
    EXPECT_THROW(MemoryKeeper keeper(o), std::invalid_argument) << period.count() << " ms";
  }
}

TEST(MemoryKeeper, ContainerRefusesAPeriodThatIsNotSeconds) {
  for (const std::string bad : {"soon", "-1", "2s", "0.0004", "0.05"}) {
    const auto r = afford::testing::run_command("ROS_DOMAIN_ID=73 " AFFORD_CONTAINER_BIN " --keep-memory " + bad);
    EXPECT_EQ(r.code, 1) << r.out;
    EXPECT_NE(r.out.find("--keep-memory takes 0 (off) or seconds >= 0.1, not '" + bad + "'"), std::string::npos) << r.out;
  }
}
