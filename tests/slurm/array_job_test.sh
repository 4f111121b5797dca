#!/usr/bin/env bash
# A trivial array job on the fixture's private cluster: every task runs once, with its own
# index, and the queue empties. The ground the `--slurm` tests stand on.
set -euo pipefail
cluster=${1:?usage: array_job_test.sh CLUSTER_DIR}
# shellcheck source=tests/slurm/wait_for.sh
source "$(dirname "$0")/wait_for.sh"
skip_without_cluster "$cluster"
export "$(grep '^SLURM_CONF=' "$cluster/env")"
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT

job=$(sbatch --parsable --array=0-3 --chdir="$out" --output="$out/%a.log" \
  --wrap 'echo "task $SLURM_ARRAY_TASK_ID of $SLURM_ARRAY_JOB_ID" >>"result.$SLURM_ARRAY_TASK_ID"')
[[ "$job" =~ ^[0-9]+$ ]] || {
  echo "FAILED: sbatch printed no job id: $job"
  exit 1
}
wait_for 120 job_is_gone "$job" || {
  echo "FAILED: job $job still queued after 120 s:"
  squeue
  exit 1
}
failed=0
for task in 0 1 2 3; do
  got=$(cat "$out/result.$task" 2>/dev/null || echo "(no result)")
  if [[ "$got" != "task $task of $job" ]]; then
    echo "FAILED: task $task wrote: $got"
    failed=1
  fi
done
extra=$(find "$out" -name 'result.*' | wc -l)
((extra == 4)) || {
  echo "FAILED: $extra results for 4 tasks"
  failed=1
}
((failed == 0)) && echo "array job $job: 4 tasks, each ran once"
exit $failed
