// tools/sanitize.sh thread builds and runs this before anything else: two threads increment a
// counter under a std::timed_mutex taken with try_lock_until on the steady clock (libstdc++'s
// pthread_mutex_clocklock, as Fast DDS takes its timed locks). Linked with tsan_clocklock.o it
// must run clean; without it ThreadSanitizer reports the counter as a race, which is what the
// shim exists to prevent. Exit 0 and "clean" when the shim works.
#include <chrono>
#include <cstdio>
#include <mutex>
#include <thread>

int main() {
  std::timed_mutex mutex;
  long counter = 0;
  auto work = [&] {
    for (int i = 0; i < 1000; ++i) {
      if (!mutex.try_lock_until(std::chrono::steady_clock::now() + std::chrono::seconds(5))) continue;
      ++counter;
      mutex.unlock();
    }
  };
  std::thread a(work), b(work);
  a.join();
  b.join();
  std::printf("counter %ld: clean\n", counter);
  return counter == 2000 ? 0 : 1;
}
