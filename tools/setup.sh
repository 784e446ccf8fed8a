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
  # second DDS vendor, for the cross-vendor interoperability test
  cyclonedds-dev cyclonedds-tools
  # two robots on one machine: network namespaces and a veth pair (test/network)
  iproute2
  # math, vision, point clouds, optimisation, data files
  libeigen3-dev libopencv-dev libpcl-dev libflann-dev libglpk-dev glpk-utils libmatio-dev zlib1g-dev
  libyaml-cpp-dev
  # bags: MCAP chunk compression (zstd, lz4), sqlite3 storage, CRC32 (zlib, above)
  libzstd-dev liblz4-dev libsqlite3-dev
  # command line, tests, benchmarks
  libcli11-dev libgtest-dev libgmock-dev libbenchmark-dev
)

if [[ "${1:-}" == "--list" ]]; then printf '%s\n' "${PACKAGES[@]}"; exit 0; fi
if [[ "${1:-}" == "-h" || "${1:-}" == "--help" ]]; then
  echo "usage: tools/setup.sh [--list]"
  echo "Installs the Debian 12 packages afford needs (as root). --list prints them and exits."
  exit 0
fi

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed'; then
    missing+=("$p")
  fi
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
  clean_shared_memory
  exit 0
fi

if [[ $(id -u) -ne 0 ]]; then
  echo "setup: missing packages: ${missing[*]}" >&2
  echo "setup: run as root (sudo tools/setup.sh) to install them" >&2
  exit 1
fi

echo "setup: installing ${#missing[@]} packages: ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
clean_shared_memory
echo "setup: done"
