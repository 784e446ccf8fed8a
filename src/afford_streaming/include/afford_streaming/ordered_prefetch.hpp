// OrderedPrefetch<T>: produce(0), produce(1), ... produce(count - 1) run on one worker thread, at
// most `depth` results ahead of the consumer; take() hands them out in that order, waiting for the
// next one when it is not made yet. Nothing is skipped or reordered: an exception thrown by
// produce(i) is kept in i's place and rethrown by the take() that reaches it, and the worker goes
// on with i + 1. The recording player decodes RGB-D frames ahead with it, so that reading the
// PNG files overlaps the consumer's work on another core.
#pragma once

#include <condition_variable>
#include <cstddef>
#include <deque>
#include <exception>
#include <functional>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>

namespace afford::streaming {

template <class T>
class OrderedPrefetch {
 public:
  using Produce = std::function<T(std::size_t index)>;

  OrderedPrefetch(std::size_t count, std::size_t depth, Produce produce)
      : count_(count), depth_(depth < 1 ? 1 : depth), produce_(std::move(produce)), worker_([this] { run(); }) {}
  ~OrderedPrefetch() {
    {
      std::lock_guard<std::mutex> lock(m_);
      stop_ = true;
    }
    cv_.notify_all();
    worker_.join();
  }
  OrderedPrefetch(const OrderedPrefetch&) = delete;
  OrderedPrefetch& operator=(const OrderedPrefetch&) = delete;

  std::size_t count() const { return count_; }
  std::size_t taken() const { return taken_; }

  // The next result in order (rethrows what its produce() threw); std::out_of_range after count().
  T take() {
    if (taken_ >= count_) throw std::out_of_range("OrderedPrefetch: all " + std::to_string(count_) + " results taken");
    std::unique_lock<std::mutex> lock(m_);
    cv_.wait(lock, [this] { return !ready_.empty(); });
    Slot s = std::move(ready_.front());
    ready_.pop_front();
    ++taken_;
    lock.unlock();
    cv_.notify_all();
    if (s.error) std::rethrow_exception(s.error);
    return std::move(*s.value);
  }

  // Results made and not yet taken (at most depth).
  std::size_t ready() const {
    std::lock_guard<std::mutex> lock(m_);
    return ready_.size();
  }

 private:
  struct Slot {
    std::optional<T> value;
    std::exception_ptr error;
  };

  void run() {
    for (std::size_t i = 0; i < count_; ++i) {
      {
        std::unique_lock<std::mutex> lock(m_);
        cv_.wait(lock, [this] { return stop_ || ready_.size() < depth_; });
        if (stop_) return;
      }
      Slot s;
      try {
        s.value.emplace(produce_(i));
      } catch (...) {
        s.error = std::current_exception();
      }
      {
        std::lock_guard<std::mutex> lock(m_);
        ready_.push_back(std::move(s));
      }
      cv_.notify_all();
    }
  }

  const std::size_t count_, depth_;
  Produce produce_;
  mutable std::mutex m_;
  std::condition_variable cv_;
  std::deque<Slot> ready_;
  bool stop_ = false;
  std::size_t taken_ = 0;   // the consumer's own
  std::thread worker_;      // last: starts once the rest is built
};

}  // namespace afford::streaming
