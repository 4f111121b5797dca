#!/usr/bin/env bash
# A shared study under a recording day's load for SECONDS (default 600) on each engine in one
# command: a recorder at 30 fps with two persons plus four annotators writing back to back
# (bench/shared_study_soak.cpp), first on a study file, then on a private PostgreSQL server on
# loopback (scripts/pg-cluster.sh, with fsync on as a lab server has it). Prints the writes
# acknowledged and lost (read back), frame commit and annotation write p50/p99, the CPU and the
# load average before and after. Exit 1 if any acknowledged write was lost.
# Usage: bench/shared_study_soak.sh [SECONDS] [BUILD_DIR]
set -euo pipefail
seconds=${1:-600}
build=${2:-build}
source_dir=$(cd "$(dirname "$0")/.." && pwd)
soak="$build/bench/shared_study_soak"
work=$(mktemp -d "${TMPDIR:-/tmp}/pairlab_shared_soak.XXXXXX")
cluster="$work/cluster"
cleanup() {
  "$source_dir/scripts/pg-cluster.sh" stop "$cluster" >/dev/null 2>&1 || true
  rm -rf "$work"
}
trap cleanup EXIT

PAIRLAB_PG_FSYNC=on "$source_dir/scripts/pg-cluster.sh" start "$cluster" >/dev/null
uri=$(sed -n 's/^PAIRLAB_TEST_PG_URI=//p' "$cluster/env")
export PGPASSFILE="$cluster/pgpass"
echo "shared_study_soak: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), $(nproc) cores, ${seconds} s per engine, $(date -u +%FT%TZ)"
echo "shared_study_soak: load average before: $(cut -d' ' -f1-3 /proc/loadavg)"
"$soak" "$seconds" "$work/shared.pairlab" "$uri?options=-csearch_path%3Dsoak" &
pid=$!
# The load while it runs: one sample a minute (or at the middle of a shorter run).
interval=$((seconds >= 120 ? 60 : (seconds / 2 > 0 ? seconds / 2 : 1)))
(
  while kill -0 "$pid" 2>/dev/null; do
    sleep "$interval"
    kill -0 "$pid" 2>/dev/null && echo "shared_study_soak: load average during: $(cut -d' ' -f1-3 /proc/loadavg)"
  done
) &
sampler=$!
status=0
wait "$pid" || status=$?
kill "$sampler" 2>/dev/null || true
echo "shared_study_soak: load average after: $(cut -d' ' -f1-3 /proc/loadavg)"
exit "$status"
