-- dampsel catalogue, schema version 1: dampers, settings, curve points and
-- the record of every import.
--
-- Sign convention (one for the whole product): rel = z_s - z_us; compression
-- means the suspension is closing (rel decreasing), so a compression point has
-- velocity_mps < 0; a force carries the sign of the velocity.

CREATE TABLE import_record (
  id               INTEGER PRIMARY KEY,
  file_name        TEXT NOT NULL,
  sha256           TEXT NOT NULL UNIQUE,        -- re-importing the same bytes is detected
  imported_at      TEXT NOT NULL,               -- UTC, ISO 8601
  importer_version TEXT NOT NULL,
  format           TEXT NOT NULL,
  options          TEXT NOT NULL                -- units, repair rules enabled, …
);

CREATE TABLE repair_log (
  import_id INTEGER NOT NULL REFERENCES import_record(id) ON DELETE CASCADE,
  seq       INTEGER NOT NULL,
  rule      TEXT NOT NULL,                      -- a repair rule name (catalogue/curve_file.h)
  detail    TEXT NOT NULL,
  PRIMARY KEY (import_id, seq)
);

CREATE TABLE damper (
  id                INTEGER PRIMARY KEY,
  make              TEXT NOT NULL,
  model             TEXT NOT NULL,
  valving           TEXT NOT NULL DEFAULT '',
  adjustable        INTEGER NOT NULL CHECK (adjustable IN (0, 1)),
  stroke_m          REAL CHECK (stroke_m IS NULL OR stroke_m > 0),
  kind              TEXT NOT NULL CHECK (kind IN ('digitized_chart', 'dyno_measurement', 'vehicle_model_table',
                                                  'manufacturer_qc', 'user')),
  source_repository TEXT,
  source_commit     TEXT,
  source_path       TEXT,
  licence           TEXT,
  notes             TEXT,
  UNIQUE (make, model, valving)
);

-- What each adjuster of a damper means (e.g. LS: clicks from fully closed).
CREATE TABLE adjuster (
  damper_id INTEGER NOT NULL REFERENCES damper(id) ON DELETE CASCADE,
  name      TEXT NOT NULL,
  unit      TEXT NOT NULL,
  meaning   TEXT NOT NULL,
  PRIMARY KEY (damper_id, name)
);

CREATE TABLE setting (
  id        INTEGER PRIMARY KEY,
  damper_id INTEGER NOT NULL REFERENCES damper(id) ON DELETE CASCADE,
  label     TEXT NOT NULL,
  import_id INTEGER REFERENCES import_record(id),
  UNIQUE (damper_id, label)
);
CREATE INDEX setting_by_damper ON setting(damper_id);

CREATE TABLE setting_adjuster (
  setting_id INTEGER NOT NULL REFERENCES setting(id) ON DELETE CASCADE,
  name       TEXT NOT NULL,
  value      REAL NOT NULL,
  PRIMARY KEY (setting_id, name)
);

CREATE TABLE curve_point (
  setting_id   INTEGER NOT NULL REFERENCES setting(id) ON DELETE CASCADE,
  branch       TEXT NOT NULL CHECK (branch IN ('compression', 'rebound')),
  velocity_mps REAL NOT NULL,
  force_N      REAL NOT NULL,
  CHECK ((branch = 'compression' AND velocity_mps < 0 AND force_N <= 0) OR
         (branch = 'rebound' AND velocity_mps > 0 AND force_N >= 0)),
  PRIMARY KEY (setting_id, branch, velocity_mps)
) WITHOUT ROWID;
