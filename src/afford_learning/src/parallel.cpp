#include "afford_learning/ssvm/parallel.hpp"

#include <algorithm>
#include <exception>

namespace afford::learning {

int resolve_jobs(int requested) {
  if (requested > 0) return requested;
  return std::max(1u, std::thread::hardware_concurrency());
}

ParallelFor::ParallelFor(int jobs) {
  for (int t = 1; t < std::max(1, jobs); ++t) workers_.emplace_back([this] { work(); });
}

ParallelFor::~ParallelFor() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  for (auto& t : workers_) t.join();
}

// Takes indices until none is left; records exceptions by index.
void ParallelFor::drain() {
  for (;;) {
    int i;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (next_ >= n_) return;
      i = next_++;
    }
    try {
      (*task_)(i);
    } catch (...) {
      std::lock_guard<std::mutex> lock(mutex_);
      errors_[i] = std::current_exception();
    }
  }
}

void ParallelFor::work() {
  long seen = 0;
  for (;;) {
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, [&] { return stop_ || generation_ != seen; });
      if (stop_) return;
      seen = generation_;
      ++active_;
    }
    drain();
    {
      std::lock_guard<std::mutex> lock(mutex_);
      --active_;
    }
    done_.notify_all();
  }
}

void ParallelFor::run(int n, const std::function<void(int)>& f) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    task_ = &f;
    n_ = n;
    next_ = 0;
    errors_.assign(std::max(0, n), nullptr);
    ++generation_;
  }
  wake_.notify_all();
  drain();
  {
    std::unique_lock<std::mutex> lock(mutex_);
    done_.wait(lock, [&] { return active_ == 0 && next_ >= n_; });
    task_ = nullptr;
  }
  for (auto& e : errors_)
    if (e) std::rethrow_exception(e);
}

}  // namespace afford::learning
