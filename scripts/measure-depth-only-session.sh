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
#   scripts/measure-depth-only-session.sh [build-dir]   TAKES=16 SEED=41 EPOCHS=10 METHOD=proposed
# Targets (issue 22): every take complete, suggestions within 2 frames on >= 90 % of takes, the
# depth-only model's RMSE within 10 % of the truth-trained one's.
set -euo pipefail
build=${1:-build}
pairlab=$build/app/cli/pairlab
takes=${TAKES:-16}
seed=${SEED:-41}
epochs=${EPOCHS:-10}
method=${METHOD:-proposed}
work=$(mktemp -d "${TMPDIR:-/tmp}/pairlab-depth-only-XXXXXX")
trap 'rm -rf "$work"' EXIT

quiet() {  # stderr without the progress lines
  tr '\r' '\n' | grep -v -e '^simulated [0-9]*/[0-9]* takes$' -e '^$' >&2 || true
}
depth=$work/depth-only.pairlab
truth=$work/truth.pairlab
start=$(date +%s)
nice -n 10 "$pairlab" simulate "$depth" --takes "$takes" --seed "$seed" --tracker pairlab \
  --virtual "bodies=off&body=clothed" >/dev/null 2> >(quiet)
tracked_s=$(($(date +%s) - start))
nice -n 10 "$pairlab" simulate "$truth" --takes "$takes" --seed "$seed" --virtual "noise=off" \
  >/dev/null 2> >(quiet)

complete=$("$pairlab" info "$depth" | sed -n 's/^takes by status: *complete \([0-9]*\).*/\1/p')
"$pairlab" annotate suggest "$depth" >/dev/null
within=$("$pairlab" annotate agreement "$depth" --annotators suggested,simulator --tolerance 2 |
  sed -n 's/.*mean absolute difference \([0-9.a-z/]*\) frames, within +-2 frames \([0-9.]*\)% (\([0-9]*\) takes).*/\2 % of \3 takes (mean absolute difference \1 frames)/p')

rmse() {  # the y0=true RMSE of a run trained on the study's split
  "$pairlab" split "$1" --seed "$seed" --name measure --test-fraction 0.25 >/dev/null
  nice -n 10 "$pairlab" train "$1" --split measure --labels simulator --method "$method" \
    --seed "$seed" --epochs "$epochs" --validation-fraction 0 2>/dev/null |
    sed -n 's/^y0=true: RMSE \([0-9.]*\) cm.*/\1/p'
}
rmse_depth=$(rmse "$depth")
rmse_truth=$(rmse "$truth")
# The tracked study's model on the truth's test takes: a copy of the truth study with that
# model stored under its run, evaluated there (both studies' first run and model).
cross=$work/cross.pairlab
cp "$truth" "$cross"
"$pairlab" model-export "$depth" --model 1 --out "$work/tracked.model" >/dev/null
"$pairlab" model-import "$cross" "$work/tracked.model" --run 1 >/dev/null
rmse_cross=$("$pairlab" eval "$cross" --run 1 | sed -n 's/^y0=true: RMSE \([0-9.]*\) cm.*/\1/p')

echo "takes complete: ${complete:-0} of $takes (depth only, clothed, PairLab's tracker; ${tracked_s} s)"
echo "contact-frame suggestions within 2 frames of the truth: ${within:-none}"
python3 - "$rmse_depth" "$rmse_truth" "$rmse_cross" <<'PY'
import sys
d, t, c = (float(x) for x in sys.argv[1:])
print(f"model RMSE (y0=true, test takes): trained on PairLab-tracked joints {d:.2f} cm, "
      f"on the truth's joints {t:.2f} cm: {100 * (d - t) / t:+.1f} %")
print(f"on the truth's test takes: the model trained on PairLab-tracked joints {c:.2f} cm, "
      f"on the truth's joints {t:.2f} cm: {100 * (c - t) / t:+.1f} %")
PY
