// A small fixed thread pool for "run f(i) for i in [0, n)" jobs, kept alive across calls so the
// learner's oracle rounds (hundreds of them) do not spawn threads each time. Results must be
// written by index by f, which keeps the outcome independent of scheduling (deterministic).
#pragma once

#include <condition_variable>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace afford::learning {

// The number of workers to use: `requested` if > 0, else the hardware concurrency (at least 1).
int resolve_jobs(int requested);

class ParallelFor {
 public:
  explicit ParallelFor(int jobs);
  ~ParallelFor();
  ParallelFor(const ParallelFor&) = delete;
  ParallelFor& operator=(const ParallelFor&) = delete;

  int jobs() const { return static_cast<int>(workers_.size()) + 1; }
  // Runs f(0..n-1), the calling thread included; rethrows the first exception (by lowest index).
  void run(int n, const std::function<void(int)>& f);

 private:
  void work();
  void drain();

  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable wake_, done_;
  const std::function<void(int)>* task_ = nullptr;
  int n_ = 0, next_ = 0, active_ = 0;
  long generation_ = 0;
  bool stop_ = false;
  std::vector<std::exception_ptr> errors_;
};

}  // namespace afford::learning
