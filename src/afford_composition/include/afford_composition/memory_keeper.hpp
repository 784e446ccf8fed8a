// Keeps a long-running container's resident memory flat, so that a burst leaves no step behind.
//
// Two things grow a camera container's RSS for good after a backlog (measured with `afford
// bench soak` and a 300 ms SIGSTOP of the container; tools/afford/README.md):
// - the heap: the history payloads a burst needed are freed when their samples go (the
//   DYNAMIC_RESERVE history policy, afford_runtime's qos.cpp), but glibc keeps freed pages in
//   the process (the container even asks it to, to reuse frame buffers: M_TRIM_THRESHOLD), so
//   the heap stays at its largest. malloc_trim(0) gives every free page back to the OS, in
//   every arena;
// - Fast DDS's shared-memory segments (fixed size, mapped whole from every peer): a page counts
//   once the process first touches it, and a burst spreads samples over pages never used before.
//   Touching every page of each mapped segment once claims what a burst would claim, up front:
//   the segments' size bounds it, and later bursts add nothing.
// A thread does both every `period`, for segments of peers that join later as well; the heap is
// trimmed only when it holds enough free to matter.
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <mutex>
#include <string>
#include <thread>

namespace afford::composition {

struct MemoryKeeperOptions {
  std::chrono::milliseconds period{1000};
  bool trim_heap = true;
  // Trim only when the heap holds at least this much free (mallinfo2's fordblks): a trim gives
  // back the pages of every free chunk, which the next allocations fault in again, so trimming
  // a heap that holds little free only slows its owner (every second, it made the labeling
  // stage's MAP inference 25 % slower and its p99 latency twice as long: `afford bench
  // pipeline`). A burst of camera frames frees tens of MB.
  size_t trim_above_bytes = 8u << 20;
  bool claim_shared_segments = true;
};

// What one round did (for tests and logs).
struct MemoryKeeperRound {
  size_t segments = 0;        // shared-memory segments of Fast DDS mapped in this process
  size_t pages_touched = 0;   // their pages read this round
  size_t heap_free_bytes = 0;  // free in the heap before the trim
  bool trimmed = false;        // malloc_trim gave memory back
};

// Whether a mapped file is one of Fast DDS's shared-memory files (its SHM transport's segments
// and port queues, its data-sharing pools): their names begin with these in /dev/shm.
bool is_fastdds_shared_memory(const std::string& mapped_path);

// One round, on the calling thread: read one byte of every page of every Fast DDS segment
// mapped in this process (/proc/self/maps), then trim the heap if it holds trim_above_bytes free.
MemoryKeeperRound keep_memory_once(const MemoryKeeperOptions& options);

// Runs keep_memory_once every `period` on its own thread until destroyed.
class MemoryKeeper {
 public:
  explicit MemoryKeeper(MemoryKeeperOptions options = {});
  ~MemoryKeeper();
  MemoryKeeper(const MemoryKeeper&) = delete;
  MemoryKeeper& operator=(const MemoryKeeper&) = delete;

 private:
  void run();

  MemoryKeeperOptions options_;
  std::mutex mutex_;
  std::condition_variable wake_;
  bool stop_ = false;
  std::thread thread_;
};

}  // namespace afford::composition
