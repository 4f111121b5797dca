#!/usr/bin/env bash
# One epoch of the proposed model at the paper's sizes (477 clips, 120 frames, hidden 256,
# batch 32) in PairLab and in the PyTorch reference; last line:
#   epoch_seconds pairlab=X reference=Y ratio=Y/X
# Usage: bench/reference/compare_epoch.sh [BUILD_DIR]
# The reference uses Debian's python3-torch with libopenblas0-pthread (PAIRLAB_WITH_TORCH=1
# scripts/install-deps.sh), torch on 1 thread, OpenBLAS on 2. OPENBLAS_CORETYPE and
# OPENBLAS_L2_SIZE are unset for this command only, so OpenBLAS picks its kernels itself.
set -euo pipefail
build="${1:-build}"
here="$(cd "$(dirname "$0")" && pwd)"
pairlab=$("$build/bench/trainer_bench" --benchmark_filter='BM_ProposedEpoch/2' \
  --benchmark_format=csv 2>/dev/null | awk -F, '/BM_ProposedEpoch\/2/ {print $3}')
reference=$(env -u OPENBLAS_CORETYPE -u OPENBLAS_L2_SIZE OPENBLAS_NUM_THREADS=2 \
  LD_LIBRARY_PATH=/usr/lib/x86_64-linux-gnu/openblas-pthread \
  /usr/bin/python3 "$here/proposed_epoch.py" | sed -n 's/^reference_epoch_seconds=//p')
python3 - "$pairlab" "$reference" <<'PY'
import sys
p, r = float(sys.argv[1]), float(sys.argv[2])
print(f"epoch_seconds pairlab={p:.3f} reference={r:.3f} ratio={r / p:.2f}")
PY
