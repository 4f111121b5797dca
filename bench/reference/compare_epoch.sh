#!/usr/bin/env bash
# One epoch of the proposed model at the paper's sizes (477 clips, 120 frames, hidden 256,
# batch 32) in PairLab and in the PyTorch reference; last line:
#   epoch_seconds pairlab=X reference=Y ratio=Y/X
# Usage: bench/reference/compare_epoch.sh [BUILD_DIR]
# The reference uses Debian's python3-torch with libopenblas0-pthread (PAIRLAB_WITH_TORCH=1
# scripts/install-deps.sh), torch on 1 thread. It runs once per OpenBLAS configuration below and
# Y is the fastest (on a loaded machine 1 OpenBLAS thread can beat 2, and OpenBLAS's own choice
# of kernels for this CPU can lose to Haswell's). OPENBLAS_CORETYPE and OPENBLAS_L2_SIZE are
# unset for this command only, except where a configuration sets the core type.
set -euo pipefail
build="${1:-build}"
here="$(cd "$(dirname "$0")" && pwd)"
pairlab=$("$build/bench/trainer_bench" --benchmark_filter='BM_ProposedEpoch/2' \
  --benchmark_format=csv 2>/dev/null | awk -F, '/BM_ProposedEpoch\/2/ {print $3}')
reference=
for config in "2 auto" "1 auto" "2 Haswell" "1 Haswell"; do
  read -r threads core <<<"$config"
  coretype=()
  [ "$core" = auto ] || coretype=(OPENBLAS_CORETYPE="$core")
  seconds=$(env -u OPENBLAS_CORETYPE -u OPENBLAS_L2_SIZE OPENBLAS_NUM_THREADS="$threads" \
    "${coretype[@]}" LD_LIBRARY_PATH=/usr/lib/x86_64-linux-gnu/openblas-pthread \
    /usr/bin/python3 "$here/proposed_epoch.py" | sed -n 's/^reference_epoch_seconds=//p')
  echo "reference openblas_threads=$threads coretype=$core seconds=$seconds"
  reference=$(python3 -c "import sys; a = sys.argv[1:]; print(min(map(float, a)))" \
    $reference $seconds)
done
python3 - "$pairlab" "$reference" <<'PY'
import sys
p, r = float(sys.argv[1]), float(sys.argv[2])
print(f"epoch_seconds pairlab={p:.3f} reference={r:.3f} ratio={r / p:.2f}")
PY
