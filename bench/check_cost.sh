#!/usr/bin/env bash
# What it costs to check a study for damage: SQLite's quick_check (run when a study is opened
# for writing, once per process) against integrity_check and the whole `pairlab check`, on the
# same file in the same command, three times each. Usage: bench/check_cost.sh [STUDY] [BUILD]
# (default: demo.pairlab, made with `pairlab simulate demo.pairlab --direct` if missing).
set -euo pipefail
study=${1:-demo.pairlab}
build=${2:-build}
if [[ ! -f "$study" ]]; then "$build/app/cli/pairlab" simulate "$study" --direct >/dev/null; fi
echo "study: $study, $(du -h "$study" | cut -f1)"
seconds() {
  local t0 t1
  t0=$(date +%s%N)
  "$@" >/dev/null
  t1=$(date +%s%N)
  printf '%d.%03d' $(((t1 - t0) / 1000000000)) $(((t1 - t0) / 1000000 % 1000))
}
for i in 1 2 3; do
  q=$(seconds sqlite3 -readonly "$study" "PRAGMA quick_check;")
  f=$(seconds sqlite3 -readonly "$study" "PRAGMA integrity_check;")
  c=$(seconds "$build/app/cli/pairlab" check "$study")
  echo "run $i: quick_check ${q} s, integrity_check ${f} s, pairlab check ${c} s"
done
