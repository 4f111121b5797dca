-- PairLab study file, schema version 1: every table of the architecture.
--
-- This file is applied by dataset/ (schema_migrate.cpp) inside one IMMEDIATE transaction, after
-- which PRAGMA user_version is set to 1. PRAGMA application_id (0x504C4142, "PLAB") is set
-- when the file is created, so foreign SQLite files are recognised and refused. The comments
-- here are the reference documentation of the tables (docs/schema.md gives the overview).
--
-- Conventions: every id is an INTEGER PRIMARY KEY (the row id); codes are short lower-case or
-- upper-case text checked by CHECK constraints so a bad value can never be stored, even by a
-- tool that bypasses the C++ API; times are ISO 8601 UTC text ("2026-12-13T03:40:00.123Z");
-- lengths are metres, durations seconds. Empty text ('') means "not recorded" for free-text
-- fields; NULL means "no value" for numbers and codes.

-- The study itself: exactly one row (id 1).
CREATE TABLE study (
  id INTEGER PRIMARY KEY CHECK (id = 1),
  name TEXT NOT NULL,
  sensor_height_m REAL NOT NULL CHECK (sensor_height_m > 0),    -- the paper: 1.0
  sensor_distance_m REAL NOT NULL CHECK (sensor_distance_m > 0),  -- the paper: 3.0
  created_at TEXT NOT NULL
);

-- People taking part, known only by a pseudonymous code (no names are stored).
CREATE TABLE participant (
  id INTEGER PRIMARY KEY,
  code TEXT NOT NULL UNIQUE CHECK (length(code) BETWEEN 1 AND 32),  -- e.g. 'P07'
  height_m REAL NOT NULL CHECK (height_m > 0.5 AND height_m < 2.6),  -- body height
  handedness TEXT NOT NULL CHECK (handedness IN ('R', 'L', 'M')),  -- right, left, mixed
  consent_date TEXT NOT NULL DEFAULT '',  -- yyyy-mm-dd or '' when not recorded
  note TEXT NOT NULL DEFAULT ''
);

-- Who performs with whom. A is the plan's first person (the input motion x by default),
-- B the partner (the target y). (A, B) and (B, A) are different pairings.
CREATE TABLE pairing (
  id INTEGER PRIMARY KEY,
  participant_a INTEGER NOT NULL REFERENCES participant (id),
  participant_b INTEGER NOT NULL REFERENCES participant (id),
  UNIQUE (participant_a, participant_b),
  CHECK (participant_a <> participant_b)
);

-- The condition grid: hand combination x height of the meeting point. Fixed: the 15 rows
-- below exist in every study, with these ids (hands in RR RL LR LL BB order, heights in
-- high middle low order: id = 3 * hand_index + height_index + 1).
CREATE TABLE condition (
  id INTEGER PRIMARY KEY,
  hands TEXT NOT NULL CHECK (hands IN ('RR', 'RL', 'LR', 'LL', 'BB')),  -- first letter: A's hand
  height TEXT NOT NULL CHECK (height IN ('high', 'middle', 'low')),
  UNIQUE (hands, height)
);
INSERT INTO condition (id, hands, height) VALUES
  (1, 'RR', 'high'), (2, 'RR', 'middle'), (3, 'RR', 'low'),
  (4, 'RL', 'high'), (5, 'RL', 'middle'), (6, 'RL', 'low'),
  (7, 'LR', 'high'), (8, 'LR', 'middle'), (9, 'LR', 'low'),
  (10, 'LL', 'high'), (11, 'LL', 'middle'), (12, 'LL', 'low'),
  (13, 'BB', 'high'), (14, 'BB', 'middle'), (15, 'BB', 'low');
CREATE TRIGGER condition_is_fixed_update BEFORE UPDATE ON condition
BEGIN SELECT RAISE(ABORT, 'the condition grid is fixed'); END;
CREATE TRIGGER condition_is_fixed_delete BEFORE DELETE ON condition
BEGIN SELECT RAISE(ABORT, 'the condition grid is fixed'); END;
CREATE TRIGGER condition_is_fixed_insert BEFORE INSERT ON condition
BEGIN SELECT RAISE(ABORT, 'the condition grid is fixed'); END;

-- The plan: one row per take to record (pairing x condition x repetition). `position` is the
-- recording order; status follows the cell's takes.
CREATE TABLE plan_cell (
  id INTEGER PRIMARY KEY,
  pairing_id INTEGER NOT NULL REFERENCES pairing (id),
  condition_id INTEGER NOT NULL REFERENCES condition (id),
  repetition INTEGER NOT NULL CHECK (repetition >= 1),  -- 1-based
  position INTEGER NOT NULL CHECK (position >= 0),
  status TEXT NOT NULL DEFAULT 'pending'
    CHECK (status IN ('pending', 'recorded', 'accepted', 'rejected')),
  UNIQUE (pairing_id, condition_id, repetition)
);
CREATE INDEX plan_cell_by_position ON plan_cell (position);

-- Trained models: the weights and normalisation as one blob with its own versioned header
-- (written by trainer/). Declared before `take` because generated takes refer to models.
CREATE TABLE training_run (
  id INTEGER PRIMARY KEY,
  split_id INTEGER NOT NULL REFERENCES split (id),
  method TEXT NOT NULL CHECK (length(method) > 0),  -- proposed lstm-abs lstm-rel no-residual vogt
  hyperparameters TEXT NOT NULL DEFAULT '{}' CHECK (json_valid(hyperparameters)),
  seed INTEGER NOT NULL,
  status TEXT NOT NULL CHECK (status IN ('running', 'complete', 'cancelled', 'failed')),
  started_at TEXT NOT NULL,
  finished_at TEXT NOT NULL DEFAULT '',
  seconds REAL NOT NULL DEFAULT 0 CHECK (seconds >= 0),
  log TEXT NOT NULL DEFAULT '',
  code_version TEXT NOT NULL DEFAULT ''
);

CREATE TABLE model (
  id INTEGER PRIMARY KEY,
  run_id INTEGER NOT NULL REFERENCES training_run (id),
  name TEXT NOT NULL,
  blob BLOB NOT NULL,
  created_at TEXT NOT NULL
);
CREATE INDEX model_by_run ON model (run_id);

-- One recording (or import, or generated motion) of both persons.
--   source: live (a Kinect), oni (replayed .oni file), virtual (the virtual Kinect driver),
--           import (PairLab CSV), generated (a model's output; generated_from_take and
--           generated_by_model say from what).
--   status: recording while frames arrive, complete when closed, interrupted when the
--           recording process died (see writer_* below).
--   writer_*: who records a take in status 'recording': host name, process id, the process's
--           start time (clock ticks since boot, from /proc, so a reused pid is not mistaken
--           for the writer) and a random token of the writing connection. A take is stale
--           when that connection is gone (dataset/recording_owner.cpp).
--   frame_count: number of frames stored, kept by the store (frames are 0..frame_count-1).
CREATE TABLE take (
  id INTEGER PRIMARY KEY,
  key TEXT NOT NULL UNIQUE CHECK (length(key) > 0),
  plan_cell_id INTEGER REFERENCES plan_cell (id),
  participant_a INTEGER NOT NULL REFERENCES participant (id),
  participant_b INTEGER NOT NULL REFERENCES participant (id),
  hands TEXT CHECK (hands IN ('RR', 'RL', 'LR', 'LL', 'BB')),  -- NULL: unknown
  height TEXT CHECK (height IN ('high', 'middle', 'low')),     -- NULL: unknown
  fps REAL NOT NULL CHECK (fps > 0),
  layout TEXT NOT NULL CHECK (layout IN ('kinect_v2', 'nite2')),
  source TEXT NOT NULL CHECK (source IN ('live', 'oni', 'virtual', 'import', 'generated')),
  source_detail TEXT NOT NULL DEFAULT '',
  status TEXT NOT NULL CHECK (status IN ('recording', 'complete', 'interrupted')),
  started_at TEXT NOT NULL,
  oni_path TEXT NOT NULL DEFAULT '',
  generated_from_take INTEGER REFERENCES take (id),
  generated_by_model INTEGER REFERENCES model (id),
  writer_host TEXT NOT NULL DEFAULT '',
  writer_pid INTEGER NOT NULL DEFAULT 0,
  writer_start INTEGER NOT NULL DEFAULT 0,
  writer_token TEXT NOT NULL DEFAULT '',
  frame_count INTEGER NOT NULL DEFAULT 0 CHECK (frame_count >= 0),
  CHECK (participant_a <> participant_b),
  CHECK (source = 'generated' OR (generated_from_take IS NULL AND generated_by_model IS NULL))
);
CREATE INDEX take_by_cell ON take (plan_cell_id);
CREATE INDEX take_by_status ON take (status);
-- Recorded data is never deleted; generated takes are results and may be.
CREATE TRIGGER take_delete_only_generated BEFORE DELETE ON take WHEN OLD.source <> 'generated'
BEGIN SELECT RAISE(ABORT, 'only generated takes may be deleted'); END;

-- One frame of a take: both persons packed in `blob` (format: dataset/frame_blob.h and
-- docs/schema.md; version byte first). idx is 0-based and contiguous per take.
--   time_s: seconds since the take's first frame, device clock.
--   host_time_us: host monotonic clock at arrival, microseconds; 0 when unknown (imports).
CREATE TABLE frame (
  take_id INTEGER NOT NULL REFERENCES take (id) ON DELETE CASCADE,
  idx INTEGER NOT NULL CHECK (idx >= 0),
  time_s REAL NOT NULL,
  host_time_us INTEGER NOT NULL DEFAULT 0,
  blob BLOB NOT NULL,
  PRIMARY KEY (take_id, idx)
) WITHOUT ROWID;
-- Original frames never change: cleaning is a recipe replayed on read (cleaning_step).
CREATE TRIGGER frame_is_immutable BEFORE UPDATE ON frame
BEGIN SELECT RAISE(ABORT, 'recorded frames never change'); END;
CREATE TRIGGER frame_delete_only_generated BEFORE DELETE ON frame
WHEN EXISTS (SELECT 1 FROM take WHERE id = OLD.take_id AND source <> 'generated')
BEGIN SELECT RAISE(ABORT, 'recorded frames are never deleted'); END;

-- Annotations: append-only. Every change is a new row with the next version for its
-- (take, annotator); nothing is updated or deleted (triggers below), so the history of every
-- decision is kept. The current annotation of an annotator is its highest version.
--   annotator 'simulator' is the simulator's ground truth; 'suggested' is computed by annotate/.
--   contact_frame, trim_start, trim_end: 0-based frame indices; trim_end inclusive.
--   hand_a, hand_b: L R B.  flags: QualityFlag bits (dataset/types.h).
--   accepted: NULL undecided, 1 accepted, 0 rejected.
--   adjudicated: 1 marks the version training uses when annotators disagree.
CREATE TABLE annotation (
  id INTEGER PRIMARY KEY,
  take_id INTEGER NOT NULL REFERENCES take (id) ON DELETE CASCADE,
  annotator TEXT NOT NULL CHECK (length(annotator) BETWEEN 1 AND 64),
  version INTEGER NOT NULL CHECK (version >= 1),
  contact_frame INTEGER CHECK (contact_frame >= 0),
  hand_a TEXT CHECK (hand_a IN ('L', 'R', 'B')),
  hand_b TEXT CHECK (hand_b IN ('L', 'R', 'B')),
  trim_start INTEGER CHECK (trim_start >= 0),
  trim_end INTEGER CHECK (trim_end >= 0),
  flags INTEGER NOT NULL DEFAULT 0 CHECK (flags >= 0),
  accepted INTEGER CHECK (accepted IN (0, 1)),
  adjudicated INTEGER NOT NULL DEFAULT 0 CHECK (adjudicated IN (0, 1)),
  confidence REAL NOT NULL DEFAULT 1 CHECK (confidence >= 0 AND confidence <= 1),
  note TEXT NOT NULL DEFAULT '',
  created_at TEXT NOT NULL,
  UNIQUE (take_id, annotator, version),
  CHECK (trim_start IS NULL OR trim_end IS NULL OR trim_start <= trim_end)
);
CREATE TRIGGER annotation_append_only_update BEFORE UPDATE ON annotation
BEGIN SELECT RAISE(ABORT, 'annotations are append-only'); END;
-- Deleting is refused unless the take is a generated one being deleted with its annotations.
CREATE TRIGGER annotation_append_only_delete BEFORE DELETE ON annotation
WHEN EXISTS (SELECT 1 FROM take WHERE id = OLD.take_id AND source <> 'generated')
BEGIN SELECT RAISE(ABORT, 'annotations are append-only'); END;

-- A take's cleaning recipe: append-only like annotations. The cleaned take is the original
-- frames with the steps in force replayed in `position` order; for each position the latest
-- row counts, and a row with active = 0 undoes the step at that position.
--   operation: swap-persons trim fill-gaps smooth mirror (annotate/ owns them).
CREATE TABLE cleaning_step (
  id INTEGER PRIMARY KEY,
  take_id INTEGER NOT NULL REFERENCES take (id) ON DELETE CASCADE,
  position INTEGER NOT NULL CHECK (position >= 1),
  operation TEXT NOT NULL CHECK (length(operation) > 0),
  parameters TEXT NOT NULL DEFAULT '{}' CHECK (json_valid(parameters)),
  annotator TEXT NOT NULL,
  active INTEGER NOT NULL CHECK (active IN (0, 1)),
  created_at TEXT NOT NULL
);
CREATE INDEX cleaning_step_by_take ON cleaning_step (take_id, position);
CREATE TRIGGER cleaning_step_append_only_update BEFORE UPDATE ON cleaning_step
BEGIN SELECT RAISE(ABORT, 'cleaning recipes are append-only'); END;
CREATE TRIGGER cleaning_step_append_only_delete BEFORE DELETE ON cleaning_step
WHEN EXISTS (SELECT 1 FROM take WHERE id = OLD.take_id AND source <> 'generated')
BEGIN SELECT RAISE(ABORT, 'cleaning recipes are append-only'); END;

-- A train/test split of the takes, made for a seed (dataset/split.h says how).
--   kind: stratified (by condition) or participant-disjoint.
CREATE TABLE split (
  id INTEGER PRIMARY KEY,
  name TEXT NOT NULL UNIQUE CHECK (length(name) > 0),
  kind TEXT NOT NULL CHECK (kind IN ('stratified', 'participant-disjoint')),
  seed INTEGER NOT NULL,
  test_fraction REAL NOT NULL CHECK (test_fraction > 0 AND test_fraction < 1),
  created_at TEXT NOT NULL
);

-- The takes of a split, each in exactly one role.
CREATE TABLE split_member (
  split_id INTEGER NOT NULL REFERENCES split (id) ON DELETE CASCADE,
  take_id INTEGER NOT NULL REFERENCES take (id),
  role TEXT NOT NULL CHECK (role IN ('train', 'test')),
  PRIMARY KEY (split_id, take_id)
) WITHOUT ROWID;
-- A split is a result that others (training runs) refer to: it never changes.
CREATE TRIGGER split_member_is_immutable BEFORE UPDATE ON split_member
BEGIN SELECT RAISE(ABORT, 'splits never change'); END;

-- Metrics of a run: one value per (run, take or aggregate, name, variant).
--   take_id NULL: the run's aggregate over its test split.
--   name: rmse_cm bone_std_cm contact_frame_error hand_error_cm jerk ...
--   variant: e.g. 'y0=true'; '' if none.
CREATE TABLE metric (
  id INTEGER PRIMARY KEY,
  run_id INTEGER NOT NULL REFERENCES training_run (id) ON DELETE CASCADE,
  take_id INTEGER REFERENCES take (id) ON DELETE CASCADE,
  name TEXT NOT NULL CHECK (length(name) > 0),
  variant TEXT NOT NULL DEFAULT '',
  value REAL NOT NULL
);
CREATE UNIQUE INDEX metric_unique ON metric (run_id, ifnull(take_id, 0), name, variant);

-- Free key/value settings kept with the study (session progress, seeds, tool defaults).
CREATE TABLE setting (
  key TEXT PRIMARY KEY CHECK (length(key) > 0),
  value TEXT NOT NULL
) WITHOUT ROWID;
