#!/usr/bin/env bash
# The pilot-study measurement of docs/decisions/2026-12-24-pilot-studies.md: simulated pilots
# (2 pairs, one hand combination, 12 repetitions, the pilot choreography; sim/pilot.h) of
# several seeds, each split by pair (one pair trains, the other tests), the proposed and the
# conventional method trained with PairLab's defaults from random weights and fine-tuned from a
# base pretrained on another simulated population (other performers, the default choreography
# varied). Prints one line per run and the table with 95 % intervals over seeds.
#   scripts/measure-pilot.sh [build-dir]      SEEDS="11 12 13" TAKES=120 PRETRAIN_EPOCHS=30
# PRETRAIN_FLAGS: more flags of the BASE models' `pairlab pretrain` (e.g. the contact terms).
# DEMO=1: the demo's study instead (`pairlab simulate --seed 1 --sensor realistic --direct`, the
# paper split of seed 1, 477 training takes), each seed of SEEDS (default 1 2 3) one run of 20
# epochs (EPOCHS) on it: the decision note's demo rows.
set -euo pipefail
build=${1:-build}
pairlab=$build/app/cli/pairlab
demo=${DEMO:-0}
if [[ $demo == 1 ]]; then seeds=${SEEDS:-"1 2 3"}; else seeds=${SEEDS:-"11 12 13 14 15"}; fi
demo_epochs=${EPOCHS:-20}
takes=${TAKES:-160}
pretrain_epochs=${PRETRAIN_EPOCHS:-30}
pretrain_flags=${PRETRAIN_FLAGS:-}
methods=${METHODS:-"proposed vogt"}
# One variant a line: its name, '|', the flags it adds to `pairlab train` (BASE: the method's
# pretrained base model). No flags: PairLab's defaults, which pretrain a small study's proposed
# run from the default base (docs/trainer.md, "Pretraining by default").
variants=${VARIANTS:-"scratch|--no-pretrain
pretrained|--init-from BASE
defaults|"}
work=$(mktemp -d "${TMPDIR:-/tmp}/pairlab-pilot-XXXXXX")
trap 'rm -rf "$work"' EXIT
# The default base is built in the measurement's own cache, from its recipe, every time.
export XDG_CACHE_HOME=$work/cache
unset PAIRLAB_PRETRAIN
results=$work/results.csv
echo "seed,method,start,rmse_cm,bone_std_cm,contact_frame_error,hand_error_cm,epochs" >"$results"

# The pretraining population: like a pilot (heights, hands), never the measured pilots' people.
# Built only when a variant starts from it (a minute or more per method here).
if [[ $variants == *BASE* ]]; then
  nice -n 10 "$pairlab" simulate "$work/like.pairlab" --pilot --direct --seed 900 >/dev/null
  for m in $methods; do
    # shellcheck disable=SC2086  # the flags are words
    nice -n 10 "$pairlab" pretrain "$work/base-$m.plm" --like "$work/like.pairlab" --method "$m" \
      --takes "$takes" --epochs "$pretrain_epochs" --seed 901 $pretrain_flags 2>/dev/null
  done
fi

metrics() {  # the y0=true line of `pairlab train` as CSV fields
  sed -n 's/^y0=true: RMSE \([0-9.]*\) cm, bone-length std \([0-9.]*\) cm, contact-frame error \([0-9.]*\), hand error \([0-9.]*\) cm.*/\1,\2,\3,\4/p'
}
if [[ $demo == 1 ]]; then
  nice -n 10 "$pairlab" simulate "$work/demo.pairlab" --seed 1 --sensor realistic --direct \
    >/dev/null 2>&1
  nice -n 10 "$pairlab" split "$work/demo.pairlab" --name paper --seed 1 >/dev/null
fi
for s in $seeds; do
  if [[ $demo == 1 ]]; then
    study=$work/demo.pairlab split=paper run_flags="--epochs $demo_epochs"
  else
    study=$work/pilot-$s.pairlab split=pilot run_flags=
    nice -n 10 "$pairlab" simulate "$study" --pilot --direct --pilot-pairs 2 --seed "$s" >/dev/null
    nice -n 10 "$pairlab" split "$study" --kind participant-disjoint --test-fraction 0.5 \
      --seed "$s" --name pilot >/dev/null
  fi
  for m in $methods; do
    while IFS='|' read -r start flags; do
      [[ -z $start ]] && continue
      flags=${flags//BASE/$work/base-$m.plm}
      # shellcheck disable=SC2086  # the variant's flags are words
      out=$(nice -n 10 "$pairlab" train "$study" --split "$split" --labels simulator --method "$m" \
        --seed "$s" $run_flags $flags 2>"$work/stderr") || {
        # A flag the method does not take (--keep-bones for vogt): no row, the reason shown.
        echo "$s,$m,$start: refused: $(tail -n 1 "$work/stderr")" >&2
        continue
      }
      epochs=$(sed -n 's/.* after \([0-9]*\) epochs (best \([0-9]*\)).*/\1\/\2/p' <<<"$out")
      echo "$s,$m,$start,$(metrics <<<"$out"),$epochs" | tee -a "$results"
    done <<<"$variants"
  done
done

python3 - "$results" <<'PY'
import csv, statistics, sys
from math import sqrt
T = {1: 12.706, 2: 4.303, 3: 3.182, 4: 2.776, 5: 2.571, 6: 2.447, 7: 2.365, 8: 2.306, 9: 2.262}
rows = list(csv.DictReader(open(sys.argv[1])))
keys = ["rmse_cm", "bone_std_cm", "contact_frame_error", "hand_error_cm"]
print("| method | start | seeds | RMSE cm | bone-length std cm | contact-frame error | hand error at contact cm |")
print("|---|---|---|---|---|---|---|")
for m in dict.fromkeys(r["method"] for r in rows):
    for start in dict.fromkeys(r["start"] for r in rows):
        group = [r for r in rows if r["method"] == m and r["start"] == start]
        if not group:
            continue
        cells = []
        for k in keys:
            v = [float(r[k]) for r in group]
            mean = statistics.mean(v)
            half = T.get(len(v) - 1, 1.96) * statistics.stdev(v) / sqrt(len(v)) if len(v) > 1 else float("nan")
            cells.append(f"{mean:.2f} ± {half:.2f}")
        print(f"| {m} | {start} | {len(group)} | " + " | ".join(cells) + " |")
PY
