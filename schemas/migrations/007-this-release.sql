-- studyrun results database, schema step 7 (PRAGMA user_version 6 -> 7).

-- (modal analysis and unbalance response) Issue 21's analyses on the rotor
-- models: the `modes` view gains `log_decrement` and `whirl` may be `mixed`
-- (read from each mode's orbit: stations that disagree, on anisotropic
-- supports), so whirl_mode_rows is rebuilt with the wider CHECK (SQLite cannot
-- alter one) and its rows carried over, their log decrement computed from
-- their damping ratio, delta = 2 pi zeta / sqrt(1 - zeta^2). The views that
-- read whirl_mode_rows (all_modes, modes) are dropped first and recreated.
-- New: the mode shapes (opt-in, analyses.modal.shapes), the critical speeds,
-- the unbalance response and the bearing loads it causes.
DROP VIEW IF EXISTS modes;
DROP VIEW IF EXISTS all_modes;
-- (No ALTER TABLE RENAME: SQLite re-checks every view on a rename.)
CREATE TABLE whirl_mode_rows_step6 AS SELECT * FROM whirl_mode_rows;
DROP TABLE whirl_mode_rows;
CREATE TABLE whirl_mode_rows (
  case_id       INTEGER NOT NULL REFERENCES study_cases(case_id),
  speed_rpm     REAL NOT NULL,
  whirl         TEXT NOT NULL CHECK (whirl IN ('forward', 'backward', 'mixed')),
  k             INTEGER NOT NULL,      -- 1 = the lowest of that whirl at that speed
  frequency_hz  REAL NOT NULL,         -- damped natural frequency |Im s| / 2 pi
  damping_ratio REAL NOT NULL,         -- -Re s / |s|
  log_decrement REAL,                  -- 2 pi zeta / sqrt(1 - zeta^2) = -2 pi Re s / |Im s|
  PRIMARY KEY (case_id, speed_rpm, whirl, k)
) WITHOUT ROWID;
INSERT INTO whirl_mode_rows (case_id, speed_rpm, whirl, k, frequency_hz, damping_ratio, log_decrement)
  SELECT case_id, speed_rpm, whirl, k, frequency_hz, damping_ratio,
         6.283185307179586 * damping_ratio / sqrt(1 - damping_ratio * damping_ratio)
  FROM whirl_mode_rows_step6;
DROP TABLE whirl_mode_rows_step6;
CREATE VIEW all_modes AS
  SELECT case_id, speed_rpm, k, frequency_hz, damping_ratio, whirl, log_decrement FROM whirl_mode_rows;
CREATE VIEW modes AS SELECT v.* FROM all_modes v WHERE EXISTS (SELECT 1 FROM current_cases k WHERE k.case_id = v.case_id);
-- The mode shapes at every station (a mesh node; 21 points of a uniform beam;
-- the one point of a Jeffcott rotor), normalised: a mode's largest amplitude
-- over its stations and directions is 1 and its phase there 0.
CREATE TABLE IF NOT EXISTS mode_shape_rows (
  case_id     INTEGER NOT NULL REFERENCES study_cases(case_id),
  speed_rpm   REAL NOT NULL,
  whirl       TEXT NOT NULL,
  k           INTEGER NOT NULL,   -- the mode, as in `modes` (speed, whirl, k)
  node        INTEGER NOT NULL,   -- station from z = 0, 0-based
  z           REAL NOT NULL,      -- m
  x_amplitude REAL NOT NULL, x_phase_deg REAL NOT NULL,
  y_amplitude REAL NOT NULL, y_phase_deg REAL NOT NULL,
  PRIMARY KEY (case_id, speed_rpm, whirl, k, node)
) WITHOUT ROWID;
CREATE VIEW IF NOT EXISTS all_mode_shapes AS
  SELECT case_id, speed_rpm, k, node, z, x_amplitude, x_phase_deg, y_amplitude, y_phase_deg, whirl FROM mode_shape_rows;
CREATE VIEW IF NOT EXISTS mode_shapes AS
  SELECT v.* FROM all_mode_shapes v WHERE EXISTS (SELECT 1 FROM current_cases k WHERE k.case_id = v.case_id);
-- Where a forward mode's damped frequency crosses the 1x line (refined
-- between the analysed speeds), with that mode's damping ratio there.
CREATE TABLE IF NOT EXISTS critical_speed_rows (
  case_id       INTEGER NOT NULL REFERENCES study_cases(case_id),
  k             INTEGER NOT NULL,   -- the forward mode's rank
  whirl         TEXT NOT NULL,
  speed_rpm     REAL NOT NULL,
  damping_ratio REAL NOT NULL,
  PRIMARY KEY (case_id, whirl, k, speed_rpm)
) WITHOUT ROWID;
CREATE VIEW IF NOT EXISTS all_critical_speeds AS
  SELECT case_id, k, whirl, speed_rpm, damping_ratio FROM critical_speed_rows;
CREATE VIEW IF NOT EXISTS critical_speeds AS
  SELECT v.* FROM all_critical_speeds v WHERE EXISTS (SELECT 1 FROM current_cases k WHERE k.case_id = v.case_id);
-- analyses.unbalance: the steady response at each probe (0-peak along the
-- probe, its phase, and the orbit's semi-axes there) and the rotating load on
-- each bearing.
CREATE TABLE IF NOT EXISTS unbalance_rows (
  case_id     INTEGER NOT NULL REFERENCES study_cases(case_id),
  speed_rpm   REAL NOT NULL,
  probe       INTEGER NOT NULL,   -- 1 = the first of analyses.unbalance.probes
  amplitude_m REAL NOT NULL,
  phase_deg   REAL NOT NULL,
  major_m     REAL NOT NULL,
  minor_m     REAL NOT NULL,
  PRIMARY KEY (case_id, speed_rpm, probe)
) WITHOUT ROWID;
CREATE VIEW IF NOT EXISTS all_unbalance_response AS
  SELECT case_id, speed_rpm, probe, amplitude_m, phase_deg, major_m, minor_m FROM unbalance_rows;
CREATE VIEW IF NOT EXISTS unbalance_response AS
  SELECT v.* FROM all_unbalance_response v WHERE EXISTS (SELECT 1 FROM current_cases k WHERE k.case_id = v.case_id);
CREATE TABLE IF NOT EXISTS bearing_load_rows (
  case_id       INTEGER NOT NULL REFERENCES study_cases(case_id),
  speed_rpm     REAL NOT NULL,
  bearing       INTEGER NOT NULL,   -- 1 = the first of model.rotor.bearings (a Jeffcott rotor: its spring)
  z             REAL NOT NULL,      -- m
  major_n       REAL NOT NULL,      -- semi-axes of the rotating load, 0-peak
  minor_n       REAL NOT NULL,
  x_amplitude_n REAL NOT NULL, x_phase_deg REAL NOT NULL,
  y_amplitude_n REAL NOT NULL, y_phase_deg REAL NOT NULL,
  PRIMARY KEY (case_id, speed_rpm, bearing)
) WITHOUT ROWID;
CREATE VIEW IF NOT EXISTS all_bearing_loads AS
  SELECT case_id, speed_rpm, bearing, z, major_n, minor_n, x_amplitude_n, x_phase_deg, y_amplitude_n, y_phase_deg
  FROM bearing_load_rows;
CREATE VIEW IF NOT EXISTS bearing_loads AS
  SELECT v.* FROM all_bearing_loads v WHERE EXISTS (SELECT 1 FROM current_cases k WHERE k.case_id = v.case_id);
-- analyses.static (gravity: true): the deflection under the rotor's weight
-- (gravity along -y) at every station, and the load on every bearing.
CREATE TABLE IF NOT EXISTS static_deflection_rows (
  case_id      INTEGER NOT NULL REFERENCES study_cases(case_id),
  node         INTEGER NOT NULL,   -- station from z = 0, as in mode_shapes
  z            REAL NOT NULL,      -- m
  deflection_m REAL NOT NULL,      -- y, negative downward
  PRIMARY KEY (case_id, node)
) WITHOUT ROWID;
CREATE VIEW IF NOT EXISTS all_static_deflection AS SELECT case_id, node, z, deflection_m FROM static_deflection_rows;
CREATE VIEW IF NOT EXISTS static_deflection AS
  SELECT v.* FROM all_static_deflection v WHERE EXISTS (SELECT 1 FROM current_cases k WHERE k.case_id = v.case_id);
CREATE TABLE IF NOT EXISTS static_bearing_load_rows (
  case_id INTEGER NOT NULL REFERENCES study_cases(case_id),
  bearing INTEGER NOT NULL,   -- 1 = the first of model.rotor.bearings (a beam: its pins; a Jeffcott: its spring)
  z       REAL NOT NULL,      -- m
  load_n  REAL NOT NULL,      -- the downward load the rotor puts on it
  PRIMARY KEY (case_id, bearing)
) WITHOUT ROWID;
CREATE VIEW IF NOT EXISTS all_static_bearing_loads AS SELECT case_id, bearing, z, load_n FROM static_bearing_load_rows;
CREATE VIEW IF NOT EXISTS static_bearing_loads AS
  SELECT v.* FROM all_static_bearing_loads v WHERE EXISTS (SELECT 1 FROM current_cases k WHERE k.case_id = v.case_id);
