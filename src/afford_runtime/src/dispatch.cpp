#include "dispatch.hpp"

#include <chrono>
#include <thread>

#include "afford_runtime/context.hpp"

namespace afford::runtime::detail {

namespace {
thread_local bool t_in_callback = false;
}  // namespace

bool in_callback() { return t_in_callback; }
CallbackScope::CallbackScope() : previous_(t_in_callback) { t_in_callback = true; }
CallbackScope::~CallbackScope() { t_in_callback = previous_; }

bool DispatchGate::claim() {
  int b = busy_.load();
  do {
    if (b >= slots_) return false;
  } while (!busy_.compare_exchange_weak(b, b + 1));
  return true;
}

void DispatchGate::leave() {
  busy_.fetch_sub(1);
  // Sequentially consistent: a waiter that registered before failing its last claim sees the
  // freed slot, or this load sees the waiter.
  if (waiters_.load() > 0) wake_.notify();
}

bool DispatchGate::try_enter_in_place() {
  if (!open_.load()) return false;
  in_place_.fetch_add(1);
  // Re-check after announcing ourselves: close_and_drain() either sees us or we see it closed.
  if (!open_.load() || !claim()) {
    in_place_.fetch_sub(1);
    return false;
  }
  return true;
}

void DispatchGate::leave_in_place() {
  leave();
  in_place_.fetch_sub(1);
}

bool DispatchGate::try_enter_worker() { return claim(); }
void DispatchGate::leave_worker() { leave(); }

void DispatchGate::close_and_drain() {
  open_ = false;
  // In-place callbacks are user code of any length; they end on their own (spin() returns
  // "once callbacks in flight have finished"), so poll rather than add a wake-up per message.
  while (in_place_.load() > 0) std::this_thread::sleep_for(std::chrono::microseconds(200));
}

}  // namespace afford::runtime::detail
