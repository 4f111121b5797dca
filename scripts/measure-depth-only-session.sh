#!/usr/bin/env bash
# The issue-22 depth-only measurement: a session recorded through the virtual Kinect with its
# bodies switched off (depth only) and the clothed body model PairLab's tracker never trained on,
# its joints from PairLab's tracker; beside it the same takes (same seed, same plan cells) with
# the simulator's truth joints. Prints how many takes completed with two bodies, how many
# contact-frame suggestions fall within 2 frames of the truth, and the test RMSE of a model
# trained on each study (the same split seed, the same method and epochs), each on its own
# study's test takes and, for the tracked one, also on the truth's test takes (the same takes:
# a model is compared with another on the same targets; the tracked study's own targets carry
# the tracker's error, which no model can predict).
#   scripts/measure-depth-only-session.sh [build-dir]
#     TAKES=16 SEED=41 EPOCHS=10 METHOD=proposed REPEATS=9 KEEP= CLEAN=...
# REPEATS=N trains each study N times (training seeds SEED..SEED+N-1, one split) and prints each
# pair and the medians: a small study's test RMSE moves by centimetres from one training seed to
# the next (4.96-6.86 cm over nine seeds of one truth study of 32 takes), more than the
# tracker's effect; a run takes about a second. KEEP=DIR keeps the studies in DIR. CLEAN is the
# cleaning recipe also measured (default "fill-gaps --max-gap 200;smooth --window 15"; none to
# leave it out).
# Targets (issue 22): every take complete, suggestions within 2 frames on >= 90 % of takes, the
# depth-only model's RMSE within 10 % of the truth-trained one's.
set -euo pipefail
build=${1:-build}
pairlab=$build/app/cli/pairlab
takes=${TAKES:-16}
seed=${SEED:-41}
epochs=${EPOCHS:-10}
method=${METHOD:-proposed}
repeats=${REPEATS:-9}
clean=${CLEAN:-fill-gaps --max-gap 200;smooth --window 15}
if [ -n "${KEEP:-}" ]; then
  work=$KEEP
  mkdir -p "$work"
  rm -rf "$work"/*.pairlab "$work"/*-depth "$work"/*.model
else
  work=$(mktemp -d "${TMPDIR:-/tmp}/pairlab-depth-only-XXXXXX")
  trap 'rm -rf "$work"' EXIT
fi
# A take the virtual Kinect leaves 3 s without a frame is lost: on a loaded machine that is the
# machine, not the tracker (docs/virtual-kinect.md).
export PAIRLAB_TIMEOUT_SCALE=${PAIRLAB_TIMEOUT_SCALE:-3}

quiet() {  # stderr without the progress lines
  tr '\r' '\n' | grep -v -e '^simulated [0-9]*/[0-9]* takes$' -e '^$' >&2 || true
}
depth=$work/depth-only.pairlab
truth=$work/truth.pairlab
# One take at a time, so that a loaded machine records the same frames (the split draws the
# same takes by key in both studies whatever their ids: dataset/split.h).
start=$(date +%s)
nice -n 10 "$pairlab" simulate "$depth" --takes "$takes" --seed "$seed" --threads 1 \
  --tracker pairlab --virtual "bodies=off&body=clothed" >/dev/null 2> >(quiet)
tracked_s=$(($(date +%s) - start))
nice -n 10 "$pairlab" simulate "$truth" --takes "$takes" --seed "$seed" --threads 1 \
  --virtual "noise=off" >/dev/null 2> >(quiet)

complete=$("$pairlab" info "$depth" | sed -n 's/^takes by status: *complete \([0-9]*\).*/\1/p')
"$pairlab" annotate suggest "$depth" >/dev/null
within=$("$pairlab" annotate agreement "$depth" --annotators suggested,simulator --tolerance 2 |
  sed -n 's/.*mean absolute difference \([0-9.a-z/]*\) frames, within +-2 frames \([0-9.]*\)% (\([0-9]*\) takes).*/\2 % of \3 takes (mean absolute difference \1 frames)/p')

train() {  # STUDY SEED: "run model rmse" of a run trained on the study's split (y0=true RMSE)
  nice -n 10 "$pairlab" train "$1" --split measure --labels simulator --method "$method" \
    --seed "$2" --epochs "$epochs" --validation-fraction 0 2>/dev/null |
    sed -n -e 's/^run \([0-9]*\) (.*, model \([0-9]*\)$/\1 \2/p' \
      -e 's/^y0=true: RMSE \([0-9.]*\) cm.*/\1/p' | tr '\n' ' '
  echo
}
for study in "$depth" "$truth"; do
  "$pairlab" split "$study" --seed "$seed" --name measure --test-fraction 0.25 >/dev/null
done
# The comparison holds only on the same test takes: a take incomplete in one study moves others.
same_split=yes
if ! diff <("$pairlab" split "$depth" --show measure) <("$pairlab" split "$truth" --show measure) \
  >/dev/null; then
  same_split=no
fi
# The tracked study cleaned as a lab cleans PairLab-tracked takes before training (CLEAN: steps
# separated by ';', each given to `pairlab clean --every-take`; docs/annotation.md, "Takes of
# PairLab's tracker"). CLEAN=none leaves it out.
cleaned=$work/cleaned.pairlab
if [ "$clean" != none ]; then
  cp "$depth" "$cleaned"
  IFS=';' read -ra steps <<<"$clean"
  for step in "${steps[@]}"; do
    # shellcheck disable=SC2086 # a step is a subcommand and its flags
    "$pairlab" clean "$cleaned" --every-take $step --annotator measure >/dev/null
  done
fi
# A study's model on the truth's test takes: a copy of the truth study with that model stored
# under the truth's run of the same seed, evaluated there.
on_truth() {  # STUDY MODEL TRUTH_RUN
  local cross=$work/cross.pairlab
  cp "$truth" "$cross"
  "$pairlab" model-export "$1" --model "$2" --out "$work/tracked.model" >/dev/null
  "$pairlab" model-import "$cross" "$work/tracked.model" --run "$3" >/dev/null
  "$pairlab" eval "$cross" --run "$3" | sed -n 's/^y0=true: RMSE \([0-9.]*\) cm.*/\1/p'
}
results=()
for ((r = 0; r < repeats; ++r)); do
  read -r _ depth_model rmse_depth < <(train "$depth" $((seed + r)))
  read -r truth_run _ rmse_truth < <(train "$truth" $((seed + r)))
  rmse_cross=$(on_truth "$depth" "$depth_model" "$truth_run")
  rmse_cleaned=nan
  if [ "$clean" != none ]; then
    read -r _ cleaned_model _ < <(train "$cleaned" $((seed + r)))
    rmse_cleaned=$(on_truth "$cleaned" "$cleaned_model" "$truth_run")
  fi
  results+=("$((seed + r)) $rmse_depth $rmse_truth $rmse_cross $rmse_cleaned")
done

echo "takes complete: ${complete:-0} of $takes (depth only, clothed, PairLab's tracker; ${tracked_s} s)"
echo "contact-frame suggestions within 2 frames of the truth: ${within:-none}"
[ "$same_split" = yes ] ||
  echo "warning: the two studies split different takes; the model figures compare other test takes"
printf '%s\n' "${results[@]}" | CLEAN="$clean" python3 -c '
import math, os, statistics, sys
rows = [[float(x) for x in line.split()] for line in sys.stdin if line.strip()]
def pct(a, b):
    return 100 * (a - b) / b
cleaned = not math.isnan(rows[0][4])
for s, d, t, c, k in rows:
    line = (f"training seed {s:.0f}: model RMSE (y0=true, test takes): trained on PairLab-tracked "
            f"joints {d:.2f} cm, on the truth joints {t:.2f} cm: {pct(d, t):+.1f} %; on the truth "
            f"test takes {c:.2f} cm: {pct(c, t):+.1f} %")
    if cleaned:
        line += f"; cleaned, on the truth test takes {k:.2f} cm: {pct(k, t):+.1f} %"
    print(line)
d, t, c, k = (statistics.median(r[i] for r in rows) for i in (1, 2, 3, 4))
if len(rows) > 1:
    line = (f"medians of {len(rows)} training seeds: tracked {d:.2f} cm, truth {t:.2f} cm, tracked "
            f"on the truth test takes {c:.2f} cm: {pct(c, t):+.1f} %")
    if cleaned:
        recipe = os.environ["CLEAN"]
        line += f"; cleaned ({recipe}) {k:.2f} cm: {pct(k, t):+.1f} %"
    print(line)
'
