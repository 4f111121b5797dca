#!/usr/bin/env bash
# The studio's ScreenTest on real X screens, 1024x700 and 1280x800, each an Xvfb server with a
# window manager (openbox) that frames the window as a desktop would. Exit 77 (CTest: skipped,
# with the reason) when Xvfb or openbox is missing; scripts/install-deps.sh installs both.
# Usage: tests/studio/on_screen.sh STUDIO_TEST
set -uo pipefail
studio_test=$1
for tool in Xvfb openbox; do
  if ! command -v "$tool" >/dev/null; then
    echo "skipped: $tool is not installed (scripts/install-deps.sh installs it)"
    exit 77
  fi
done
work=$(mktemp -d)
pids=()
cleanup() {
  for pid in "${pids[@]}"; do kill "$pid" 2>/dev/null; done
  wait 2>/dev/null
  rm -rf "$work"
}
trap cleanup EXIT
status=0
for size in 1024x700 1280x800; do
  # -displayfd: the server picks a free display and writes its number when it is ready.
  Xvfb -displayfd 3 -screen 0 "${size}x24" -nolisten tcp 3>"$work/display" 2>"$work/xvfb.log" &
  pids+=($!)
  for _ in $(seq 100); do [[ -s $work/display ]] && break; sleep 0.1; done
  if [[ ! -s $work/display ]]; then
    echo "Xvfb did not start:"; cat "$work/xvfb.log"; exit 1
  fi
  display=":$(head -n 1 "$work/display")"
  : >"$work/display"
  DISPLAY=$display openbox --sm-disable >"$work/openbox.log" 2>&1 &
  pids+=($!)
  echo "== ${size} on ${display} with openbox"
  if ! env DISPLAY="$display" QT_QPA_PLATFORM=xcb PAIRLAB_SCREEN_SIZE="$size" \
    PAIRLAB_STUDIO_TESTS=ScreenTest "$studio_test"; then
    status=1
  fi
done
exit $status
