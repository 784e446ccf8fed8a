// A wall timer: its callback runs in the executor every `period` (steady clock).
#pragma once

#include <atomic>
#include <chrono>
#include <functional>
#include <memory>
#include <mutex>

#include "afford_runtime/waitable.hpp"

namespace afford::runtime {

class WakeSignal;

class Timer : public Waitable {
 public:
  using Clock = std::chrono::steady_clock;
  Timer(std::chrono::nanoseconds period, std::function<void()> cb,
        std::shared_ptr<CallbackGroup> group);

  std::function<void()> take_work() override;
  std::optional<Clock::time_point> next_deadline() const override;
  void cancel() { cancelled_ = true; }
  bool is_cancelled() const { return cancelled_; }
  void reset();  // restarts the period from now
  std::chrono::nanoseconds period() const { return period_; }

 private:
  std::chrono::nanoseconds period_;
  std::function<void()> cb_;
  mutable std::mutex mutex_;
  Clock::time_point next_;
  std::atomic<bool> cancelled_{false};
};

}  // namespace afford::runtime
