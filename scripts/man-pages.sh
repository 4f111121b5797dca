#!/usr/bin/env bash
# Man pages from the real program: pairlab.1 and one pairlab-<command>[-<sub>].1 per command of
# the tree `pairlab --help` shows, each made by help2man from that command's own --help, so a
# page can never say what the program does not; given the studio, pairlab-studio.1 from its
# --help into STUDIO_OUT_FOLDER.
#   scripts/man-pages.sh PAIRLAB OUT_FOLDER [PAIRLAB_STUDIO STUDIO_OUT_FOLDER]
set -euo pipefail

if (($# != 2 && $# != 4)); then
  echo "usage: $0 PAIRLAB OUT_FOLDER [PAIRLAB_STUDIO STUDIO_OUT_FOLDER]" >&2
  exit 2
fi
program=$(realpath "$1")
out=$2
mkdir -p "$out"
# "pairlab 0.1.0 (commit date)": the number names the pages' version.
version=$("$program" --version | awk '{ print $2 }')
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# The commands under `pairlab WORDS...` as "name<TAB>one-line help", from its Subcommands list.
commands_of() {
  "$program" "$@" --help | awk '
    /^Subcommands:/ { inside = 1; next }
    inside && /^$/ { exit }
    inside && /^  [^ ]/ { name = $1; sub(/^  [^ ]+ +/, ""); print name "\t" $0 }'
}

# help2man runs a program by name: a wrapper per command that is the real pairlab with the
# command's words in front (and "pairlab" as its name in the usage lines).
page() {
  local name=$1 summary=$2 include=$3
  shift 3
  to_page "$program" pairlab "$out" "$name" "$summary" "$include" "$@"
}

to_page() {  # PROGRAM ARGV0 FOLDER PAGE SUMMARY INCLUDE WORDS...
  local real=$1 argv0=$2 folder=$3 name=$4 summary=$5 include=$6
  shift 6
  local wrapper="$work/$name"
  printf '#!/bin/bash\nexec -a %s "%s" %s "$@"\n' "$argv0" "$real" "$*" >"$wrapper"
  chmod +x "$wrapper"
  help2man --no-info --section=1 --source="PairLab $version" --version-string="$version" \
    --name="$summary" --include="$include" --output="$folder/$name.1" "$wrapper"
}

see_also() {  # the include file: SEE ALSO the main page and the other pages
  local file=$1
  shift
  {
    echo "[SEE ALSO]"
    local first=1 p
    for p in "$@"; do
      ((first)) || echo ","
      printf '.BR %s (1)' "$p"
      first=0
    done
    echo
  } >"$file"
}

pages=()
declare -A summary words
while IFS=$'\t' read -r name help; do
  pages+=("pairlab-$name")
  summary[pairlab-$name]=$help
  words[pairlab-$name]=$name
  while IFS=$'\t' read -r sub subhelp; do
    pages+=("pairlab-$name-$sub")
    summary[pairlab-$name-$sub]=$subhelp
    words[pairlab-$name-$sub]="$name $sub"
  done < <(commands_of "$name")
done < <(commands_of)

see_also "$work/main.h2m" "${pages[@]}"
page pairlab "record, annotate and learn two-person cooperative motion" "$work/main.h2m"
for p in "${pages[@]}"; do
  see_also "$work/$p.h2m" pairlab
  # shellcheck disable=SC2086  # the command's words, split on purpose
  page "$p" "${summary[$p]}" "$work/$p.h2m" ${words[$p]}
done
echo "man-pages: ${#pages[@]} commands and pairlab.1 in $out"

if (($# == 4)); then
  mkdir -p "$4"
  see_also "$work/studio.h2m" pairlab
  # The studio is a Qt program: its --help needs a platform, never a display.
  QT_QPA_PLATFORM=offscreen to_page "$(realpath "$3")" pairlab-studio "$4" pairlab-studio \
    "the PairLab studio: participants, plan, recording, annotation, training" "$work/studio.h2m"
  echo "man-pages: pairlab-studio.1 in $4"
fi
