#!/usr/bin/env bash
# The demo study end to end: simulated performers -> study file -> summary -> annotation
# suggestions -> 3:1 split -> the five methods trained -> the paper's table.
# Usage: scripts/demo.sh BUILD_DIR STUDY_FILE
# PAIRLAB_DEMO_SENSOR=ideal simulates the ideal sensor instead of the realistic one (docs/simulator.md).
set -euo pipefail
build=${1:-build}
study=${2:-demo.pairlab}
pairlab="$build/app/cli/pairlab"

if [[ -e "$study" ]]; then
  backup="$study.$(date +%Y%m%d-%H%M%S).bak"
  echo "demo: moving the existing $study to $backup"
  mv "$study" "$backup"
  rm -f "$study-wal" "$study-shm"
fi

step() { echo; echo "== $*"; }

step "simulating the paper's study (22 participants, 636 takes)"
"$pairlab" simulate "$study" --seed 1 --sensor "${PAIRLAB_DEMO_SENSOR:-realistic}"
step "summary"
"$pairlab" info "$study"
if "$pairlab" annotate --help >/dev/null 2>&1; then
  step "annotation suggestions (contact frame and hands) for every take"
  "$pairlab" annotate suggest "$study"
fi
step "3:1 split, stratified by condition"
"$pairlab" split "$study" --name paper --seed 1
if "$pairlab" train --help >/dev/null 2>&1; then
  source "$(dirname "$0")/demo-train.sh"
fi
echo
echo "demo: done. Open it in the studio: $build/app/studio/pairlab-studio $study"
