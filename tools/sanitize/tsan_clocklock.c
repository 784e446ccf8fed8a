// pthread_mutex_clocklock for ThreadSanitizer builds (tools/sanitize.sh thread links this object
// into every executable).
//
// Why: glibc 2.30 added pthread_mutex_clocklock, and libstdc++ (GCC 11+) uses it for
// std::timed_mutex::try_lock_until on the steady clock. Debian 12's Fast DDS takes its readers'
// and writers' mutexes that way (DataReader::take with max_blocking_time, for one), but neither
// GCC 12's libtsan nor clang 14's TSan runtime intercepts the call (they do intercept
// pthread_mutex_timedlock and pthread_cond_clockwait). TSan then never sees those locks: every
// access ordered by them is reported as a race, and lock-order reports miss their edges.
//
// This definition, in the executable, comes before glibc's for every library the process loads
// (an unversioned definition satisfies libfastrtps's pthread_mutex_clocklock@GLIBC_2.34), and
// forwards to pthread_mutex_timedlock, which TSan intercepts, with the same deadline on the
// realtime clock. The only difference from glibc's behaviour: a jump of the realtime clock during
// the wait changes the wait's length; TSan builds are for tests, where nothing sets the clock.
#define _GNU_SOURCE
#include <pthread.h>
#include <time.h>

int pthread_mutex_clocklock(pthread_mutex_t* mutex, clockid_t clock, const struct timespec* abstime) {
  if (clock == CLOCK_REALTIME) return pthread_mutex_timedlock(mutex, abstime);
  struct timespec now_clock, now_realtime;
  clock_gettime(clock, &now_clock);
  clock_gettime(CLOCK_REALTIME, &now_realtime);
  long long left_ns = (long long)(abstime->tv_sec - now_clock.tv_sec) * 1000000000LL +
                      (abstime->tv_nsec - now_clock.tv_nsec);
  if (left_ns < 0) left_ns = 0;  // already past: one try, as glibc's ETIMEDOUT after a try
  const long long deadline_ns = (long long)now_realtime.tv_nsec + left_ns;
  struct timespec deadline;
  deadline.tv_sec = now_realtime.tv_sec + (time_t)(deadline_ns / 1000000000LL);
  deadline.tv_nsec = (long)(deadline_ns % 1000000000LL);
  return pthread_mutex_timedlock(mutex, &deadline);
}
