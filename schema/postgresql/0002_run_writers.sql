-- Schema version 2, the twin of ../0002_run_writers.sql: a training run knows its writer, and
-- 'interrupted' is a status. PostgreSQL changes the table in place (SQLite rebuilds it).
ALTER TABLE training_run DROP CONSTRAINT training_run_status;
ALTER TABLE training_run ADD CONSTRAINT training_run_status
  CHECK (status IN ('running', 'complete', 'cancelled', 'failed', 'interrupted'));
ALTER TABLE training_run
  ADD COLUMN writer_host text COLLATE "C" NOT NULL DEFAULT '',
  ADD COLUMN writer_pid bigint NOT NULL DEFAULT 0,
  ADD COLUMN writer_start bigint NOT NULL DEFAULT 0,
  ADD COLUMN writer_token text COLLATE "C" NOT NULL DEFAULT '';
