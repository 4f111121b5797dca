#!/usr/bin/env bash
# Runs every benchmark of a build, then the PyTorch comparison when python3-torch is there.
# Usage: scripts/bench.sh BUILD_DIR. Numbers are medians of repetitions on this machine; the
# machines are shared, so compare ratios taken in the same run, not absolute times.
set -euo pipefail
build=${1:-build}
for bench in "$build"/bench/*_bench; do
  echo "== $(basename "$bench")"
  "$bench" --benchmark_repetitions=3 --benchmark_report_aggregates_only=true
done
if python3 -c "import torch" 2>/dev/null; then
  echo "== PairLab vs PyTorch, one epoch of the proposed model"
  "$(dirname "$0")/../bench/reference/compare_epoch.sh" "$build"
else
  echo "== PyTorch reference skipped (PAIRLAB_WITH_TORCH=1 make deps installs it)"
fi
