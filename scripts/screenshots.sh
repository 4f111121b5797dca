#!/usr/bin/env bash
# The README's pictures of every studio page at 1280x800, made from a small simulated study
# with a few annotations (an accept, a reject, hands that differ from the plan, two annotators
# apart), a split and two short runs (proposed and conventional) for the Train and Live pages.
# Usage: scripts/screenshots.sh [BUILD_DIR] [OUT_DIR]   (offscreen: no display needed;
# PAIRLAB_SHOT_SIZE=1024x700 for the smaller screen)
set -euo pipefail
build=${1:-build}
out=${2:-docs/images}
pairlab="$build/app/cli/pairlab"
studio="$build/app/studio/pairlab-studio"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
study="$work/shots.pairlab"
export QT_QPA_PLATFORM=offscreen

"$pairlab" simulate "$study" --takes 60 --direct >/dev/null
"$pairlab" annotate suggest "$study" >/dev/null
"$pairlab" annotate set "$study" P01-P02-RR-high-1 --annotator ana --contact 55 --hands RR --accept
"$pairlab" annotate set "$study" P03-P04-LR-low-1 --annotator ana --reject --flag glitch
"$pairlab" annotate set "$study" P04-P05-LL-high-1 --annotator ana --hands BB
"$pairlab" annotate set "$study" P05-P06-BB-middle-1 --annotator ana --contact 40 --hands BB --accept
"$pairlab" annotate set "$study" P05-P06-BB-middle-1 --annotator ben --contact 52 --hands BB --accept
"$pairlab" split "$study" --name paper --seed 1 >/dev/null
"$pairlab" train "$study" --split paper --method vogt --labels simulator --epochs 3 >/dev/null
"$pairlab" train "$study" --split paper --method proposed --labels simulator --epochs 3 \
  --hidden 64 >/dev/null

shot() {  # page [extra options]
  local page=$1
  shift
  "$studio" --screenshot "$out/$page-page.png" --open "$study" --page "$page" --size "$size" "$@"
}
mkdir -p "$out"
size=${PAIRLAB_SHOT_SIZE:-1280x800}
shot participants
shot grid
shot takes
shot clips --take P04-P05-LL-high-1
shot train
shot live
# The Session page writes the session's progress into the study: it goes last, on a copy.
"$pairlab" backup "$study" "$work/session.pairlab" >/dev/null
study="$work/session.pairlab"
shot session
echo "screenshots: $(ls "$out"/*-page.png | wc -l) pages in $out"
