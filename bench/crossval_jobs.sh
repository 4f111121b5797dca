#!/usr/bin/env bash
# The README's learning curve trained by one process and by `--jobs 2` local workers, on the
# same machine in one command: wall time and CPU (user + system of every process) of each, and
# whether both stored the same curve. docs/cluster.md quotes the figures.
#
#   bench/crossval_jobs.sh BUILD            # a scaled-down curve (minutes): 80 takes, 30 runs
#   bench/crossval_jobs.sh BUILD full       # the README's: 636 takes, 250 runs (hours)
set -euo pipefail
build=${1:?usage: crossval_jobs.sh BUILD [full]}
pairlab=$(cd "$build" && pwd)/app/cli/pairlab
scale=${2:-small}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

if [[ $scale == full ]]; then
  takes=()
  curve=(--folds 5 --train-sizes 9,24,48,120,all --methods vogt,lstm-abs,lstm-rel,proposed,no-residual
    --augment both --labels simulator)
else
  takes=(--takes 80)
  curve=(--folds 5 --train-sizes 9,24,all --methods vogt,proposed --augment off --epochs 5
    --labels simulator)
fi
for study in one jobs; do
  "$pairlab" simulate "$work/$study.pairlab" --seed 1 --direct --sensor realistic "${takes[@]}" \
    >/dev/null 2>&1
done

echo "machine: $(nproc) cores, load $(cut -d' ' -f1-3 /proc/loadavg)"
TIMEFORMAT='%R %U %S'
measure() { # prints "wall cpu" of the command after it (its children included)
  local t wall user sys
  if ! t=$({ time "$@" >"$work/log" 2>&1; } 2>&1); then
    echo "failed: $*" >&2
    cat "$work/log" >&2
    return 1
  fi
  read -r wall user sys <<<"$t"
  echo "$wall $(echo "$user + $sys" | bc)"
}
read -r wall1 cpu1 < <(measure "$pairlab" crossval "$work/one.pairlab" "${curve[@]}" --csv "$work/one.csv")
read -r wall2 cpu2 < <(measure "$pairlab" crossval "$work/jobs.pairlab" "${curve[@]}" --jobs 2 --csv "$work/jobs.csv")
runs=$(($(grep -vc ',mean,' "$work/one.csv") - 1))
printf '%-16s %6s %10s %9s\n' "" runs "wall s" "CPU s"
printf '%-16s %6d %10.1f %9.1f\n' "one process" "$runs" "$wall1" "$cpu1"
printf '%-16s %6d %10.1f %9.1f\n' "--jobs 2" "$runs" "$wall2" "$cpu2"
echo "speed-up (wall): $(echo "scale=2; $wall1 / $wall2" | bc)"
echo "load after: $(cut -d' ' -f1-3 /proc/loadavg)"
# The same curve: every column but the run ids (the stored curve lists methods in the method
# table's order, the one-process run in the order asked).
if diff <(cut -d, -f1-5,7- "$work/one.csv" | sort) <(cut -d, -f1-5,7- "$work/jobs.csv" | sort) >/dev/null; then
  echo "the same curve: yes"
else
  echo "the same curve: NO"
  exit 1
fi
