-- studyrun results database, schema step 1 (PRAGMA user_version 0 -> 1): the first release's tables and views.
-- Later steps are the other files of schemas/migrations (README.md there).
-- Tables hold the data; the views are the published interface
-- (../shared/spec/interface.md): cases, whirl_ranges, whip, transient,
-- whirl_whip_map, and more. Units are in the column names.

-- One row per `studyrun run` invocation: provenance.
CREATE TABLE IF NOT EXISTS runs (
  run_id         INTEGER PRIMARY KEY,
  study          TEXT NOT NULL,
  study_file     TEXT,
  study_text     TEXT NOT NULL,
  study_hash     TEXT NOT NULL,       -- SHA-256 of study_text
  engine_version TEXT NOT NULL,
  git_revision   TEXT,
  model_version  TEXT NOT NULL,
  started_at     TEXT NOT NULL,       -- UTC, ISO 8601
  finished_at    TEXT,
  jobs           INTEGER,
  host           TEXT,
  cases_planned  INTEGER,
  cases_run      INTEGER,
  cases_failed   INTEGER
);

-- One row per case (a point of the model-parameter grid), written when the
-- case is planned and never changed: its content hash and one column per model
-- parameter (path below `model`, '.' -> '_').
CREATE TABLE IF NOT EXISTS study_cases (
  case_id     INTEGER PRIMARY KEY,
  study       TEXT NOT NULL,
  hash        TEXT NOT NULL,      -- content hash (128 bits of SHA-256, hex)
  plan_index  INTEGER NOT NULL,   -- 0-based position in the plan that added it
  planned_by  INTEGER REFERENCES runs(run_id),
  rotor_type                 TEXT,
  rotor_mass                 REAL,
  rotor_stiffness            REAL,
  rotor_damping              REAL,
  rotor_length               REAL,
  rotor_diameter             REAL,
  rotor_inner_diameter       REAL,
  rotor_density              REAL,
  rotor_youngs_modulus       REAL,
  rotor_modes                INTEGER,
  rotor_damping_ratio        ANY,     -- a number, or a JSON list of one per mode
  rotor_contact_location     REAL,
  rotor_radius               REAL,
  rotor_imbalance            REAL,
  rotor_imbalance_location   REAL,
  rotor_polar_inertia        REAL,
  rotor_drive_torque         REAL,
  stator_mass                REAL,
  stator_stiffness           REAL,
  stator_damping             REAL,
  contact_clearance          REAL,
  contact_friction           REAL,
  contact_law                TEXT,
  contact_stiffness          REAL,
  contact_damping            REAL,
  contact_exponent           REAL,
  contact_friction_direction TEXT,
  contact_slip_velocity      REAL
);
-- Schema step 2 (002-unique-case-hash.sql) adds a UNIQUE index on (study, hash):
-- a case is registered once, whatever runs write the database.

-- The outcome of a case, appended when it has run (a case without a row here
-- is pending; rerunning a failed case replaces its row), with the analytic
-- summary (NULL without analyses.analytic). One row per case keeps the single
-- writer's work per case small.
CREATE TABLE IF NOT EXISTS case_results (
  case_id               INTEGER PRIMARY KEY REFERENCES study_cases(case_id),
  status                TEXT NOT NULL CHECK (status IN ('done', 'failed')),
  error                 TEXT,
  run_id                INTEGER REFERENCES runs(run_id),
  elapsed_s             REAL,
  max_frequency_hz      REAL,
  band_count            INTEGER,
  whip_hz               REAL,          -- NULL: no whip predicted in (0, max_frequency_hz]
  onset_rpm             REAL,
  sign_change_hz        REAL,          -- first +inf -> -inf jump of mu*
  friction_threshold    REAL,          -- lowest mu* of the first Re S < 0 region
  friction_threshold_hz REAL
);

CREATE TABLE IF NOT EXISTS whirl_bands (
  case_id  INTEGER NOT NULL REFERENCES study_cases(case_id),
  k        INTEGER NOT NULL,           -- 1 = the lowest band
  low_hz   REAL NOT NULL,
  high_hz  REAL NOT NULL,
  low_rpm  REAL NOT NULL,
  high_rpm REAL NOT NULL,
  clipped  INTEGER NOT NULL,           -- 1: the band continues above max_frequency_hz
  PRIMARY KEY (case_id, k)
) WITHOUT ROWID;

-- mu*(Omega) samples (analyses.analytic.curve_points > 0).
CREATE TABLE IF NOT EXISTS friction_curve_points (
  case_id      INTEGER NOT NULL REFERENCES study_cases(case_id),
  i            INTEGER NOT NULL,
  frequency_hz REAL NOT NULL,          -- backward precession |Omega|
  mu_required  REAL,                   -- -Im S / Re S (NULL where Re S = 0)
  re_s_m_per_n REAL NOT NULL,
  im_s_m_per_n REAL NOT NULL,
  PRIMARY KEY (case_id, i)
) WITHOUT ROWID;

-- Black's synchronous full-annular rub (Eqs. 4-7), per case and speed.
-- branch 0 = no solution at that speed; 1 = the solution (the larger N where
-- two exist); 2 = the second, smaller-N solution.
CREATE TABLE IF NOT EXISTS synchronous_points (
  case_id        INTEGER NOT NULL REFERENCES study_cases(case_id),
  speed_rpm      REAL NOT NULL,
  branch         INTEGER NOT NULL,
  normal_force_n REAL,
  phase_rad      REAL,
  PRIMARY KEY (case_id, speed_rpm, branch)
) WITHOUT ROWID;

-- Nonlinear transient runs, per case and speed.
CREATE TABLE IF NOT EXISTS transient_runs (
  case_id             INTEGER NOT NULL REFERENCES study_cases(case_id),
  speed_rpm           REAL NOT NULL,
  status              TEXT NOT NULL CHECK (status IN ('done', 'failed')),
  error               TEXT,
  precession_hz       REAL,
  regime              TEXT NOT NULL,
  slip_ratio          REAL,
  contact_fraction    REAL,
  mean_eccentricity   REAL,
  peak_normal_force_n REAL,
  mean_normal_force_n REAL,
  spectrum_forward_hz  REAL,            -- dominant forward full-spectrum line
  spectrum_backward_hz REAL,            -- dominant backward full-spectrum line (negative)
  dominant_hz         REAL,             -- the stronger of the two, signed
  end_speed_rpm       REAL,
  steps               INTEGER,
  rejected_steps      INTEGER,
  wall_s              REAL,
  PRIMARY KEY (case_id, speed_rpm)
) WITHOUT ROWID;

-- Down-sampled time histories (analyses.transient.store_series > 0).
CREATE TABLE IF NOT EXISTS series_points (
  case_id    INTEGER NOT NULL REFERENCES study_cases(case_id),
  speed_rpm  REAL NOT NULL,
  i          INTEGER NOT NULL,
  t_s        REAL NOT NULL,
  rotor_x_m  REAL NOT NULL,
  rotor_y_m  REAL NOT NULL,
  stator_x_m REAL NOT NULL,
  stator_y_m REAL NOT NULL,
  normal_force_n REAL NOT NULL,
  slip_velocity_m_per_s REAL NOT NULL,
  running_speed_rpm REAL NOT NULL,
  PRIMARY KEY (case_id, speed_rpm, i)
) WITHOUT ROWID;

-- Time-resolved precession of runs whose speed varies (run-up, run-down,
-- free spin): the whip frequency against running speed.
CREATE TABLE IF NOT EXISTS track_points (
  case_id          INTEGER NOT NULL REFERENCES study_cases(case_id),
  speed_rpm        REAL NOT NULL,        -- the run's starting speed (its key)
  i                INTEGER NOT NULL,
  t_s              REAL NOT NULL,
  running_speed_rpm REAL NOT NULL,
  precession_hz    REAL NOT NULL,
  contact_fraction REAL NOT NULL,
  mean_normal_force_n REAL NOT NULL,
  PRIMARY KEY (case_id, speed_rpm, i)
) WITHOUT ROWID;

CREATE VIEW IF NOT EXISTS cases AS
  SELECT c.case_id, c.study, coalesce(o.status, 'pending') AS status, o.error,
         rotor_type, rotor_mass, rotor_stiffness, rotor_damping, rotor_length, rotor_diameter,
         rotor_inner_diameter, rotor_density, rotor_youngs_modulus, rotor_modes, rotor_damping_ratio,
         rotor_contact_location, rotor_radius, rotor_imbalance, rotor_imbalance_location,
         rotor_polar_inertia, rotor_drive_torque, stator_mass, stator_stiffness, stator_damping,
         contact_clearance, contact_friction, contact_law, contact_stiffness, contact_damping,
         contact_exponent, contact_friction_direction, contact_slip_velocity,
         c.hash, c.plan_index, o.run_id, o.elapsed_s
  FROM study_cases c LEFT JOIN case_results o ON o.case_id = c.case_id;

CREATE VIEW IF NOT EXISTS whirl_ranges AS
  SELECT case_id, k, low_hz, high_hz, low_rpm, high_rpm, clipped FROM whirl_bands;

-- Cases with no band (mu below the threshold) have no row here.
CREATE VIEW IF NOT EXISTS whip AS
  SELECT case_id, whip_hz, onset_rpm, sign_change_hz, friction_threshold
  FROM case_results WHERE whip_hz IS NOT NULL;

-- Every analytic case, with NULL whip_hz where none is predicted.
CREATE VIEW IF NOT EXISTS analytic AS
  SELECT case_id, max_frequency_hz, band_count, whip_hz, onset_rpm, sign_change_hz,
         friction_threshold, friction_threshold_hz FROM case_results WHERE band_count IS NOT NULL;

CREATE VIEW IF NOT EXISTS friction_curve AS
  SELECT case_id, i, frequency_hz, mu_required, re_s_m_per_n, im_s_m_per_n FROM friction_curve_points;

CREATE VIEW IF NOT EXISTS synchronous_rub AS
  SELECT case_id, speed_rpm, normal_force_n, phase_rad, branch FROM synchronous_points WHERE branch > 0;

CREATE VIEW IF NOT EXISTS transient AS
  SELECT case_id, speed_rpm, status, error, precession_hz, regime, slip_ratio, contact_fraction,
         mean_eccentricity, peak_normal_force_n, mean_normal_force_n, spectrum_forward_hz,
         spectrum_backward_hz, dominant_hz, end_speed_rpm, steps, rejected_steps, wall_s
  FROM transient_runs;

CREATE VIEW IF NOT EXISTS series AS
  SELECT case_id, speed_rpm, i, t_s, rotor_x_m, rotor_y_m, stator_x_m, stator_y_m,
         normal_force_n, slip_velocity_m_per_s, running_speed_rpm FROM series_points;

CREATE VIEW IF NOT EXISTS precession_track AS
  SELECT case_id, speed_rpm, i, t_s, running_speed_rpm, precession_hz, contact_fraction, mean_normal_force_n
  FROM track_points;

-- One row per transient run: the case, the observed regime, and the analytic
-- prediction for that speed.
CREATE VIEW IF NOT EXISTS whirl_whip_map AS
  SELECT c.*,
         t.speed_rpm, t.status AS run_status, t.error AS run_error, t.precession_hz, t.regime,
         t.slip_ratio, t.contact_fraction, t.mean_eccentricity, t.peak_normal_force_n,
         t.mean_normal_force_n, t.spectrum_backward_hz, t.dominant_hz,
         a.whip_hz, a.onset_rpm, b.low_rpm AS whirl_low_rpm, b.high_rpm AS whirl_high_rpm,
         CASE
           WHEN a.whip_hz IS NOT NULL AND t.speed_rpm > a.onset_rpm THEN 'backward_whip'
           WHEN b.low_rpm IS NOT NULL AND t.speed_rpm >= b.low_rpm AND t.speed_rpm <= b.high_rpm THEN 'backward_whirl'
           ELSE 'none'
         END AS predicted_regime
  FROM transient_runs t
  JOIN cases c ON c.case_id = t.case_id
  LEFT JOIN case_results a ON a.case_id = t.case_id
  LEFT JOIN whirl_bands b ON b.case_id = t.case_id AND b.k = 1;
