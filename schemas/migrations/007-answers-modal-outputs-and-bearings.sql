-- studyrun results database, schema step 7 (PRAGMA user_version 6 -> 7).

-- (answers: issue 23, answers that mean what they say) ------------------------
-- The analytic answer says why (whip_search with its reason, and the sweep end
-- that would find a whip beyond the sweep), gives the friction threshold of any
-- band beside the first band's, and names the rotor mode a whip belongs to; a
-- transient run says what it observed in the analytic model's words
-- (observed_regime: a bouncing whip is backward_whip) and what that model
-- expects at its speed (expected_regime); sensitivity counts the rows it left
-- out; whip_at_speed gives the whip with the gyroscopics at each transient
-- speed. Rows written before this step keep NULL in the new columns; the views
-- then fall back on the rules of the earlier steps. This part recreates
-- all_analytic, all_whip, all_transient, all_whirl_whip_map and their
-- current-plan views (another part extending these views must start from here).
ALTER TABLE case_results ADD COLUMN whip_search TEXT;                  -- found / beyond_sweep / none
ALTER TABLE case_results ADD COLUMN whip_search_reason TEXT;           -- none: below_threshold / no_jump; beyond_sweep: jump_above_sweep
ALTER TABLE case_results ADD COLUMN suggested_max_frequency_hz REAL;   -- beyond_sweep: a sweep end that finds the whip
ALTER TABLE case_results ADD COLUMN any_band_friction_threshold REAL;  -- lowest mu* over every Re S < 0 region of the sweep
ALTER TABLE case_results ADD COLUMN any_band_friction_threshold_hz REAL;
ALTER TABLE case_results ADD COLUMN whip_mode_k INTEGER;               -- the rotor mode the whip belongs to (1 = lowest)
ALTER TABLE case_results ADD COLUMN whip_mode_hz REAL;                 -- its natural frequency
ALTER TABLE case_results ADD COLUMN whip_mode_pinned_hz REAL;          -- its own pinned rotor-stator frequency
ALTER TABLE case_results ADD COLUMN whip_mode_share REAL;              -- its share of the rotor's motion in the pinned mode
ALTER TABLE case_results ADD COLUMN coincidence INTEGER;               -- 1: stator_near_mode and/or contact_near_node
ALTER TABLE case_results ADD COLUMN coincidence_reason TEXT;
ALTER TABLE transient_runs ADD COLUMN observed_regime TEXT;            -- regime, with a bouncing whip as backward_whip
ALTER TABLE transient_runs ADD COLUMN expected_regime TEXT;            -- the analytic model's regime at this speed
ALTER TABLE sensitivity ADD COLUMN dropped_rows INTEGER;               -- base rows left out (output missing somewhere)

DROP VIEW IF EXISTS analytic;
DROP VIEW IF EXISTS all_analytic;
CREATE VIEW all_analytic AS
  SELECT o.case_id, o.max_frequency_hz, o.band_count, o.whip_hz, o.onset_rpm, o.sign_change_hz,
         o.friction_threshold, o.friction_threshold_hz,
         coalesce(o.whip_search,
                  CASE
                    WHEN o.whip_hz IS NOT NULL THEN 'found'
                    WHEN o.sign_change_hz IS NULL
                         OR EXISTS (SELECT 1 FROM whirl_bands b WHERE b.case_id = o.case_id AND b.clipped = 1) THEN 'beyond_sweep'
                    ELSE 'none'
                  END) AS whip_search,
         o.whip_search_reason, o.suggested_max_frequency_hz,
         o.friction_threshold AS first_band_friction_threshold,
         o.any_band_friction_threshold, o.any_band_friction_threshold_hz,
         (o.whip_hz IS NOT NULL) AS whip_found,
         o.whip_mode_k, o.whip_mode_hz, o.whip_mode_pinned_hz, o.whip_mode_share, o.coincidence, o.coincidence_reason
  FROM case_results o WHERE o.band_count IS NOT NULL;
CREATE VIEW analytic AS SELECT v.* FROM all_analytic v WHERE EXISTS (SELECT 1 FROM current_cases k WHERE k.case_id = v.case_id);

DROP VIEW IF EXISTS whip;
DROP VIEW IF EXISTS all_whip;
CREATE VIEW all_whip AS
  SELECT case_id, whip_hz, onset_rpm, sign_change_hz, friction_threshold,
         whip_mode_k, whip_mode_hz, whip_mode_pinned_hz, whip_mode_share, coincidence, coincidence_reason
  FROM case_results WHERE whip_hz IS NOT NULL;
CREATE VIEW whip AS SELECT v.* FROM all_whip v WHERE EXISTS (SELECT 1 FROM current_cases k WHERE k.case_id = v.case_id);

DROP VIEW IF EXISTS transient;
DROP VIEW IF EXISTS all_transient;
CREATE VIEW all_transient AS
  SELECT case_id, speed_rpm, status, error, precession_hz, regime, slip_ratio, contact_fraction,
         mean_eccentricity, peak_normal_force_n, mean_normal_force_n, spectrum_forward_hz,
         spectrum_backward_hz, dominant_hz, end_speed_rpm, steps, rejected_steps, wall_s,
         coalesce(observed_regime, regime) AS observed_regime
  FROM transient_runs;
CREATE VIEW transient AS SELECT v.* FROM all_transient v WHERE EXISTS (SELECT 1 FROM current_cases k WHERE k.case_id = v.case_id);

-- expected_regime: stored per run from this step on; for older runs the
-- step-5 rule in the observed words (no_contact for none, any band).
DROP VIEW IF EXISTS whirl_whip_map;
DROP VIEW IF EXISTS all_whirl_whip_map;
CREATE VIEW all_whirl_whip_map AS
  SELECT c.*,
         t.speed_rpm, t.status AS run_status, t.error AS run_error, t.precession_hz, t.regime,
         t.slip_ratio, t.contact_fraction, t.mean_eccentricity, t.peak_normal_force_n,
         t.mean_normal_force_n, t.spectrum_backward_hz, t.dominant_hz,
         a.whip_hz, a.onset_rpm, b.low_rpm AS whirl_low_rpm, b.high_rpm AS whirl_high_rpm,
         CASE
           WHEN a.band_count IS NULL THEN NULL
           WHEN a.whip_hz IS NOT NULL AND t.speed_rpm > a.onset_rpm THEN 'backward_whip'
           WHEN b.low_rpm IS NOT NULL AND t.speed_rpm >= b.low_rpm AND t.speed_rpm <= b.high_rpm THEN 'backward_whirl'
           ELSE 'none'
         END AS predicted_regime,
         t.spectrum_forward_hz, t.end_speed_rpm, t.steps, t.rejected_steps, t.wall_s,
         coalesce(t.observed_regime, t.regime) AS observed_regime,
         CASE
           WHEN a.band_count IS NULL THEN NULL
           WHEN t.expected_regime IS NOT NULL THEN t.expected_regime
           WHEN a.whip_hz IS NOT NULL AND t.speed_rpm > a.onset_rpm THEN 'backward_whip'
           WHEN EXISTS (SELECT 1 FROM whirl_bands r WHERE r.case_id = t.case_id
                        AND t.speed_rpm >= r.low_rpm AND t.speed_rpm <= r.high_rpm) THEN 'backward_whirl'
           ELSE 'no_contact'
         END AS expected_regime,
         a.whip_mode_k, a.coincidence,
         -- The deepest penetration, from the peak normal force through the
         -- contact law without its damping (linear N / k_L, Hunt-Crossley
         -- (N / k_NL)^(1/m)), in metres and in clearances: a penalty law
         -- stands for a local surface compliance, so a run that sinks more than
         -- a fifth of the clearance into the stator has left the range where
         -- it means anything (contact_law_valid = 0).
         CASE WHEN c.contact_law = 'hunt_crossley' THEN pow(t.peak_normal_force_n / c.contact_stiffness, 1.0 / c.contact_exponent)
              ELSE t.peak_normal_force_n / c.contact_stiffness END AS peak_penetration_m,
         CASE WHEN c.contact_law = 'hunt_crossley' THEN pow(t.peak_normal_force_n / c.contact_stiffness, 1.0 / c.contact_exponent)
              ELSE t.peak_normal_force_n / c.contact_stiffness END / c.contact_clearance AS peak_penetration_ratio,
         (CASE WHEN c.contact_law = 'hunt_crossley' THEN pow(t.peak_normal_force_n / c.contact_stiffness, 1.0 / c.contact_exponent)
               ELSE t.peak_normal_force_n / c.contact_stiffness END <= 0.2 * c.contact_clearance) AS contact_law_valid
  FROM transient_runs t
  JOIN all_cases c ON c.case_id = t.case_id
  LEFT JOIN case_results a ON a.case_id = t.case_id
  LEFT JOIN whirl_bands b ON b.case_id = t.case_id AND b.k = 1;
CREATE VIEW whirl_whip_map AS SELECT v.* FROM all_whirl_whip_map v WHERE EXISTS (SELECT 1 FROM current_cases k WHERE k.case_id = v.case_id);
-- The whip with the gyroscopic moments at the running speed of each transient
-- run (in whip the rotor slips and spins at the running speed, not at the
-- rolling speed Omega C_r / r the whirl bands use), beside the rolling whip
-- and the transient's own whip at that speed.
CREATE TABLE IF NOT EXISTS whip_speed_points (
  case_id   INTEGER NOT NULL REFERENCES study_cases(case_id),
  speed_rpm REAL NOT NULL,
  whip_hz   REAL,                 -- NULL: no whip at that speed
  PRIMARY KEY (case_id, speed_rpm)
) WITHOUT ROWID;
CREATE VIEW IF NOT EXISTS all_whip_at_speed AS
  SELECT p.case_id, p.speed_rpm, p.whip_hz, o.whip_hz AS rolling_whip_hz,
         CASE WHEN coalesce(t.observed_regime, t.regime) = 'backward_whip' THEN -t.precession_hz END AS transient_whip_hz,
         CASE WHEN coalesce(t.observed_regime, t.regime) = 'backward_whip' THEN -t.precession_hz - p.whip_hz END AS difference_hz
  FROM whip_speed_points p
  LEFT JOIN case_results o ON o.case_id = p.case_id
  LEFT JOIN transient_runs t ON t.case_id = p.case_id AND t.speed_rpm = p.speed_rpm;
CREATE VIEW IF NOT EXISTS whip_at_speed AS
  SELECT v.* FROM all_whip_at_speed v WHERE EXISTS (SELECT 1 FROM current_cases k WHERE k.case_id = v.case_id);
-- (end answers) ---------------------------------------------------------------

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

-- (two-plane model: general bearings and seals) A finite-element rotor's
-- seals (the same records as its bearings) get their `study_cases` column; a
-- bearing's eight coefficients live in its record, in the existing
-- rotor_bearings column. The two-plane model's modes whose nodes' orbits turn
-- both ways are `mixed`: the modal part above already widened whirl_mode_rows.
ALTER TABLE study_cases ADD COLUMN rotor_seals TEXT;
