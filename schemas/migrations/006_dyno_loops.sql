-- Schema version 6: the processed samples of each dyno run, so that reports
-- can draw its force–displacement and force–velocity loops. They are the
-- half-cycles the binned curve was made from: filtered, the force's sign
-- fixed and the gas force removed, displacement from the mean of those
-- samples; a NaN separates half-cycles that are not contiguous. Each is a
-- BLOB of little-endian doubles of equal length; NULL for runs imported
-- before version 6 (re-import the file to get them).

ALTER TABLE dyno_run ADD COLUMN loop_displacement_m BLOB;
ALTER TABLE dyno_run ADD COLUMN loop_velocity_mps BLOB;
ALTER TABLE dyno_run ADD COLUMN loop_force_N BLOB;
