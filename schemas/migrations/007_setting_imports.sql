-- Schema version 7: every import that wrote to a setting, not only the one
-- that created it. A file that completes a setting's other branch, or is
-- recorded as an independent digitization of it, is linked here too, so that
-- `dampsel db delete` frees its import record (and its SHA-256) with the
-- setting. Databases from before version 7 know only the creating import:
-- the migration links those; a branch-completing file imported before
-- version 7 keeps its import record when the setting is deleted.

CREATE TABLE setting_import (
  setting_id INTEGER NOT NULL REFERENCES setting(id) ON DELETE CASCADE,
  import_id  INTEGER NOT NULL REFERENCES import_record(id) ON DELETE CASCADE,
  PRIMARY KEY (setting_id, import_id)
);
INSERT INTO setting_import(setting_id, import_id) SELECT id, import_id FROM setting WHERE import_id IS NOT NULL;
