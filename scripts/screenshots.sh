#!/usr/bin/env bash
# The README's pictures of every studio page at 1280x800. From the demo study when one is given
# (`make demo` makes it; its runs are 20+ epochs, as a user's are), on a copy so nothing is
# written into it; without one, from a small simulated study. Either way a few annotations are
# added (an accept, a reject, hands that differ from the plan, two annotators apart) and, on
# the small study, a split and two short runs (proposed and conventional).
# Usage: scripts/screenshots.sh [BUILD_DIR] [OUT_DIR] [STUDY]   (offscreen: no display needed;
# PAIRLAB_SHOT_SIZE=1024x700 for the smaller screen)
set -euo pipefail
build=${1:-build}
out=${2:-docs/images}
source_study=${3:-}
pairlab="$build/app/cli/pairlab"
studio="$build/app/studio/pairlab-studio"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
study="$work/shots.pairlab"
export QT_QPA_PLATFORM=offscreen

if [[ -n $source_study ]]; then
  "$pairlab" backup "$source_study" "$study" >/dev/null
else
  "$pairlab" simulate "$study" --takes 60 --direct >/dev/null
  "$pairlab" annotate suggest "$study" >/dev/null
fi
"$pairlab" annotate set "$study" P01-P02-RR-high-r1-t1 --annotator ana --contact 55 --hands RR --accept
"$pairlab" annotate set "$study" P03-P04-LR-low-r1-t1 --annotator ana --reject --flag glitch
"$pairlab" annotate set "$study" P04-P05-LL-high-r1-t1 --annotator ana --hands BB
"$pairlab" annotate set "$study" P05-P06-BB-middle-r1-t1 --annotator ana --contact 40 --hands BB --accept
"$pairlab" annotate set "$study" P05-P06-BB-middle-r1-t1 --annotator ben --contact 52 --hands BB --accept
if [[ -z $source_study ]]; then
  "$pairlab" split "$study" --name paper --seed 1 >/dev/null
  "$pairlab" train "$study" --split paper --method vogt --labels simulator --epochs 3 >/dev/null
  "$pairlab" train "$study" --split paper --method proposed --labels simulator --epochs 3 \
    --hidden 64 >/dev/null
fi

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
shot clips --take P04-P05-LL-high-r1-t1
shot train
shot live
# The Session page writes the session's progress into the study: it goes last, on a copy.
"$pairlab" backup "$study" "$work/session.pairlab" >/dev/null
study="$work/session.pairlab"
shot session
echo "screenshots: $(ls "$out"/*-page.png | wc -l) pages in $out"
