// Keeps a long-running container's resident memory flat, so that a burst leaves no step behind.
//
// Two things grow a camera container's RSS for good after a backlog (measured with `afford
// bench soak` and a 300 ms SIGSTOP of the container; tools/afford/README.md):
// - the heap: the history payloads a burst needed are freed when their samples go (the
//   DYNAMIC_RESERVE history policy, afford_runtime's qos.cpp), but glibc keeps freed pages in
//   the process (the container even asks it to, to reuse frame buffers: M_TRIM_THRESHOLD), so
//   the heap stays at its largest. malloc_trim(0) gives every free page back to the OS (the
//   container runs one arena: the free end of a thread's own arena is never trimmed);
// - Fast DDS's shared-memory segments (fixed size, mapped whole from every peer): a page counts
//   once the process first touches it, and a burst spreads samples over pages never used before.
//   Faulting every page of each mapped segment in once claims what a burst would claim, up front:
//   the segments' size bounds it, and later bursts add nothing.
// A thread does both every `period`, for segments of peers that join later as well.
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <mutex>
#include <string>
#include <thread>

namespace afford::composition {

struct MemoryKeeperOptions {
  // A trim gives back the pages of every free chunk, which the next allocations fault in again:
  // measured (`afford bench soak`, `afford bench pipeline`), trimming every second doubled the
  // relay's and the labeling stage's p99 latency; trimming only a heap holding 8 MiB free kept
  // the latency but let 2 MB of the relay's heap come back and stay (+2.4 % RSS after minute 1).
  // Every 5 s, whatever the heap holds: a burst's memory is back within 5 s, and the pages of
  // the frames in flight are faulted in again 12 times a minute, not 60.
  std::chrono::milliseconds period{5000};
  bool trim_heap = true;
  size_t trim_above_bytes = 0;  // trim only when the heap holds this much free (mallinfo2)
  bool claim_shared_segments = true;
};

// What one round did (for tests and logs).
struct MemoryKeeperRound {
  size_t segments = 0;        // shared-memory segments of Fast DDS mapped in this process
  size_t pages_touched = 0;   // their pages faulted in (or found there) this round
  size_t heap_free_bytes = 0;  // free in the heap before the trim (read with trim_above_bytes)
  bool trimmed = false;        // malloc_trim gave memory back
};

// Whether a mapped file is one of Fast DDS's shared-memory files (its SHM transport's segments
// and port queues, its data-sharing pools): their names begin with these in /dev/shm.
bool is_fastdds_shared_memory(const std::string& mapped_path);

// One round, on the calling thread: fault in every page of every Fast DDS segment mapped in this
// process (/proc/self/maps), then trim the heap if it holds trim_above_bytes free.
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
