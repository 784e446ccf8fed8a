#include "afford_runtime/executor.hpp"

#include <algorithm>
#include <stdexcept>
#include <thread>

#include "afford_runtime/context.hpp"
#include "afford_runtime/node.hpp"
#include "afford_runtime/waitable.hpp"
#include "dispatch.hpp"

namespace afford::runtime {

using Clock = std::chrono::steady_clock;

namespace {
// A spin consumes the cancel request that ended it, or that was waiting for it (see cancel()),
// whichever way it returns, so the spin after it runs.
struct ConsumeCancel {
  std::atomic<bool>& cancelled;
  ~ConsumeCancel() { cancelled = false; }
};
}  // namespace

Executor::Executor(std::shared_ptr<Context> ctx, size_t threads)
    : ctx_(std::move(ctx)),
      threads_(threads == 0 ? 1 : threads),
      gate_(std::make_shared<detail::DispatchGate>(static_cast<int>(threads_), ctx_->wake())) {}

Executor::~Executor() {
  cancel();
  gate_->close_and_drain();
}

MultiThreadedExecutor::MultiThreadedExecutor(std::shared_ptr<Context> ctx, size_t threads)
    : Executor(std::move(ctx),
               threads ? threads : std::max<size_t>(2, std::thread::hardware_concurrency())) {}

void Executor::add_node(std::shared_ptr<Node> node) {
  std::lock_guard<std::mutex> lock(nodes_mutex_);
  nodes_.push_back(node);
  ctx_->wake().notify();
}

void Executor::remove_node(const std::shared_ptr<Node>& node) {
  // Under nodes_mutex_, which collect() holds while it stamps: once this returns, the node's
  // subscriptions no longer run in place for this executor.
  std::vector<std::shared_ptr<Waitable>> ws;  // released after the lock, as in collect()
  std::lock_guard<std::mutex> lock(nodes_mutex_);
  nodes_.erase(std::remove_if(nodes_.begin(), nodes_.end(),
                              [&](const std::weak_ptr<Node>& w) {
                                auto n = w.lock();
                                return !n || n == node;
                              }),
               nodes_.end());
  node->collect_waitables(ws);
  for (auto& w : ws) w->clear_dispatch_gate(gate_.get());
}

Executor::Snapshot Executor::collect() {
  Snapshot out;  // released by the caller, after the lock: ~Node must not run under it
  std::lock_guard<std::mutex> lock(nodes_mutex_);
  for (auto& w : nodes_) {
    if (auto n = w.lock()) out.nodes.push_back(std::move(n));
  }
  for (auto& n : out.nodes) n->collect_waitables(out.waitables);
  for (auto& w : out.waitables) w->set_dispatch_gate(gate_);
  return out;
}

bool Executor::run_ready(bool just_one, bool* blocked) {
  bool ran = false;
  const Snapshot pass = collect();
  for (auto& w : pass.waitables) {
    if (cancelled_ || !ctx_->ok()) break;
    if (!gate_->try_enter_worker()) {
      // In-place deliveries hold every slot: register, then look once more, so the one that
      // frees a slot either is seen here or wakes us (DispatchGate::leave()).
      gate_->add_waiter();
      if (!gate_->try_enter_worker()) {
        if (blocked) {
          *blocked = true;  // the caller waits, then removes the waiter
        } else {
          gate_->remove_waiter();
        }
        break;
      }
      gate_->remove_waiter();
    }
    struct Slot {
      detail::DispatchGate& gate;
      ~Slot() { gate.leave_worker(); }
    } slot{*gate_};
    CallbackGroup& g = w->group();
    std::unique_lock<std::mutex> exclusive(g.mutex(), std::defer_lock);
    if (g.type() == CallbackGroup::Type::MutuallyExclusive && !exclusive.try_lock()) continue;
    auto job = w->take_work();
    if (!job) continue;
    {
      detail::CallbackScope scope;
      try {
        job();
      } catch (const std::exception& e) {
        // A throwing callback must not take the component down with it.
        Logger("afford.executor").error(std::string("callback threw: ") + e.what());
      }
    }
    if (exclusive.owns_lock()) exclusive.unlock();
    ran = true;
    if (threads_ > 1) ctx_->wake().notify();  // a group became free: wake the other threads
    if (just_one) break;
  }
  return ran;
}

Clock::time_point Executor::next_wake(Clock::time_point cap) {
  const auto now = Clock::now();
  auto wake = cap;
  const Snapshot pass = collect();
  for (auto& w : pass.waitables) {
    if (auto d = w->next_deadline()) {
      if (*d > now && *d < wake) wake = *d;
    }
  }
  return wake;
}

void Executor::wait_for_work(uint64_t generation, bool blocked, Clock::time_point cap) {
  // Wake at the next timer, on data/shutdown/a freed slot, and at least every 100 ms.
  ctx_->wake().wait(generation, next_wake(std::min(cap, Clock::now() + std::chrono::milliseconds(100))));
  if (blocked) gate_->remove_waiter();
}

void Executor::worker(const std::function<bool()>& done, Clock::time_point until) {
  while (!cancelled_ && ctx_->ok() && !(done && done())) {
    const auto gen = ctx_->wake().generation();
    bool blocked = false;
    if (run_ready(false, &blocked)) {
      if (blocked) gate_->remove_waiter();
      continue;
    }
    if (Clock::now() >= until) {
      if (blocked) gate_->remove_waiter();
      break;
    }
    wait_for_work(gen, blocked, until);
  }
}

void Executor::spin() {
  if (spinning_.fetch_add(1) > 0) {
    spinning_--;
    throw std::runtime_error("executor is already spinning");
  }
  ConsumeCancel consume{cancelled_};
  gate_->open();
  std::vector<std::thread> pool;
  for (size_t i = 1; i < threads_; ++i) pool.emplace_back([this] { worker({}, Clock::time_point::max()); });
  worker({}, Clock::time_point::max());
  for (auto& t : pool) t.join();
  gate_->close_and_drain();
  spinning_--;
}

void Executor::spin_some() {
  ConsumeCancel consume{cancelled_};
  while (run_ready(false)) {}
}

bool Executor::spin_once(std::chrono::nanoseconds timeout) {
  ConsumeCancel consume{cancelled_};
  const auto until = Clock::now() + timeout;
  while (!cancelled_ && ctx_->ok()) {
    const auto gen = ctx_->wake().generation();
    bool blocked = false;
    const bool ran = run_ready(true, &blocked);
    if (ran || Clock::now() >= until) {
      if (blocked) gate_->remove_waiter();
      return ran;
    }
    wait_for_work(gen, blocked, until);
  }
  return false;
}

bool Executor::spin_until(const std::function<bool()>& done, std::chrono::nanoseconds timeout) {
  ConsumeCancel consume{cancelled_};
  const auto until = Clock::now() + timeout;
  std::vector<std::thread> pool;
  for (size_t i = 1; i < threads_; ++i) pool.emplace_back([&] { worker(done, until); });
  worker(done, until);
  for (auto& t : pool) t.join();
  return done();
}

void Executor::cancel() {
  cancelled_ = true;
  gate_->close();
  ctx_->wake().notify();
}

}  // namespace afford::runtime
