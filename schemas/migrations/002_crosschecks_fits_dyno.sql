-- Schema version 2: cross-checks between independent digitizations,
-- parametric fits, dyno runs, and an index for filtering by make.

CREATE TABLE cross_check (
  id           INTEGER PRIMARY KEY,
  setting_id   INTEGER NOT NULL REFERENCES setting(id) ON DELETE CASCADE,
  import_id    INTEGER NOT NULL REFERENCES import_record(id) ON DELETE CASCADE,
  source       TEXT NOT NULL,                 -- the other digitization (file and setting)
  branch       TEXT NOT NULL CHECK (branch IN ('compression', 'rebound')),
  points       INTEGER NOT NULL,              -- points of the other source inside the common range
  max_diff_N   REAL NOT NULL,
  max_diff_pct REAL NOT NULL,                 -- max |diff|/force over points with force >= 10 % of the branch max
  rms_diff_N   REAL NOT NULL
);

CREATE TABLE curve_fit (
  setting_id     INTEGER NOT NULL REFERENCES setting(id) ON DELETE CASCADE,
  branch         TEXT NOT NULL CHECK (branch IN ('compression', 'rebound')),
  model          TEXT NOT NULL CHECK (model IN ('bilinear', 'digressive')),
  parameters     TEXT NOT NULL,               -- JSON object, SI units in the keys
  rms_residual_N REAL NOT NULL,
  termination    TEXT NOT NULL,
  PRIMARY KEY (setting_id, branch, model)
);

CREATE TABLE dyno_run (
  id                INTEGER PRIMARY KEY,
  setting_id        INTEGER NOT NULL REFERENCES setting(id) ON DELETE CASCADE,
  import_id         INTEGER NOT NULL REFERENCES import_record(id) ON DELETE CASCADE,
  sample_rate_hz    REAL NOT NULL,
  duration_s        REAL NOT NULL,
  cycles            INTEGER NOT NULL,
  peak_speed_mps    REAL NOT NULL,
  gas_pressure_psi  REAL,
  temperature_min_C REAL,
  temperature_max_C REAL,
  metadata          TEXT NOT NULL             -- JSON: file-name fields, filter, …
);

CREATE INDEX damper_by_make ON damper(make);
