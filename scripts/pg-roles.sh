#!/usr/bin/env bash
# The roles of one server study, with least privilege (docs/server.md):
#   PREFIX_reader     reads everything
#   PREFIX_recorder   + participants, pairings, the plan, takes and frames, settings
#   PREFIX_annotator  + annotations, cleaning recipes, settings (the kept drafts)
#   PREFIX_trainer    + splits, training runs, models, metrics, generated takes, settings
# They are group roles (NOLOGIN); give a person one with
#   CREATE ROLE ana LOGIN IN ROLE PREFIX_annotator;  then \password ana  (in psql)
# Append-only and the other rules stay enforced by the study's triggers for every role; the
# roles add what each station may write at all (an annotator cannot add or delete takes).
#
#   scripts/pg-roles.sh STUDY_URI [PREFIX]
# STUDY_URI: the study as PairLab opens it, as the owner of its schema (the password from
# ~/.pgpass or PGPASSFILE, as always). PREFIX defaults to pairlab_<schema>. Safe to re-run.
set -euo pipefail

uri=${1:?usage: pg-roles.sh STUDY_URI [PREFIX]}
schema=$(psql "$uri" -XtAq -v ON_ERROR_STOP=1 -c "SELECT current_schema()")
if [[ -z "$schema" ]]; then
  echo "pg-roles: $uri has no schema (create the study first: pairlab init $uri)" >&2
  exit 1
fi
if [[ $(psql "$uri" -XtAq -c "SELECT to_regclass('pairlab_study') IS NOT NULL") != "t" ]]; then
  echo "pg-roles: schema $schema of $uri holds no PairLab study" >&2
  exit 1
fi
prefix=${2:-pairlab_$schema}

psql "$uri" -Xq -v ON_ERROR_STOP=1 -v prefix="$prefix" -v schema="$schema" <<'SQL'
SELECT format('CREATE ROLE %I NOLOGIN', :'prefix' || '_' || r)
FROM unnest(ARRAY['reader', 'recorder', 'annotator', 'trainer']) AS r
WHERE NOT EXISTS (SELECT 1 FROM pg_roles WHERE rolname = :'prefix' || '_' || r) \gexec

-- Nobody else creates objects in the study's schema.
SELECT format('REVOKE CREATE ON SCHEMA %I FROM PUBLIC', :'schema') \gexec

SELECT format('GRANT USAGE ON SCHEMA %I TO %I', :'schema', :'prefix' || '_' || r)
FROM unnest(ARRAY['reader', 'recorder', 'annotator', 'trainer']) AS r \gexec
SELECT format('GRANT SELECT ON ALL TABLES IN SCHEMA %I TO %I', :'schema', :'prefix' || '_' || r)
FROM unnest(ARRAY['reader', 'recorder', 'annotator', 'trainer']) AS r \gexec

SELECT format('GRANT %s ON %I.%I TO %I', privileges, :'schema', t, :'prefix' || '_' || role)
FROM (VALUES
  ('recorder', 'participant', 'INSERT, UPDATE'),
  ('recorder', 'pairing', 'INSERT'),
  ('recorder', 'plan_cell', 'INSERT, UPDATE'),
  ('recorder', 'take', 'INSERT, UPDATE'),
  ('recorder', 'frame', 'INSERT'),
  ('recorder', 'live_partner', 'INSERT'),
  ('recorder', 'setting', 'INSERT, UPDATE, DELETE'),
  ('annotator', 'annotation', 'INSERT'),
  ('annotator', 'cleaning_step', 'INSERT'),
  ('annotator', 'setting', 'INSERT, UPDATE, DELETE'),
  ('trainer', 'split', 'INSERT'),
  ('trainer', 'split_member', 'INSERT'),
  ('trainer', 'training_run', 'INSERT, UPDATE'),
  ('trainer', 'pending_run', 'INSERT, UPDATE'),
  ('trainer', 'model', 'INSERT'),
  ('trainer', 'metric', 'INSERT, UPDATE'),
  ('trainer', 'take', 'INSERT, DELETE'),
  ('trainer', 'frame', 'INSERT'),
  ('trainer', 'setting', 'INSERT, UPDATE, DELETE')
) AS g (role, t, privileges) \gexec
SQL
echo "pg-roles: ${prefix}_reader, ${prefix}_recorder, ${prefix}_annotator, ${prefix}_trainer for schema $schema"
