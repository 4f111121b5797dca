#!/usr/bin/env bash
# Jobs outlive slurmd: stopping the cluster must cancel a running job and wait for it, or a
# test's worker would go on writing into a study after its cluster is gone.
set -euo pipefail
script=${1:?usage: stop_with_running_job_test.sh SLURM_CLUSTER_SH DIR}
dir=${2:?usage: stop_with_running_job_test.sh SLURM_CLUSTER_SH DIR}
# shellcheck source=tests/slurm/wait_for.sh
source "$(dirname "$0")/wait_for.sh"
PAIRLAB_SLURM_ALLOW_MISSING=1 "$script" start "$dir" >/dev/null
skip_without_cluster "$dir"
trap '"$script" stop "$dir" >/dev/null 2>&1 || true' EXIT
export "$(grep '^SLURM_CONF=' "$dir/env")"
marker=$(mktemp -u)
job=$(sbatch --parsable --output=/dev/null --wrap "echo \$\$ >$marker.tmp && mv $marker.tmp $marker && exec sleep 600")
wait_for 120 test -s "$marker" || {
  echo "FAILED: job $job did not start within 120 s"
  squeue
  exit 1
}
pid=$(cat "$marker")
rm -f "$marker"
"$script" stop "$dir"
if kill -0 "$pid" 2>/dev/null; then
  echo "FAILED: job $job (pid $pid) still runs after the cluster stopped"
  kill "$pid"
  exit 1
fi
[[ ! -e "$dir" ]] || {
  echo "FAILED: $dir is left behind"
  exit 1
}
echo "job $job ended with its cluster"
