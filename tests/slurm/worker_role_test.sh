#!/usr/bin/env bash
# A worker (`pairlab work`, what every task of a --slurm job runs) whose login may not write
# training runs is refused with one line saying which login and which role it needs, before it
# claims anything; a trainer's login works. Runs against the PostgreSQL cluster of the ctest
# fixture (scripts/pg-cluster.sh); skips, saying why, only without the server programs.
set -euo pipefail
cluster=${1:?usage: worker_role_test.sh PG_CLUSTER_DIR PAIRLAB}
pairlab=${2:?usage: worker_role_test.sh PG_CLUSTER_DIR PAIRLAB}
source_dir=$(cd "$(dirname "$0")/../.." && pwd)
if grep -q '^PAIRLAB_TEST_PG_UNAVAILABLE=' "$cluster/env"; then
  echo "SKIPPED: $(sed -n 's/^PAIRLAB_TEST_PG_UNAVAILABLE=//p' "$cluster/env")"
  exit 77
fi
admin_uri=$(sed -n 's/^PAIRLAB_TEST_PG_URI=//p' "$cluster/env")
work=$(mktemp -d)
schema="workers_$$"
prefix="pairlab_workers_$$"
cleanup() {
  PGPASSFILE="$cluster/pgpass" psql "$admin_uri" -Xq -c "DROP SCHEMA IF EXISTS $schema CASCADE" \
    -c "DROP ROLE IF EXISTS ana_$$, tom_$$" \
    -c "DROP OWNED BY ${prefix}_reader, ${prefix}_recorder, ${prefix}_annotator, ${prefix}_trainer" \
    -c "DROP ROLE IF EXISTS ${prefix}_reader, ${prefix}_recorder, ${prefix}_annotator, ${prefix}_trainer" \
    >/dev/null 2>&1 || true
  rm -rf "$work"
}
trap cleanup EXIT

export PGPASSFILE="$cluster/pgpass"
study_uri="$admin_uri?options=-csearch_path%3D$schema"
"$pairlab" simulate "$work/s.pairlab" --takes 3 --direct >/dev/null 2>&1
"$pairlab" copy "$work/s.pairlab" "$study_uri" >/dev/null
"$source_dir/scripts/pg-roles.sh" "$study_uri" "$prefix" >/dev/null
port=$(echo "$admin_uri" | sed -n 's|.*:\([0-9]*\)/.*|\1|p')
cp "$cluster/pgpass" "$work/pgpass"
for login in ana tom; do
  role=annotator
  [[ $login == tom ]] && role=trainer
  password=$(head -c 12 /dev/urandom | base64 | tr -d '/+=')
  psql "$admin_uri" -Xq -v ON_ERROR_STOP=1 \
    -c "CREATE ROLE ${login}_$$ LOGIN PASSWORD '$password' IN ROLE ${prefix}_$role"
  printf '127.0.0.1:%s:*:%s_%s:%s\n' "$port" "$login" "$$" "$password" >>"$work/pgpass"
done
chmod 600 "$work/pgpass"
export PGPASSFILE="$work/pgpass"

failed=0
ana_uri="${study_uri/pairlab_admin@/ana_$$@}"
if out=$("$pairlab" work "$ana_uri" 2>&1); then
  echo "FAILED: an annotator's login was let work: $out"
  failed=1
else
  expected="the login 'ana_$$' may not claim runs: it may not write training runs (it needs the study's trainer role"
  if [[ "$out" != *"$expected"* || $(printf '%s\n' "$out" | wc -l) -ne 1 ]]; then
    echo "FAILED: the refusal does not say who and what is needed in one line: $out"
    failed=1
  fi
fi
tom_uri="${study_uri/pairlab_admin@/tom_$$@}"
if ! out=$("$pairlab" work "$tom_uri" 2>&1) || [[ "$out" != *"trained 0 runs, 0 failed"* ]]; then
  echo "FAILED: a trainer's login could not work: $out"
  failed=1
fi
((failed == 0)) && echo "an annotator's worker is refused in one line; a trainer's works"
exit $failed
