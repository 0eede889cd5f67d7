-- studyrun results database, schema step 2 (PRAGMA user_version 1 -> 2).
-- One row per (study, hash), and runs record an interruption. Two runs
-- registering one study at once could insert a case twice before; keep the
-- first copy of each (with its results), drop the others, and let the index
-- refuse any new duplicate.
CREATE TEMP TABLE duplicate_cases AS
  SELECT case_id FROM study_cases
  WHERE case_id NOT IN (SELECT min(case_id) FROM study_cases GROUP BY study, hash);
DELETE FROM whirl_bands WHERE case_id IN duplicate_cases;
DELETE FROM friction_curve_points WHERE case_id IN duplicate_cases;
DELETE FROM synchronous_points WHERE case_id IN duplicate_cases;
DELETE FROM transient_runs WHERE case_id IN duplicate_cases;
DELETE FROM series_points WHERE case_id IN duplicate_cases;
DELETE FROM track_points WHERE case_id IN duplicate_cases;
DELETE FROM case_results WHERE case_id IN duplicate_cases;
DELETE FROM study_cases WHERE case_id IN duplicate_cases;
DROP TABLE duplicate_cases;
CREATE UNIQUE INDEX IF NOT EXISTS study_cases_by_hash ON study_cases (study, hash);
ALTER TABLE runs ADD COLUMN interrupted INTEGER;  -- 1: stopped by a signal before its plan was done
