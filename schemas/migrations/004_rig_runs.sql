-- Schema version 4: quarter-car rig records (schemas/rig-records.md) and the
-- impedance references fitted to them.

CREATE TABLE rig_run (
  id             INTEGER PRIMARY KEY,
  name           TEXT NOT NULL UNIQUE,
  source_path    TEXT NOT NULL,
  sha256         TEXT NOT NULL UNIQUE,
  imported_at    TEXT NOT NULL,      -- UTC, ISO 8601
  sample_rate_hz REAL NOT NULL CHECK (sample_rate_hz > 0),
  samples        INTEGER NOT NULL CHECK (samples > 0),
  metadata       TEXT NOT NULL       -- JSON object of the file's "# key=value" lines
);

CREATE TABLE rig_channel (
  run_id  INTEGER NOT NULL REFERENCES rig_run(id) ON DELETE CASCADE,
  name    TEXT NOT NULL,             -- t_s, zr_m, rel_m, force_N, acc_mps2, or an extra column's name
  unit    TEXT NOT NULL,             -- SI unit of the stored values ('' for extra columns)
  data    BLOB NOT NULL,             -- samples as little-endian float64
  PRIMARY KEY (run_id, name)
) WITHOUT ROWID;

CREATE TABLE rig_fit (
  id         INTEGER PRIMARY KEY,
  run_id     INTEGER NOT NULL REFERENCES rig_run(id) ON DELETE CASCADE,
  created_at TEXT NOT NULL,
  model      TEXT NOT NULL CHECK (model IN ('linear', 'asymmetric', 'bilinear')),
  result     TEXT NOT NULL           -- JSON, as `dampsel fit --json` prints it
);
CREATE INDEX rig_fit_by_run ON rig_fit(run_id);
