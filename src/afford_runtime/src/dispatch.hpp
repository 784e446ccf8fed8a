// The executor's callback slots, which in-place delivery borrows: a spinning executor lets the
// middleware thread that received a sample run the subscription's callback itself when the
// executor has a free callback slot and the callback group is free, instead of handing the
// sample over to an executor thread (a thread wake-up per message, which cost 30-50% of plain
// Fast DDS's latency for small messages). The delivery itself is in subscription.cpp.
//
// The executor's guarantees stay: at most `slots` callbacks of the executor run at once, counting
// those run in place (so a single-threaded executor still runs one callback at a time), and a
// MutuallyExclusive group never runs two callbacks at once.
#pragma once

#include <atomic>

namespace afford::runtime {
class WakeSignal;
}

namespace afford::runtime::detail {

class DispatchGate {
 public:
  DispatchGate(int slots, WakeSignal& wake) : slots_(slots), wake_(wake) {}

  // While open (Executor::spin()), middleware threads may claim slots for in-place delivery.
  void open() { open_ = true; }
  // Closes without waiting (cancel() may be called from an in-place callback).
  void close() { open_ = false; }
  // Closes and waits for the in-place callbacks in progress to finish.
  void close_and_drain();

  // A callback slot for a middleware thread: false when closed or every slot is busy.
  bool try_enter_in_place();
  void leave_in_place();
  // A callback slot for an executor thread: false when in-place deliveries hold every slot.
  bool try_enter_worker();
  void leave_worker();
  // An executor thread that found no free slot registers before waiting so that the in-place
  // delivery that frees one wakes it (no lost wake-up: see leave()).
  void add_waiter() { waiters_.fetch_add(1); }
  void remove_waiter() { waiters_.fetch_sub(1); }

 private:
  bool claim();
  void leave();

  const int slots_;
  WakeSignal& wake_;
  std::atomic<bool> open_{false};
  std::atomic<int> busy_{0};
  std::atomic<int> in_place_{0};
  std::atomic<int> waiters_{0};
};

// True while this thread runs a callback (an executor job or an in-place delivery). A sample
// delivered on such a thread (intra-process publish from a callback) is queued, never run in
// place: that would recurse, and try-locking a group mutex this thread already holds is UB.
bool in_callback();
class CallbackScope {
 public:
  CallbackScope();
  ~CallbackScope();
  CallbackScope(const CallbackScope&) = delete;
  CallbackScope& operator=(const CallbackScope&) = delete;

 private:
  bool previous_;
};

}  // namespace afford::runtime::detail
