#include "afford_composition/memory_keeper.hpp"

#include <malloc.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

namespace afford::composition {

namespace {

// Fast DDS 2.x names its SHM transport's segments and port queues fastrtps_*, its data-sharing
// pools fast_datasharing_* (fastdds/rtps/transport/shared_mem, rtps/DataSharing).
constexpr const char* kShmFolder = "/dev/shm/";
constexpr const char* kFastddsPrefixes[] = {"fastrtps_", "fast_datasharing_"};

struct Mapping {
  uintptr_t begin = 0;
  uintptr_t end = 0;
  uint64_t offset = 0;
  std::string path;
};

// One /proc/self/maps line: "begin-end perms offset dev inode path"; readable mappings only.
bool parse_readable_mapping(const std::string& line, Mapping& out) {
  std::istringstream in(line);
  std::string range, perms, offset, dev, inode;
  if (!(in >> range >> perms >> offset >> dev >> inode)) return false;
  if (perms.empty() || perms[0] != 'r') return false;
  // An anonymous mapping has no path: getline at the end of the line would leave the last one.
  out.path.clear();
  std::getline(in >> std::ws, out.path);
  const auto dash = range.find('-');
  if (dash == std::string::npos) return false;
  out.begin = std::stoull(range.substr(0, dash), nullptr, 16);
  out.end = std::stoull(range.substr(dash + 1), nullptr, 16);
  out.offset = std::stoull(offset, nullptr, 16);
  return out.end > out.begin;
}

// Faults every page of the mapping in, no further than the file's end (a page past it would be
// SIGBUS). The kernel does it (MADV_POPULATE_READ, Linux 5.14): reading the pages ourselves
// would race, in the C++ sense, with Fast DDS's threads writing samples into our own segment.
// Older kernels (EINVAL: the advice is unknown): one byte read a page.
size_t touch_pages(const Mapping& m) {
  struct stat st {};
  if (::stat(m.path.c_str(), &st) != 0 || static_cast<uint64_t>(st.st_size) <= m.offset) return 0;
  const uint64_t in_file = static_cast<uint64_t>(st.st_size) - m.offset;
  const uintptr_t end = m.begin + std::min<uint64_t>(m.end - m.begin, in_file);
  const auto page = static_cast<uintptr_t>(::sysconf(_SC_PAGESIZE));
  const size_t pages = (end - m.begin + page - 1) / page;
#ifdef MADV_POPULATE_READ
  if (::madvise(reinterpret_cast<void*>(m.begin), end - m.begin, MADV_POPULATE_READ) == 0) return pages;
  if (errno != EINVAL) return 0;  // e.g. the file shrank under us: reading would be SIGBUS
#endif
  for (uintptr_t p = m.begin; p < end; p += page) {
    (void)*reinterpret_cast<const volatile unsigned char*>(p);
  }
  return pages;
}

}  // namespace

bool is_fastdds_shared_memory(const std::string& mapped_path) {
  const std::string folder = kShmFolder;
  if (mapped_path.compare(0, folder.size(), folder) != 0) return false;
  // A segment whose file is gone is left alone: its owner has ended.
  if (mapped_path.find(" (deleted)") != std::string::npos) return false;
  const std::string name = mapped_path.substr(folder.size());
  for (const char* prefix : kFastddsPrefixes) {
    if (name.rfind(prefix, 0) == 0) return true;
  }
  return false;
}

MemoryKeeperRound keep_memory_once(const MemoryKeeperOptions& options) {
  MemoryKeeperRound round;
  if (options.claim_shared_segments) {
    std::ifstream maps("/proc/self/maps");
    std::string line;
    while (std::getline(maps, line)) {
      Mapping m;
      if (!parse_readable_mapping(line, m) || !is_fastdds_shared_memory(m.path)) continue;
      ++round.segments;
      round.pages_touched += touch_pages(m);
    }
  }
  if (options.trim_heap) {
    // mallinfo2 walks every free chunk under the arena's lock: only when asked.
    if (options.trim_above_bytes > 0) round.heap_free_bytes = ::mallinfo2().fordblks;
    if (round.heap_free_bytes >= options.trim_above_bytes) round.trimmed = ::malloc_trim(0) == 1;
  }
  return round;
}

namespace {
// A period of 0 would make run() a busy loop of /proc walks and trims.
MemoryKeeperOptions checked(MemoryKeeperOptions options) {
  if (options.period <= std::chrono::milliseconds(0))
    throw std::invalid_argument("MemoryKeeper: the period must be positive, not " +
                                std::to_string(options.period.count()) + " ms");
  return options;
}
}  // namespace

MemoryKeeper::MemoryKeeper(MemoryKeeperOptions options)
    : options_(checked(options)), thread_([this] { run(); }) {}

MemoryKeeper::~MemoryKeeper() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  thread_.join();
}

void MemoryKeeper::run() {
  std::unique_lock<std::mutex> lock(mutex_);
  while (!stop_) {
    lock.unlock();
    keep_memory_once(options_);
    lock.lock();
    wake_.wait_for(lock, options_.period, [this] { return stop_; });
  }
}

}  // namespace afford::composition
