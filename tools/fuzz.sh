#!/usr/bin/env bash
# Builds the libFuzzer harnesses of every package (src/<pkg>/fuzz/, tools/fuzz/CMakeLists.txt)
# with clang in build-fuzz/, seeds their corpora from the real files and the libraries' own
# writers, runs each for a given time and prints a summary. Needs the workspace built by colcon
# first (the interface packages' generated C++ is in its build folder). See tools/fuzz/README.md.
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="$root/build-fuzz"
colcon_build="$root/build"
seconds=600
jobs=1
smoke=0
build_only=0
harnesses=()

usage() {
  cat <<EOF
usage: tools/fuzz.sh [--smoke] [--time SECONDS] [--jobs N] [--build-only] [--colcon-build DIR] [HARNESS...]
Builds the fuzz harnesses (clang-14, ASan + UBSan + libFuzzer) in build-fuzz/ and runs each
(all, or the HARNESS names given) over its corpus in build-fuzz/corpus/<harness>/.
  --smoke            each harness for 5 s (what CI runs)
  --time SECONDS     each harness for SECONDS (default 600)
  --jobs N           N harnesses at a time (default 1; the build uses every core)
  --build-only       build and seed, run nothing
  --colcon-build DIR colcon's build folder with the generated interface code (default build/)
  --list             the harness names
Crashes, leaks, hangs and sanitizer reports are kept in build-fuzz/artifacts/<harness>/; the exit
status is 1 when any harness found one.
EOF
}

list=0
while [[ $# -gt 0 ]]; do
  case "$1" in
    --smoke) smoke=1; seconds=5 ;;
    --time) seconds="$2"; shift ;;
    --jobs) jobs="$2"; shift ;;
    --build-only) build_only=1 ;;
    --colcon-build) colcon_build="$(cd "$2" && pwd)"; shift ;;
    --list) list=1 ;;
    -h|--help) usage; exit 0 ;;
    -*) echo "fuzz: unknown option $1" >&2; usage >&2; exit 2 ;;
    *) harnesses+=("$1") ;;
  esac
  shift
done

start=$(date +%s)
generator=()
command -v ninja >/dev/null && generator=(-G Ninja)
if [[ ! -f "$build/CMakeCache.txt" ]]; then
  cmake -S "$root/tools/fuzz" -B "$build" "${generator[@]}" -DCMAKE_CXX_COMPILER=clang++-14 \
    -DAFFORD_COLCON_BUILD="$colcon_build" >"$build.configure.log" 2>&1 ||
    { cat "$build.configure.log" >&2; exit 1; }
  mv "$build.configure.log" "$build/configure.log"
  touch "$build/COLCON_IGNORE"  # colcon must not crawl into it (tools/fuzz has one too)
else
  cmake "$build" -DAFFORD_COLCON_BUILD="$colcon_build" >"$build/configure.log" 2>&1 ||
    { cat "$build/configure.log" >&2; exit 1; }
fi

# harnesses.txt: "<name>|<dictionary or ->|<committed corpus or ->", one a line.
declare -A dict=() committed=()
all=()
while IFS='|' read -r name d c; do
  [[ -n "$name" ]] || continue
  all+=("$name"); dict[$name]="$d"; committed[$name]="$c"
done <"$build/harnesses.txt"
if [[ $list -eq 1 ]]; then printf '%s\n' "${all[@]}"; exit 0; fi
if [[ ${#harnesses[@]} -eq 0 ]]; then harnesses=("${all[@]}"); fi
for h in "${harnesses[@]}"; do
  [[ -n "${dict[$h]:-}" ]] || { echo "fuzz: no harness $h (tools/fuzz.sh --list)" >&2; exit 2; }
done

echo "fuzz: building ${#harnesses[@]} harnesses in ${build#$root/}/"
cmake --build "$build" -j "$(nproc)" --target afford_fuzz_seeds "${harnesses[@]}" >"$build/build.log" 2>&1 ||
  { tail -50 "$build/build.log" >&2; echo "fuzz: build failed (build-fuzz/build.log)" >&2; exit 1; }
built=$(date +%s)

# Seeds: the libraries' writers (afford_fuzz_seeds), the committed ones, and real files.
cad120="${AFFORD_CAD120_DIR:-$root/../shared/cad120}"
rosbag2="${AFFORD_ROSBAG2_DIR:-$root/../shared/rosbag2}"
seeds="$build/seeds"
rm -rf "$seeds"
mkdir -p "$seeds"
"$build/afford_fuzz_seeds" "$seeds" "$cad120" >"$build/seeds.log" 2>&1 ||
  { cat "$build/seeds.log" >&2; exit 1; }
put() {  # put HARNESS NAME [SELECTOR_BYTES...] < content: a seed file
  local h="$1" name="$2"
  shift 2
  mkdir -p "$seeds/$h"
  { for b in "$@"; do printf "\\x$(printf %02x "$b")"; done; cat; } >"$seeds/$h/$name"
}
separator=$'\n=====\n'
if [[ -d "$cad120/annotations" ]]; then
  n=0
  for folder in "$cad120"/annotations/Subject1_annotations/*/; do
    { cat "$folder/activityLabel.txt"; printf '%s' "$separator"; cat "$folder/labeling.txt"; } |
      put fuzz_label_files "real_$((n++))"
  done
  put fuzz_raw_text real_activityLabel 2 <"$cad120/annotations/Subject1_annotations/arranging_objects/activityLabel.txt"
  put fuzz_raw_text real_labeling 3 <"$cad120/annotations/Subject1_annotations/arranging_objects/labeling.txt"
  head -5 "$cad120/segmentations/Segmentation_sampled.txt" | put fuzz_raw_text real_segmentation 4
  head -20 "$cad120/segmentations/Segmentation_labeling.txt" | put fuzz_raw_text real_segment_labels 5
fi
n=0
for f in "$root"/config/*.yaml; do put fuzz_parameter_yaml "config_$((n++))" <"$f"; done
n=0
for f in "$root"/bringup/*.yaml "$root"/test/*/launch/*.yaml; do put fuzz_launch_yaml "launch_$((n++))" <"$f"; done
if [[ -d "$rosbag2" ]]; then
  n=0
  while read -r f; do cp "$f" "$seeds/fuzz_bag_mcap/real_$((n++)).mcap"; done < <(find "$rosbag2" -name '*.mcap' | sort)
  n=0
  while read -r f; do cp "$f" "$seeds/fuzz_bag_sqlite/real_$((n++)).db3"; done < <(find "$rosbag2" -name '*.db3' | sort)
  n=0
  while read -r f; do cp "$f" "$seeds/fuzz_bag_metadata/real_$((n++)).yaml"; done < <(find "$rosbag2" -name 'metadata.yaml' | sort)
fi
# The codec: an empty map of each of the first 64 types, and 64 zero bytes of CDR for each.
for i in $(seq 0 63); do
  printf '{}' | put fuzz_idl_codec "yaml_$i" 0 "$i"
  head -c 64 /dev/zero | put fuzz_idl_codec "cdr_$i" 1 "$i"
done
printf 'header: {stamp: {sec: 1, nanosec: 2}, frame_id: camera}\ndata: [1, 2, 3]\nname: x\n' |
  put fuzz_idl_codec yaml_fields 0 0

if [[ $build_only -eq 1 ]]; then
  echo "fuzz: built and seeded in $(( $(date +%s) - start )) s"
  exit 0
fi

# One run: corpus build-fuzz/corpus/<h> (seeds added, what the fuzzer found kept between runs).
run_one() {
  local h="$1" corpus="$build/corpus/$1" artifacts="$build/artifacts/$1"
  rm -rf "$artifacts"
  mkdir -p "$corpus" "$artifacts"
  [[ -d "$seeds/$h" ]] && cp -n "$seeds/$h"/* "$corpus/" 2>/dev/null || true
  [[ "${committed[$h]}" != "-" ]] && cp -n "${committed[$h]}"/* "$corpus/" 2>/dev/null || true
  local args=(-max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048
    -print_final_stats=1 -artifact_prefix="$artifacts/")
  [[ "${dict[$h]}" != "-" ]] && args+=(-dict="${dict[$h]}")
  # Harnesses write their input files under $TMPDIR: memory, where there is /dev/shm.
  local tmp="${TMPDIR:-/tmp}"
  [[ -d /dev/shm && -w /dev/shm ]] && tmp=/dev/shm
  (cd "$build" && TMPDIR="$tmp" "./$h" "${args[@]}" "$corpus" >"$build/logs/$h.log" 2>&1) || true
}
export -f run_one
export build seeds seconds
mkdir -p "$build/logs"
declare -p dict committed >"$build/logs/.maps"
printf '%s\n' "${harnesses[@]}" |
  xargs -P "$jobs" -I{} bash -c 'source "$build/logs/.maps"; run_one {}'

# Summary: libFuzzer's final stats and last status line ("#N ... cov: C ft: F ... exec/s: E").
failed=0
printf '\n%-22s %6s %12s %8s %8s %8s %8s  %s\n' harness secs execs exec/s cov ft corpus findings
for h in "${harnesses[@]}"; do
  log="$build/logs/$h.log"
  execs=$(sed -nE 's/^stat::number_of_executed_units: *([0-9]+)/\1/p' "$log" | tail -1)
  rate=$(sed -nE 's/^stat::average_exec_per_sec: *([0-9]+)/\1/p' "$log" | tail -1)
  secs=$(sed -nE 's/^Done [0-9]+ runs in ([0-9]+) second.*/\1/p' "$log" | tail -1)
  last=$(grep -E '^#[0-9]+' "$log" | grep ' cov: ' | tail -1 || true)
  cov=$(sed -nE 's/.* cov: ([0-9]+).*/\1/p' <<<"$last")
  ft=$(sed -nE 's/.* ft: ([0-9]+).*/\1/p' <<<"$last")
  findings=$(find "$build/artifacts/$h" -type f | wc -l)
  size=$(find "$build/corpus/$h" -type f | wc -l)
  if [[ -z "$execs" ]] || grep -qE '^==[0-9]+==ERROR|^SUMMARY: |runtime error:|afford-fuzz:' "$log"; then
    findings="$findings (see ${log#$root/})"
    failed=1
  elif [[ "$findings" -ne 0 ]]; then
    failed=1
  fi
  printf '%-22s %6s %12s %8s %8s %8s %8s  %s\n' "$h" "${secs:--}" "${execs:--}" "${rate:--}" "${cov:--}" "${ft:--}" "$size" "$findings"
done
echo "fuzz: build $(( built - start )) s, total $(( $(date +%s) - start )) s, ${seconds} s per harness, $jobs at a time"
exit $failed
