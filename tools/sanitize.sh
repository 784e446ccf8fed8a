#!/usr/bin/env bash
# Builds the workspace (or the named packages and what they depend on) with a sanitizer, in
# folders of its own (build-<tag>/ install-<tag>/ log-<tag>/, so the normal build is untouched),
# runs their tests with the sanitizer's options set, and prints a summary of the reports.
# See tools/README.md ("Sanitizers").
set -uo pipefail

usage() {
  cat <<'EOF'
usage: tools/sanitize.sh [--help] [--no-build] [--no-test] [--keep-reports] SANITIZER [PACKAGE...] [-- CTEST_ARG...]

SANITIZER  address | undefined | address,undefined | thread
PACKAGE    test these packages (built with --packages-up-to: they and what they depend on).
           Default: every package for address/undefined; for thread the runtime, lifecycle,
           composition and launch packages (uninstrumented Fast DDS, PCL and OpenCV threads
           elsewhere make ThreadSanitizer reports of the rest mostly about them).

Folders: build-<tag>/ install-<tag>/ log-<tag>/ and sanitize-reports-<tag>/ at the workspace
root, <tag> = asan, ubsan, asan-ubsan or tsan. Every sanitizer report of every process a test
starts is written there (one file a process), then summarised.

--no-build  only run the tests of an earlier build   --no-test  only build
--keep-reports  add to the reports folder instead of emptying it first: for a run of other
           packages beside or after another run of the same build (the summary counts both)
-- CTEST_ARG...  passed to ctest (colcon test --ctest-args), e.g. -- -E 'Perception\.' to leave
           out tests run on their own
Environment: SANITIZE_JOBS (make -j of each package, default 1), SANITIZE_NICE (default 10),
AFFORD_TEST_TIME_SCALE (multiplies the tests' waits, and their ctest timeouts when set for the
build as here; default 3, 5 for thread).
EOF
}

build=1
test=1
keep_reports=0
sanitizer=""
packages=()
ctest_args=()
while [[ $# -gt 0 ]]; do
  arg="$1"
  shift
  case "$arg" in
    --) ctest_args=("$@"); break ;;
    -h | --help) usage; exit 0 ;;
    --no-build) build=0 ;;
    --no-test) test=0 ;;
    --keep-reports) keep_reports=1 ;;
    -*) echo "sanitize.sh: unknown option '$arg'" >&2; usage >&2; exit 2 ;;
    *) if [[ -z "$sanitizer" ]]; then sanitizer="$arg"; else packages+=("$arg"); fi ;;
  esac
done

case "$sanitizer" in
  address) tag=asan ;;
  undefined) tag=ubsan ;;
  address,undefined | undefined,address) sanitizer=address,undefined; tag=asan-ubsan ;;
  thread) tag=tsan ;;
  "") usage >&2; exit 2 ;;
  *) echo "sanitize.sh: unknown sanitizer '$sanitizer' (address, undefined, address,undefined, thread)" >&2
     exit 2 ;;
esac
if [[ "$tag" == tsan && ${#packages[@]} -eq 0 ]]; then
  packages=(afford_runtime afford_lifecycle afford_composition afford_launch)
fi

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
supp="$root/tools/sanitize"
reports="$root/sanitize-reports-$tag"
cd "$root" || exit 1

# The sanitized workspace stands alone: a sourced underlay or overlay (uninstrumented builds of
# our own packages) must not be found instead of the packages built here.
unset AMENT_PREFIX_PATH CMAKE_PREFIX_PATH COLCON_PREFIX_PATH
export AFFORD_CAD120_DIR="${AFFORD_CAD120_DIR:-}"
[[ -n "$AFFORD_CAD120_DIR" ]] || unset AFFORD_CAD120_DIR

# -O1 -g: usable stacks (every frame, its line) at a cost the tests can bear; -O3 would inline
# frames away. NDEBUG as in Release, so the code tested is the code shipped.
flags="-fsanitize=$sanitizer -fno-omit-frame-pointer -g"
# A UBSan report is an error, not a message the test run scrolls past.
[[ "$sanitizer" == *undefined* ]] && flags+=" -fno-sanitize-recover=undefined"
# Eigen stops trusting malloc's 16-byte alignment when it sees __SANITIZE_ADDRESS__ and stores an
# offset before each block instead, but Debian's PCL (no ASan) allocates its clouds with plain
# malloc: a cloud made in libpcl and freed in our code read that offset out of bounds (ASan:
# heap-buffer-overflow in Eigen::internal::handmade_aligned_free, 17 perception tests). ASan's
# malloc is 16-byte aligned on x86-64 as glibc's is (checked for every size up to 5000), so both
# sides use plain malloc. And Debian's PCL is built as C++14, where Eigen gives PointCloud a class
# operator new (malloc); in our C++17 code Eigen leaves that to C++17's aligned new, so a cloud
# made in libpcl was deleted with the global operator delete (ASan: alloc-dealloc-mismatch, the
# particle-filter tracker). Harmless in a release build (glibc's delete is free); under ASan both
# sides take Eigen's class operators.
[[ "$sanitizer" == *address* ]] && flags+=" -DEIGEN_MALLOC_ALREADY_ALIGNED=1 -DEIGEN_HAS_CXX17_OVERALIGN=0"
exe_link_flags="-fsanitize=$sanitizer"
# TSan: glibc's pthread_mutex_clocklock, which Fast DDS's timed locks use, has no interceptor in
# GCC 12's libtsan; tsan_clocklock.c, linked into every executable, forwards it to the
# intercepted pthread_mutex_timedlock, so TSan sees those locks (the file says why).
if [[ "$tag" == tsan ]]; then
  mkdir -p "build-$tag"
  cc -O1 -fPIC -Wall -Wextra -c "$supp/tsan_clocklock.c" -o "build-$tag/tsan_clocklock.o" || exit 1
  # Exported: libfastrtps resolves it in the global scope, where only an exported definition comes
  # before glibc's (the linker exports it already, libc defining the name; explicit, so it stays).
  shim_flags="$root/build-$tag/tsan_clocklock.o -Wl,--export-dynamic-symbol=pthread_mutex_clocklock"
  exe_link_flags+=" $shim_flags"
  # The shim must take effect here, or every report below would be suspect.
  # shellcheck disable=SC2086  # shim_flags is two words
  c++ -std=c++17 -O1 -g -fsanitize=thread "$supp/tsan_clocklock_check.cpp" $shim_flags -ldl \
    -o "build-$tag/tsan_clocklock_check" &&
    TSAN_OPTIONS=halt_on_error=1:exitcode=66 "build-$tag/tsan_clocklock_check" ||
    { echo "sanitize.sh: the pthread_mutex_clocklock shim does not work with this TSan" >&2; exit 1; }
fi
cmake_args=(
  "-DCMAKE_CXX_FLAGS=$flags"
  "-DCMAKE_C_FLAGS=$flags"
  "-DCMAKE_CXX_FLAGS_RELEASE=-O1 -DNDEBUG"
  "-DCMAKE_C_FLAGS_RELEASE=-O1 -DNDEBUG"
  "-DCMAKE_EXE_LINKER_FLAGS=$exe_link_flags"
  "-DCMAKE_SHARED_LINKER_FLAGS=-fsanitize=$sanitizer"
)

# Reports of this run only: what an earlier run wrote was summarised by that run, and counting
# it again would blame this code for it (unless told to add to them).
[[ $keep_reports -eq 1 ]] || rm -rf "$reports"
mkdir -p "$reports"
# The options hold while building too: gtest_discover_tests runs every test binary then.
# new_delete_type_mismatch=0: Debian's Fast DDS 2.9 deletes its StatisticsReaderImpl and
# StatisticsWriterImpl (in ~RTPSReader, ~RTPSWriter) through a pointer to a smaller type, inside
# libfastrtps, on every reader and writer destroyed; ASan cannot suppress that one report by
# library, only turn the check off (README.md, "Suppressions").
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:halt_on_error=1:strict_string_checks=1:check_initialization_order=1:detect_odr_violation=1:new_delete_type_mismatch=0:log_path=$reports/asan"
export LSAN_OPTIONS="suppressions=$supp/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1:log_path=$reports/ubsan"
# die_after_fork=0: the participant-QoS tests run each case in a forked child (Fast DDS reads its
# profiles once per process) of a parent whose one other thread is the test watchdog; TSan would
# kill every such child at its first thread. The child is checked as any process is, from the fork.
export TSAN_OPTIONS="suppressions=$supp/tsan.supp:halt_on_error=1:second_deadlock_stack=1:die_after_fork=0:print_suppressions=0:log_path=$reports/tsan"
if [[ "$tag" == tsan ]]; then
  export AFFORD_TEST_TIME_SCALE="${AFFORD_TEST_TIME_SCALE:-5}"
else
  export AFFORD_TEST_TIME_SCALE="${AFFORD_TEST_TIME_SCALE:-3}"
fi
export MAKEFLAGS="-j${SANITIZE_JOBS:-1}"

select_build=()
select_test=()
[[ ${#ctest_args[@]} -gt 0 ]] && select_test+=(--ctest-args "${ctest_args[@]}")
if [[ ${#packages[@]} -gt 0 ]]; then
  select_build=(--packages-up-to "${packages[@]}")
  select_test+=(--packages-select "${packages[@]}")
fi
bases=(--build-base "build-$tag" --install-base "install-$tag")
nice_cmd=(nice -n "${SANITIZE_NICE:-10}")

elapsed() { local s=$(( $(date +%s) - $1 )); printf '%dm%02ds' $((s / 60)) $((s % 60)); }

build_rc=0
if [[ $build -eq 1 ]]; then
  start=$(date +%s)
  echo "sanitize: building with -fsanitize=$sanitizer into build-$tag/ install-$tag/"
  "${nice_cmd[@]}" colcon --log-base "log-$tag" build "${bases[@]}" "${select_build[@]}" \
    --parallel-workers 1 --cmake-args "${cmake_args[@]}"
  build_rc=$?
  build_time=$(elapsed "$start")
  echo "sanitize: build exited $build_rc after $build_time"
fi

test_rc=0
if [[ $test -eq 1 && $build_rc -eq 0 ]]; then
  # The build's test discovery wrote its own reports, if any: kept apart from the tests'.
  if [[ $build -eq 1 ]]; then
    mkdir -p "$reports/build"
    find "$reports" -maxdepth 1 -type f -exec mv {} "$reports/build/" \;
  fi
  # Tests start installed binaries, scripts and the CLI: the sanitized ones.
  # shellcheck disable=SC1091
  set +u  # colcon's setup scripts read variables that may be unset
  . "install-$tag/setup.bash"
  set -u
  start=$(date +%s)
  "${nice_cmd[@]}" colcon --log-base "log-$tag" test "${bases[@]}" "${select_test[@]}" \
    --parallel-workers 1
  test_rc=$?
  test_time=$(elapsed "$start")
  echo "sanitize: tests exited $test_rc after $test_time"
  colcon --log-base "log-$tag" test-result --test-result-base "build-$tag" --verbose
  [[ $? -eq 0 ]] || test_rc=1
fi

# Summary: every report file a sanitized process wrote (one a process: <kind>.<pid>).
echo
echo "=== sanitize $sanitizer summary ==="
[[ -n "${build_time:-}" ]] && echo "build: exit $build_rc, $build_time"
[[ -n "${test_time:-}" ]] && echo "tests: exit $test_rc, $test_time"
colcon --log-base "log-$tag" test-result --test-result-base "build-$tag" 2>/dev/null | grep '^Summary:'
mapfile -t files < <(find "$reports" -type f -size +0 | sort)
echo "sanitizer reports: ${#files[@]} (in $reports)"
for f in "${files[@]}"; do
  echo "--- ${f#"$root"/}"
  grep -m1 -E 'ERROR: |WARNING: ThreadSanitizer|runtime error:' "$f"
  grep -m3 -E '^ +#[0-9]+ .* /' "$f" | grep -v -E 'libsanitizer|/usr/include/c\+\+' | head -3
done
[[ $build_rc -eq 0 && $test_rc -eq 0 && ${#files[@]} -eq 0 ]]
