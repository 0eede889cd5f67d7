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
