-- studyrun results database, schema step 5 (PRAGMA user_version 4 -> 5).
-- Finite-element rotors and the modal analysis. The model parameters added
-- after the first release get their `study_cases` columns; the modes each case
-- used (`rotor_modes`) and the whirl modes of the modal analysis (`modes`) get
-- their tables; `record_axes` lists the swept fields of lists of records
-- (model.rotor.disks[0].mass), which the `cases` view shows as columns of their
-- own (rotor_disks_0_mass). Views then show the current plan (the all_* views
-- keep the history).
ALTER TABLE study_cases ADD COLUMN rotor_beam TEXT;
ALTER TABLE study_cases ADD COLUMN rotor_material_density REAL;
ALTER TABLE study_cases ADD COLUMN rotor_material_youngs_modulus REAL;
ALTER TABLE study_cases ADD COLUMN rotor_material_shear_modulus REAL;
ALTER TABLE study_cases ADD COLUMN rotor_material_poisson_ratio REAL;
ALTER TABLE study_cases ADD COLUMN rotor_sections TEXT;
ALTER TABLE study_cases ADD COLUMN rotor_disks TEXT;
ALTER TABLE study_cases ADD COLUMN rotor_bearings TEXT;
ALTER TABLE study_cases ADD COLUMN rotor_gyroscopic INTEGER;
CREATE TABLE IF NOT EXISTS record_axes (
  column_name TEXT PRIMARY KEY,   -- its column in `cases`, e.g. rotor_disks_0_mass
  path        TEXT NOT NULL,      -- the sweep axis, e.g. model.rotor.disks[0].mass
  list_column TEXT NOT NULL,      -- the JSON list it reads, e.g. rotor_disks
  json_path   TEXT NOT NULL       -- e.g. $[0].mass
) WITHOUT ROWID;
-- Swept analysis settings (analyses.transient.initial.*): each case's value,
-- shown as a column of `cases` (transient_initial_eccentricity).
CREATE TABLE IF NOT EXISTS setting_axes (
  column_name TEXT PRIMARY KEY,   -- e.g. transient_initial_eccentricity
  path        TEXT NOT NULL       -- e.g. analyses.transient.initial.eccentricity
) WITHOUT ROWID;
CREATE TABLE IF NOT EXISTS case_settings (
  case_id     INTEGER NOT NULL REFERENCES study_cases(case_id),
  column_name TEXT NOT NULL,
  value       REAL NOT NULL,
  PRIMARY KEY (case_id, column_name)
) WITHOUT ROWID;
-- The modes the analytic and transient analyses of a case used, one row per
-- case (a JSON list of [frequency_hz, damping_ratio, shape_at_contact] per
-- mode, lowest first): the `rotor_modes` view unfolds it. One row, not one
-- per mode, keeps the cost per case of a large analytic study low.
CREATE TABLE IF NOT EXISTS rotor_mode_sets (
  case_id INTEGER PRIMARY KEY REFERENCES study_cases(case_id),
  modes   TEXT NOT NULL
);
-- The modal analysis (analyses.modal): whirl modes of the full model per speed.
CREATE TABLE IF NOT EXISTS whirl_mode_rows (
  case_id       INTEGER NOT NULL REFERENCES study_cases(case_id),
  speed_rpm     REAL NOT NULL,
  whirl         TEXT NOT NULL CHECK (whirl IN ('forward', 'backward')),
  k             INTEGER NOT NULL,      -- 1 = the lowest of that direction at that speed
  frequency_hz  REAL NOT NULL,
  damping_ratio REAL NOT NULL,
  PRIMARY KEY (case_id, speed_rpm, whirl, k)
) WITHOUT ROWID;
-- frequency_hz: undamped, at rest; damping_ratio: D_kk / (2 omega_k), the
-- modal ratio plus the bearings' diagonal share; shape_at_contact:
-- mass-normalised Phi_k(b) [1/sqrt(kg)].
CREATE VIEW IF NOT EXISTS all_rotor_modes AS
  SELECT s.case_id, m.key + 1 AS k, m.value ->> 0 AS frequency_hz, m.value ->> 1 AS damping_ratio,
         m.value ->> 2 AS shape_at_contact
  FROM rotor_mode_sets s, json_each(s.modes) m;
CREATE VIEW IF NOT EXISTS all_modes AS
  SELECT case_id, speed_rpm, k, frequency_hz, damping_ratio, whirl FROM whirl_mode_rows;
-- The current plan of each study: the cases the latest run of that study
-- planned, as ranges of case ids per study text (shards of one plan share
-- their text, so they share their ranges). Views show the current plan; the
-- all_* views keep the history. A study with no ranges (a database written
-- before this step) has all of its cases current.
CREATE TABLE IF NOT EXISTS plan_ranges (
  study_hash TEXT NOT NULL,      -- runs.study_hash of the plans' study text
  lo         INTEGER NOT NULL,   -- case ids lo..hi were planned by it
  hi         INTEGER NOT NULL,
  PRIMARY KEY (study_hash, lo)
) WITHOUT ROWID;
-- ranged = 0: no run of the study recorded its plan (all of its cases are current).
CREATE VIEW IF NOT EXISTS current_plans AS
  SELECT r.study, r.study_hash,
         EXISTS (SELECT 1 FROM plan_ranges q JOIN runs l ON l.study_hash = q.study_hash WHERE l.study = r.study) AS ranged
  FROM runs r WHERE r.run_id = (SELECT max(l.run_id) FROM runs l WHERE l.study = r.study);
CREATE VIEW IF NOT EXISTS current_cases AS
  SELECT c.case_id FROM study_cases c JOIN current_plans p ON p.study = c.study
  WHERE NOT p.ranged
     OR EXISTS (SELECT 1 FROM (SELECT q.hi FROM plan_ranges q WHERE q.study_hash = p.study_hash AND q.lo <= c.case_id
                               ORDER BY q.lo DESC LIMIT 1) WHERE hi >= c.case_id);
-- analytic: whip_search says where whip was looked for: found (whip_hz),
-- beyond_sweep (no +inf -> -inf jump of mu* inside the sweep, or its last
-- band clipped at max_frequency_hz: look higher), none (the jump is inside
-- and no band reaches it: mu below the threshold).
DROP VIEW IF EXISTS analytic;
CREATE VIEW all_analytic AS
  SELECT o.case_id, o.max_frequency_hz, o.band_count, o.whip_hz, o.onset_rpm, o.sign_change_hz,
         o.friction_threshold, o.friction_threshold_hz,
         CASE
           WHEN o.whip_hz IS NOT NULL THEN 'found'
           WHEN o.sign_change_hz IS NULL
                OR EXISTS (SELECT 1 FROM whirl_bands b WHERE b.case_id = o.case_id AND b.clipped = 1) THEN 'beyond_sweep'
           ELSE 'none'
         END AS whip_search
  FROM case_results o WHERE o.band_count IS NOT NULL;
-- whirl_whip_map: every column of `transient` (version 4 lacked steps,
-- rejected_steps, wall_s, spectrum_forward_hz, end_speed_rpm), and a NULL
-- predicted_regime where the case has no analytic prediction.
DROP VIEW IF EXISTS whirl_whip_map;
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
         t.spectrum_forward_hz, t.end_speed_rpm, t.steps, t.rejected_steps, t.wall_s
  FROM transient_runs t
  JOIN all_cases c ON c.case_id = t.case_id
  LEFT JOIN case_results a ON a.case_id = t.case_id
  LEFT JOIN whirl_bands b ON b.case_id = t.case_id AND b.k = 1;
-- `cases`: the model columns of this step (the parameters of the first
-- release, then the finite-element rotor's), then each with a unit under a
-- name that says it. The runner rebuilds it after the last step from the
-- columns of that step (engine/store/schema.cc, RebuildCasesView), with the
-- record axes and swept settings of the database.
DROP VIEW IF EXISTS all_cases;
CREATE VIEW all_cases AS
  SELECT c.case_id, c.study, coalesce(o.status, 'pending') AS status, o.error,
         c.rotor_type, c.rotor_mass, c.rotor_stiffness, c.rotor_damping, c.rotor_length, c.rotor_diameter,
         c.rotor_inner_diameter, c.rotor_density, c.rotor_youngs_modulus, c.rotor_modes, c.rotor_damping_ratio,
         c.rotor_contact_location, c.rotor_radius, c.rotor_imbalance, c.rotor_imbalance_location,
         c.rotor_polar_inertia, c.rotor_drive_torque, c.stator_mass, c.stator_stiffness, c.stator_damping,
         c.contact_clearance, c.contact_friction, c.contact_law, c.contact_stiffness, c.contact_damping,
         c.contact_exponent, c.contact_friction_direction, c.contact_slip_velocity,
         c.rotor_beam, c.rotor_material_density, c.rotor_material_youngs_modulus, c.rotor_material_shear_modulus,
         c.rotor_material_poisson_ratio, c.rotor_sections, c.rotor_disks, c.rotor_bearings, c.rotor_gyroscopic,
         c.rotor_mass AS rotor_mass_kg, c.rotor_stiffness AS rotor_stiffness_n_per_m,
         c.rotor_damping AS rotor_damping_n_s_per_m, c.rotor_length AS rotor_length_m,
         c.rotor_diameter AS rotor_diameter_m, c.rotor_inner_diameter AS rotor_inner_diameter_m,
         c.rotor_density AS rotor_density_kg_per_m3, c.rotor_youngs_modulus AS rotor_youngs_modulus_pa,
         c.rotor_contact_location AS rotor_contact_location_m, c.rotor_radius AS rotor_radius_m,
         c.rotor_imbalance AS rotor_imbalance_kg_m, c.rotor_imbalance_location AS rotor_imbalance_location_m,
         c.rotor_polar_inertia AS rotor_polar_inertia_kg_m2, c.rotor_drive_torque AS rotor_drive_torque_n_m,
         c.stator_mass AS stator_mass_kg, c.stator_stiffness AS stator_stiffness_n_per_m,
         c.stator_damping AS stator_damping_n_s_per_m, c.contact_clearance AS contact_clearance_m,
         c.contact_slip_velocity AS contact_slip_velocity_m_per_s,
         c.rotor_material_density AS rotor_material_density_kg_per_m3,
         c.rotor_material_youngs_modulus AS rotor_material_youngs_modulus_pa,
         c.rotor_material_shear_modulus AS rotor_material_shear_modulus_pa,
         c.hash, c.plan_index, o.run_id, o.elapsed_s
  FROM study_cases c LEFT JOIN case_results o ON o.case_id = c.case_id;
DROP VIEW IF EXISTS cases;
CREATE VIEW cases AS SELECT v.* FROM all_cases v
  WHERE EXISTS (SELECT 1 FROM current_cases k WHERE k.case_id = v.case_id);
-- Each case view V of the earlier steps becomes all_V (its definition of
-- step 1, renamed), and V the same rows of the current plan.
DROP VIEW IF EXISTS whirl_ranges;
CREATE VIEW all_whirl_ranges AS
  SELECT case_id, k, low_hz, high_hz, low_rpm, high_rpm, clipped FROM whirl_bands;
DROP VIEW IF EXISTS whip;
CREATE VIEW all_whip AS
  SELECT case_id, whip_hz, onset_rpm, sign_change_hz, friction_threshold
  FROM case_results WHERE whip_hz IS NOT NULL;
DROP VIEW IF EXISTS friction_curve;
CREATE VIEW all_friction_curve AS
  SELECT case_id, i, frequency_hz, mu_required, re_s_m_per_n, im_s_m_per_n FROM friction_curve_points;
DROP VIEW IF EXISTS synchronous_rub;
CREATE VIEW all_synchronous_rub AS
  SELECT case_id, speed_rpm, normal_force_n, phase_rad, branch FROM synchronous_points WHERE branch > 0;
DROP VIEW IF EXISTS transient;
CREATE VIEW all_transient AS
  SELECT case_id, speed_rpm, status, error, precession_hz, regime, slip_ratio, contact_fraction,
         mean_eccentricity, peak_normal_force_n, mean_normal_force_n, spectrum_forward_hz,
         spectrum_backward_hz, dominant_hz, end_speed_rpm, steps, rejected_steps, wall_s
  FROM transient_runs;
DROP VIEW IF EXISTS series;
CREATE VIEW all_series AS
  SELECT case_id, speed_rpm, i, t_s, rotor_x_m, rotor_y_m, stator_x_m, stator_y_m,
         normal_force_n, slip_velocity_m_per_s, running_speed_rpm FROM series_points;
DROP VIEW IF EXISTS precession_track;
CREATE VIEW all_precession_track AS
  SELECT case_id, speed_rpm, i, t_s, running_speed_rpm, precession_hz, contact_fraction, mean_normal_force_n
  FROM track_points;
DROP VIEW IF EXISTS whirl_ranges; CREATE VIEW whirl_ranges AS SELECT v.* FROM all_whirl_ranges v WHERE EXISTS (SELECT 1 FROM current_cases k WHERE k.case_id = v.case_id);
DROP VIEW IF EXISTS whip; CREATE VIEW whip AS SELECT v.* FROM all_whip v WHERE EXISTS (SELECT 1 FROM current_cases k WHERE k.case_id = v.case_id);
DROP VIEW IF EXISTS analytic; CREATE VIEW analytic AS SELECT v.* FROM all_analytic v WHERE EXISTS (SELECT 1 FROM current_cases k WHERE k.case_id = v.case_id);
DROP VIEW IF EXISTS friction_curve; CREATE VIEW friction_curve AS SELECT v.* FROM all_friction_curve v WHERE EXISTS (SELECT 1 FROM current_cases k WHERE k.case_id = v.case_id);
DROP VIEW IF EXISTS synchronous_rub; CREATE VIEW synchronous_rub AS SELECT v.* FROM all_synchronous_rub v WHERE EXISTS (SELECT 1 FROM current_cases k WHERE k.case_id = v.case_id);
DROP VIEW IF EXISTS transient; CREATE VIEW transient AS SELECT v.* FROM all_transient v WHERE EXISTS (SELECT 1 FROM current_cases k WHERE k.case_id = v.case_id);
DROP VIEW IF EXISTS series; CREATE VIEW series AS SELECT v.* FROM all_series v WHERE EXISTS (SELECT 1 FROM current_cases k WHERE k.case_id = v.case_id);
DROP VIEW IF EXISTS precession_track; CREATE VIEW precession_track AS SELECT v.* FROM all_precession_track v WHERE EXISTS (SELECT 1 FROM current_cases k WHERE k.case_id = v.case_id);
DROP VIEW IF EXISTS whirl_whip_map; CREATE VIEW whirl_whip_map AS SELECT v.* FROM all_whirl_whip_map v WHERE EXISTS (SELECT 1 FROM current_cases k WHERE k.case_id = v.case_id);
DROP VIEW IF EXISTS rotor_modes; CREATE VIEW rotor_modes AS SELECT v.* FROM all_rotor_modes v WHERE EXISTS (SELECT 1 FROM current_cases k WHERE k.case_id = v.case_id);
DROP VIEW IF EXISTS modes; CREATE VIEW modes AS SELECT v.* FROM all_modes v WHERE EXISTS (SELECT 1 FROM current_cases k WHERE k.case_id = v.case_id);
