#!/usr/bin/env bash
# The pairlab commands on a server study, as a user types them: init, participants, info,
# a recorded-like take from the simulator's import path, and a clear one-line error for a
# location with a password or a missing study. Against the ctest fixture's cluster.
set -euo pipefail
cluster=${1:?usage: cli_server_test.sh CLUSTER_DIR PAIRLAB}
pairlab=${2:?usage: cli_server_test.sh CLUSTER_DIR PAIRLAB}
if grep -q '^PAIRLAB_TEST_PG_UNAVAILABLE=' "$cluster/env"; then
  echo "SKIPPED: $(sed -n 's/^PAIRLAB_TEST_PG_UNAVAILABLE=//p' "$cluster/env")"
  exit 77
fi
admin_uri=$(sed -n 's/^PAIRLAB_TEST_PG_URI=//p' "$cluster/env")
export PGPASSFILE="$cluster/pgpass"
schema="cli_$$"
uri="$admin_uri?options=-csearch_path%3D$schema"
simulated="sim_$$"
simulated_uri="$admin_uri?options=-csearch_path%3D$simulated"
trap 'psql "$admin_uri" -Xq -c "DROP SCHEMA IF EXISTS $schema CASCADE; DROP SCHEMA IF EXISTS $simulated CASCADE" >/dev/null 2>&1 || true' EXIT

passed=0
failed=0
check() {  # check WHAT EXPECTED-SUBSTRING COMMAND...
  local what=$1 expected=$2
  shift 2
  local out
  out=$("$@" 2>&1) && local rc=0 || local rc=$?
  if [[ "$out" == *"$expected"* ]]; then passed=$((passed + 1)); else
    echo "FAILED: $what: exit $rc, output: $out"
    failed=$((failed + 1))
  fi
}
check "init" "created" "$pairlab" init "$uri" --name lab-study
check "add participant" "P07" "$pairlab" participants add "$uri" --code P07 --height 1.7
check "list participants" "P07" "$pairlab" participants list "$uri"
check "info names the study" "lab-study" "$pairlab" info "$uri"
check "init again is refused" "already holds a PairLab study" "$pairlab" init "$uri"
check "a password is refused" "~/.pgpass" "$pairlab" info "postgresql://ana:secret@127.0.0.1/x"
check "a missing study is named" "no PairLab study" "$pairlab" info "$admin_uri?options=-csearch_path%3Dnothing_here_$$"
# A new study made by simulate on a server is created there (no file to build aside and
# rename), and a second simulate fills it further.
check "simulate makes a new server study" "simulated 2/2 takes" "$pairlab" simulate "$simulated_uri" --takes 2 --direct
check "simulate fills it further" "simulated 2/2 takes" "$pairlab" simulate "$simulated_uri" --takes 2 --direct
check "its takes are there" "636 plan cells, 4 takes" "$pairlab" info "$simulated_uri"
echo "cli on a server: $passed passed, $failed failed"
((failed == 0))
