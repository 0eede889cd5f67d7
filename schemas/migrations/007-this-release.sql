-- studyrun results database, schema step 7 (PRAGMA user_version 6 -> 7).

-- (two-plane model: general bearings and seals) A finite-element rotor's
-- seals (the same records as its bearings) get their `study_cases` column; a
-- bearing's eight coefficients live in its record, in the existing
-- rotor_bearings column. The modal analysis of a rotor on anisotropic or
-- cross-coupled supports (the two-plane model) finds modes whose nodes'
-- orbits turn both ways: `whirl` may be 'mixed'. SQLite cannot widen a CHECK
-- in place, so whirl_mode_rows is rebuilt with its rows (the views that read
-- it, all_modes and modes, name it and work again once it exists).
ALTER TABLE study_cases ADD COLUMN rotor_seals TEXT;
CREATE TABLE whirl_mode_rows_step7 AS SELECT * FROM whirl_mode_rows;
DROP TABLE whirl_mode_rows;
CREATE TABLE whirl_mode_rows (
  case_id       INTEGER NOT NULL REFERENCES study_cases(case_id),
  speed_rpm     REAL NOT NULL,
  whirl         TEXT NOT NULL CHECK (whirl IN ('forward', 'backward', 'mixed')),
  k             INTEGER NOT NULL,      -- 1 = the lowest of that whirl at that speed
  frequency_hz  REAL NOT NULL,
  damping_ratio REAL NOT NULL,
  PRIMARY KEY (case_id, speed_rpm, whirl, k)
) WITHOUT ROWID;
INSERT INTO whirl_mode_rows (case_id, speed_rpm, whirl, k, frequency_hz, damping_ratio)
  SELECT case_id, speed_rpm, whirl, k, frequency_hz, damping_ratio FROM whirl_mode_rows_step7;
DROP TABLE whirl_mode_rows_step7;
