// tools/sanitize.sh thread builds and runs this before anything else: two threads increment a
// counter under a std::timed_mutex taken with try_lock_until on the steady clock (libstdc++'s
// pthread_mutex_clocklock, as Fast DDS takes its timed locks). Linked with tsan_clocklock.o it
// must run clean; without it ThreadSanitizer reports the counter as a race, which is what the
// shim exists to prevent. It also checks that the shim is what a shared library gets: Fast DDS
// looks pthread_mutex_clocklock up in the process's global scope, where the executable's
// definition comes first only if the executable exports it (sanitize.sh links with
// --export-dynamic-symbol to be sure). Exit 0 and "clean" when the shim works.
#include <dlfcn.h>
#include <pthread.h>

#include <chrono>
#include <cstdio>
#include <mutex>
#include <thread>

int main() {
  using ClockLock = int (*)(pthread_mutex_t*, clockid_t, const struct timespec*);
  const auto global = reinterpret_cast<ClockLock>(dlsym(RTLD_DEFAULT, "pthread_mutex_clocklock"));
  if (global != &pthread_mutex_clocklock) {
    std::printf("pthread_mutex_clocklock in the global scope is not the shim: libraries would bypass it\n");
    return 2;
  }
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
