#!/usr/bin/env bash
# Installs exactly the Debian 12 packages the afford workspace needs to build, test and run.
# Idempotent: when every package is present it only checks and returns (no apt-get update).
# Every package of the project adds what it needs to PACKAGES below, nowhere else.
set -euo pipefail

PACKAGES=(
  # build tools: colcon with the extensions our commands use (Debian has no common-extensions)
  cmake g++ make pkg-config git
  colcon python3-colcon-core python3-colcon-cmake python3-colcon-test-result
  python3-colcon-package-selection python3-colcon-parallel-executor python3-colcon-defaults
  python3-colcon-output python3-colcon-library-path python3-colcon-bash python3-colcon-metadata
  python3-colcon-recursive-crawl python3-colcon-ros  # colcon-ros: package.xml declares dependencies
  # DDS: Fast DDS, its IDL code generator (fastddsgen needs a JRE), its tools (`fastdds shm clean`)
  libfastrtps-dev libfastcdr-dev fastddsgen default-jre-headless fastdds-tools
  # DDS Security keystores (tools/security/create_keystore.sh: keys, certificates, S/MIME signing)
  openssl
  # second DDS vendor, for the cross-vendor interoperability test
  cyclonedds-dev cyclonedds-tools
  # two robots on one machine: network namespaces and a veth pair (test/network)
  iproute2
  # math, vision, point clouds, optimisation, data files
  libeigen3-dev libopencv-dev libpcl-dev libflann-dev libglpk-dev glpk-utils libmatio-dev zlib1g-dev
  # RGB-D recordings: the PNG pairs' image data inflated with libdeflate (afford_raw png_reader)
  libdeflate-dev
  libyaml-cpp-dev
  # bags: MCAP chunk compression (zstd, lz4), sqlite3 storage, CRC32 (zlib, above)
  libzstd-dev liblz4-dev libsqlite3-dev
  # command line, tests, benchmarks
  libcli11-dev libgtest-dev libgmock-dev libbenchmark-dev
  # fuzzing (tools/fuzz.sh): clang and its sanitizer and libFuzzer runtimes (-fsanitize=fuzzer)
  clang-14 libclang-rt-14-dev
  # tools/sanitize.sh: GCC 12's AddressSanitizer, UBSan, ThreadSanitizer, LeakSanitizer runtimes
  libasan8 libubsan1 libtsan2 liblsan0
  # the independent bag reader of test/bags (MCAP's TypeScript reader, Foxglove's CDR deserializer)
  nodejs npm
)
# npm projects whose node_modules this script installs from their lock files (npm ci).
NODE_PROJECTS=(test/bags/js)

if [[ "${1:-}" == "--list" ]]; then printf '%s\n' "${PACKAGES[@]}"; exit 0; fi
if [[ "${1:-}" == "-h" || "${1:-}" == "--help" ]]; then
  echo "usage: tools/setup.sh [--list]"
  echo "Installs the Debian 12 packages afford needs (as root). --list prints them and exits."
  exit 0
fi

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"

# A package is present when it is installed or an installed package provides it (NodeSource's
# nodejs provides npm, and conflicts with Debian's). One dpkg-query for all of them.
declare -A present=()
while read -r name; do present["$name"]=1; done < <(
  dpkg-query -W -f='${db:Status-Abbrev}|${Package}|${Provides}\n' 2>/dev/null |
    awk -F'|' '$1 ~ /^ii/ { print $2; n = split($3, p, ","); for (i = 1; i <= n; i++) { split(p[i], w, " "); if (w[1] != "") print w[1] } }')
missing=()
for p in "${PACKAGES[@]}"; do
  [[ -n "${present[$p]:-}" ]] || missing+=("$p")
done

# Fast DDS 2.9's shared memory does not recover a port whose process was killed: a new
# participant that reuses it loses part of what its peers write (eProsima/Fast-DDS issues 5053,
# 2811). Killed processes (a crash, the fault tests' SIGKILL) leave such ports behind, so remove
# the zombie ones before anything runs; ports and segments still in use are left alone.
clean_shared_memory() {
  if command -v fastdds >/dev/null; then
    echo "setup: Fast DDS shared memory: $(fastdds shm clean 2>&1 | tr '\n' ' ')"
  fi
}

if [[ ${#missing[@]} -eq 0 ]]; then
  echo "setup: all ${#PACKAGES[@]} packages present"
else
  if [[ $(id -u) -ne 0 ]]; then
    echo "setup: missing packages: ${missing[*]}" >&2
    echo "setup: run as root (sudo tools/setup.sh) to install them" >&2
    exit 1
  fi
  echo "setup: installing ${#missing[@]} packages: ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
  echo "setup: packages installed"
fi
clean_shared_memory

# node_modules of each npm project, exactly as its package-lock.json pins them. Current when the
# lock file's checksum matches the one recorded by the last successful `npm ci` (so a run with
# everything present costs a checksum, not an install). Under sudo, installed as the user who
# owns the checkout, not as root.
for project in "${NODE_PROJECTS[@]}"; do
  dir="$root/$project"
  stamp="$dir/node_modules/.afford-lock-sha256"
  sum="$(sha256sum "$dir/package-lock.json" | cut -d' ' -f1)"
  if [[ -f "$stamp" && "$(cat "$stamp")" == "$sum" ]]; then
    echo "setup: $project/node_modules current"
    continue
  fi
  echo "setup: $project: npm ci"
  as_user=()
  if [[ $(id -u) -eq 0 && -n "${SUDO_USER:-}" ]]; then as_user=(runuser -u "$SUDO_USER" --); fi
  (cd "$dir" && "${as_user[@]}" npm ci --no-audit --no-fund --loglevel=error --prefer-offline >/dev/null)
  "${as_user[@]}" sh -c "echo '$sum' > '$stamp'"
done
echo "setup: done"
