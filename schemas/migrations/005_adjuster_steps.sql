-- Schema version 5: what makes an adjuster position something a person can
-- set. The step is the manufacturer's smallest marked step (1 for clicks);
-- NULL when the catalogue does not know it (dampsel then takes the coarsest
-- step on which every measured value lies, and says so). softer is the
-- direction of the value that gives less force; NULL: read off the data.
-- ordinal keeps the manufacturer's order (Öhlins writes LS-HS).

ALTER TABLE adjuster ADD COLUMN step REAL CHECK (step IS NULL OR step > 0);
ALTER TABLE adjuster ADD COLUMN softer TEXT CHECK (softer IS NULL OR softer IN ('increasing', 'decreasing'));
ALTER TABLE adjuster ADD COLUMN ordinal INTEGER NOT NULL DEFAULT 0;
