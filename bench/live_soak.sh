#!/usr/bin/env bash
# The live partner for SECONDS (default 600) as a lab runs it: a proposed model trained on the
# simulated paper study, `pairlab live --record` against the virtual Kinect at 30 fps (depth
# rendered, B not tracked: the robot), and a subscriber in another process reading every
# message. Prints the command's own summary (frames generated, dropped, Generator step, the
# recorded take), the subscriber's (messages, lost, frame arrival -> B generated and -> message
# received, median / p99 / max), the CPU, and the load average before and after.
# Usage: bench/live_soak.sh [BUILD_DIR] [SECONDS]   (EPOCHS=5 by default; STUDY=s.pairlab
#        MODEL=N use a trained model of an existing study instead, which gets the live take)
set -euo pipefail
build=${1:-build}
seconds=${2:-600}
pairlab="$build/app/cli/pairlab"
work=$(mktemp -d "${TMPDIR:-/tmp}/pairlab_live_soak.XXXXXX")
trap 'rm -rf "$work"' EXIT
study="$work/soak.pairlab"

echo "live_soak: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), $(nproc) cores"
if [[ -n "${STUDY:-}" && -n "${MODEL:-}" ]]; then
  # A study and model made already (the live take is added to that study).
  study=$STUDY
  model=$MODEL
  echo "live_soak: $study, model $model"
else
  "$pairlab" simulate "$study" --seed 1 --direct >/dev/null
  "$pairlab" split "$study" --name soak --seed 1 >/dev/null
  trained=$("$pairlab" train "$study" --method proposed --split soak --epochs "${EPOCHS:-5}" \
    --seed 1 --labels simulator | grep -o 'model [0-9]*' | tail -1)
  model=${trained#model }
  echo "live_soak: trained ${trained} (proposed, ${EPOCHS:-5} epochs max, default hidden size)"
fi

port=$((20000 + RANDOM % 20000))
endpoint="tcp://127.0.0.1:$port"
echo "live_soak: load average before: $(cut -d' ' -f1-3 /proc/loadavg)"
"$build/bench/live_subscriber" "$endpoint" --summary --idle 5 >"$work/subscriber.txt" &
subscriber=$!
"$pairlab" live "$study" --model "$model" --cell 1 --record --duration "$seconds" \
  --publish "$endpoint" --wait-subscribers 1 | grep -v '^publishing\|^recording\|subscriber(s)'
echo "live_soak: load average after: $(cut -d' ' -f1-3 /proc/loadavg)"
wait "$subscriber"
sed 's/^/subscriber: /' "$work/subscriber.txt"
