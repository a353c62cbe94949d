-- Schema version 8: the damper kind 'target', a curve specified rather than
-- measured (the ideal damper that `dampsel rank --spec FILE.json` writes, to
-- be imported, tried on the test vehicle and exported for a supplier). SQLite
-- cannot alter a CHECK constraint, so the table is rebuilt; migrations run
-- with foreign keys off and are checked with foreign_key_check before they
-- commit (catalogue::Database::Migrate).

CREATE TABLE damper_v8 (
  id                INTEGER PRIMARY KEY,
  make              TEXT NOT NULL,
  model             TEXT NOT NULL,
  valving           TEXT NOT NULL DEFAULT '',
  adjustable        INTEGER NOT NULL CHECK (adjustable IN (0, 1)),
  stroke_m          REAL CHECK (stroke_m IS NULL OR stroke_m > 0),
  kind              TEXT NOT NULL CHECK (kind IN ('digitized_chart', 'dyno_measurement', 'vehicle_model_table',
                                                  'manufacturer_qc', 'user', 'target')),
  source_repository TEXT,
  source_commit     TEXT,
  source_path       TEXT,
  licence           TEXT,
  notes             TEXT,
  UNIQUE (make, model, valving)
);
INSERT INTO damper_v8 SELECT id, make, model, valving, adjustable, stroke_m, kind, source_repository, source_commit,
                             source_path, licence, notes FROM damper;
DROP TABLE damper;
ALTER TABLE damper_v8 RENAME TO damper;
CREATE INDEX damper_by_make ON damper(make);
