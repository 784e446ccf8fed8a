#include "afford_runtime/timer.hpp"

#include <stdexcept>

namespace afford::runtime {

Timer::Timer(std::chrono::nanoseconds period, std::function<void()> cb,
             std::shared_ptr<CallbackGroup> group)
    : Waitable(std::move(group)), period_(period), cb_(std::move(cb)), next_(Clock::now() + period) {
  if (period.count() <= 0) throw std::invalid_argument("timer period must be positive");
}

std::function<void()> Timer::take_work() {
  if (cancelled_) return {};
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto now = Clock::now();
    if (now < next_) return {};
    next_ += period_;
    if (next_ <= now) next_ = now + period_;  // fell behind: skip the missed periods, as rclcpp does
  }
  auto self = std::static_pointer_cast<Timer>(shared_from_this());
  return [self] {
    if (!self->cancelled_) self->cb_();
  };
}

std::optional<Timer::Clock::time_point> Timer::next_deadline() const {
  if (cancelled_) return std::nullopt;
  std::lock_guard<std::mutex> lock(mutex_);
  return next_;
}

void Timer::reset() {
  std::lock_guard<std::mutex> lock(mutex_);
  next_ = Clock::now() + period_;
  cancelled_ = false;
}

}  // namespace afford::runtime
