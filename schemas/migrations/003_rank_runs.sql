-- Schema version 3: every rank run with its inputs and results, so that a
-- later command can show it again (dampsel runs).

CREATE TABLE rank_run (
  id              INTEGER PRIMARY KEY,
  created_at      TEXT NOT NULL,   -- UTC, ISO 8601
  dampsel_version TEXT NOT NULL,
  inputs          TEXT NOT NULL,   -- JSON: vehicle, scenarios, weights, limits, options
  results         TEXT NOT NULL    -- JSON: the candidates, as `dampsel rank --json` prints them
);
