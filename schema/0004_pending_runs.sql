-- Schema version 4: runs stored before they are trained, a cross-validation's or a sweep's
-- cells for `pairlab work` processes (docs/cluster.md). A worker claims one by storing its
-- training run as running, with itself as the run's writer, and naming it here; a claim whose
-- run is interrupted or cancelled (its worker died or was stopped) can be claimed again.
CREATE TABLE pending_run (
  id INTEGER PRIMARY KEY,
  split_id INTEGER NOT NULL REFERENCES split (id),
  method TEXT NOT NULL CHECK (length(method) > 0),
  hyperparameters TEXT NOT NULL DEFAULT '{}' CHECK (json_valid(hyperparameters)),
  seed INTEGER NOT NULL,
  stored_at TEXT NOT NULL,
  run_id INTEGER UNIQUE REFERENCES training_run (id)
);
