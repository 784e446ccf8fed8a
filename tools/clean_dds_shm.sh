#!/usr/bin/env bash
# Removes Fast DDS shared-memory files (/dev/shm/fast*, fastrtps*, sem.fastrtps*) that no running
# process maps. A DDS process killed by a signal or a test timeout leaves them behind; stale
# ports and locks can stall a later participant's shared-memory transport. Files still mapped by
# a live process are kept.
set -euo pipefail
shopt -s nullglob
declare -A in_use=()
for maps in /proc/[0-9]*/maps; do
  while read -r path; do in_use["$path"]=1; done < <(awk '$6 ~ /^\/dev\/shm\// {print $6}' "$maps" 2>/dev/null || true)
done
removed=0
for f in /dev/shm/fast_* /dev/shm/fastrtps_* /dev/shm/sem.fastrtps_*; do
  [[ -n "${in_use[$f]:-}" ]] && continue
  rm -f -- "$f" && removed=$((removed + 1))
done
echo "clean_dds_shm: removed $removed stale Fast DDS shared-memory files"
