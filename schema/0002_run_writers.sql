-- Schema version 2: a training run knows its writer, like a take being recorded, so a run whose
-- `pairlab train` (or studio) process died shows as 'interrupted' in every reader instead of
-- 'running' forever (dataset/recording_owner.h has the liveness rule).
--
-- SQLite cannot change a CHECK constraint in place: the table is rebuilt (the documented
-- create-copy-drop-rename procedure; foreign keys are off on the upgrading connection, and
-- model.run_id and metric.run_id refer to the table by name, so they follow the rename).
CREATE TABLE training_run_v2 (
  id INTEGER PRIMARY KEY,
  split_id INTEGER NOT NULL REFERENCES split (id),
  method TEXT NOT NULL CHECK (length(method) > 0),  -- proposed lstm-abs lstm-rel no-residual vogt
  hyperparameters TEXT NOT NULL DEFAULT '{}' CHECK (json_valid(hyperparameters)),
  seed INTEGER NOT NULL,
  -- interrupted: the writing process died while the run was running.
  status TEXT NOT NULL
    CHECK (status IN ('running', 'complete', 'cancelled', 'failed', 'interrupted')),
  started_at TEXT NOT NULL,
  finished_at TEXT NOT NULL DEFAULT '',
  seconds REAL NOT NULL DEFAULT 0 CHECK (seconds >= 0),
  log TEXT NOT NULL DEFAULT '',
  code_version TEXT NOT NULL DEFAULT '',
  writer_host TEXT NOT NULL DEFAULT '',
  writer_pid INTEGER NOT NULL DEFAULT 0,
  writer_start INTEGER NOT NULL DEFAULT 0,
  writer_token TEXT NOT NULL DEFAULT ''
);
INSERT INTO training_run_v2 (id, split_id, method, hyperparameters, seed, status, started_at,
                             finished_at, seconds, log, code_version)
  SELECT id, split_id, method, hyperparameters, seed, status, started_at, finished_at, seconds,
         log, code_version FROM training_run;
DROP TABLE training_run;
ALTER TABLE training_run_v2 RENAME TO training_run;
