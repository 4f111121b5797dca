# shellcheck shell=bash
# Sourced by the cluster tests. wait_for SECONDS COMMAND...: polls COMMAND until it succeeds,
# false after the deadline. The deadlines are generous (a loaded machine, a sanitizer build);
# `sbatch --wait` is not used because it polls at 2, 10 and 42 s.
wait_for() {
  local deadline=$((SECONDS + $1))
  shift
  until "$@"; do
    ((SECONDS < deadline)) || return 1
    sleep 0.1
  done
}

# squeue -j also lists a finished job until MinJobAge has passed: ask for the live states.
job_is_gone() {
  local live
  live=$(squeue -h -j "$1" -t PENDING,CONFIGURING,RUNNING,COMPLETING,SUSPENDED) || return 1
  [[ -z "$live" ]]
}

# Skips (exit 77) when the fixture noted why the cluster could not start.
skip_without_cluster() {
  local env=$1/env
  if grep -q '^PAIRLAB_TEST_SLURM_UNAVAILABLE=' "$env" 2>/dev/null; then
    echo "SKIPPED: $(sed -n 's/^PAIRLAB_TEST_SLURM_UNAVAILABLE=//p' "$env")"
    exit 77
  fi
}
