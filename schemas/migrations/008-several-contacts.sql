-- studyrun results database, schema step 8 (PRAGMA user_version 7 -> 8).

-- (several contacts: the model) A case's contacts after the first
-- (model.contacts[1], [2], ...; the first is the one-contact shorthand's
-- columns) are one JSON list of records, as the rotor's lists are.
ALTER TABLE study_cases ADD COLUMN more_contacts TEXT;

-- (storage: rotor modes once per distinct list, issue 25) ---------------------
-- Step 5 stored every case's modes as one JSON text per case (about 430 bytes
-- of a seven-mode case, 45 % of an analytic study's database), although a
-- study sweeping the stator, the friction or the contact shares one rotor,
-- and even a sweep of the rotor's contact location or damping changes only
-- one of the three lists. From this step a case stores three references, one
-- per column of `rotor_modes` (frequencies, damping ratios, shapes at the
-- contact), into `rotor_mode_lists`, which holds each distinct list once:
-- content-addressed by `hash`, the first 8 bytes of the SHA-256 of its text
-- (a signed 64-bit integer; the writer and merge refuse two texts with one
-- hash). The rows of rotor_mode_sets written before this step stay where they
-- are and all_rotor_modes reads both tables (this part recreates
-- all_rotor_modes and rotor_modes).
CREATE TABLE IF NOT EXISTS rotor_mode_lists (
  list_id INTEGER PRIMARY KEY,
  hash    INTEGER NOT NULL UNIQUE,
  list    TEXT NOT NULL              -- a JSON list of numbers, the lowest mode first
);
CREATE TABLE IF NOT EXISTS case_rotor_modes (
  case_id              INTEGER PRIMARY KEY REFERENCES study_cases(case_id),
  frequency_list       INTEGER NOT NULL REFERENCES rotor_mode_lists(list_id),  -- frequency_hz of each mode
  damping_ratio_list   INTEGER NOT NULL REFERENCES rotor_mode_lists(list_id),
  shape_at_contact_list INTEGER NOT NULL REFERENCES rotor_mode_lists(list_id)
);
DROP VIEW IF EXISTS rotor_modes;
DROP VIEW IF EXISTS all_rotor_modes;
CREATE VIEW all_rotor_modes AS
  SELECT s.case_id, m.key + 1 AS k, m.value ->> 0 AS frequency_hz, m.value ->> 1 AS damping_ratio,
         m.value ->> 2 AS shape_at_contact
  FROM rotor_mode_sets s, json_each(s.modes) m
  UNION ALL
  SELECT r.case_id, f.key + 1 AS k, f.value AS frequency_hz, d.list ->> f.key AS damping_ratio,
         s.list ->> f.key AS shape_at_contact
  FROM case_rotor_modes r
  JOIN rotor_mode_lists fl ON fl.list_id = r.frequency_list
  JOIN rotor_mode_lists d ON d.list_id = r.damping_ratio_list
  JOIN rotor_mode_lists s ON s.list_id = r.shape_at_contact_list,
  json_each(fl.list) f;
-- The current plan's rows of the same two parts, each filtered by its case
-- before its list is unfolded (over the compound view, SQLite would test
-- every mode's row: 3x slower on 100k cases).
CREATE VIEW rotor_modes AS
  SELECT s.case_id, m.key + 1 AS k, m.value ->> 0 AS frequency_hz, m.value ->> 1 AS damping_ratio,
         m.value ->> 2 AS shape_at_contact
  FROM rotor_mode_sets s, json_each(s.modes) m
  WHERE EXISTS (SELECT 1 FROM current_cases k WHERE k.case_id = s.case_id)
  UNION ALL
  SELECT r.case_id, f.key + 1 AS k, f.value AS frequency_hz, d.list ->> f.key AS damping_ratio,
         s.list ->> f.key AS shape_at_contact
  FROM case_rotor_modes r
  JOIN rotor_mode_lists fl ON fl.list_id = r.frequency_list
  JOIN rotor_mode_lists d ON d.list_id = r.damping_ratio_list
  JOIN rotor_mode_lists s ON s.list_id = r.shape_at_contact_list,
  json_each(fl.list) f
  WHERE EXISTS (SELECT 1 FROM current_cases k WHERE k.case_id = r.case_id);
-- (end storage) ---------------------------------------------------------------

-- (transient with several contacts) Every contact of a completed transient
-- run, each over the run's settled window: its own precession (of its e_k =
-- Z_r(b_k) - Z_s,k), regime (the run's rules on its own contact fraction,
-- precession and slip), contact fraction and normal forces; contact counts
-- from 1 (contact 1 = model.contacts[0], the one-contact shorthand's). A
-- one-contact run has its one row too, equal to its transient row. The
-- `transient` row stays the run's overall answer: the most severe contact's
-- regime and that contact's numbers (README, "Several contacts"). Failed runs
-- have no rows here. New table and views only: nothing else is recreated.
CREATE TABLE IF NOT EXISTS transient_contact_runs (
  case_id             INTEGER NOT NULL REFERENCES study_cases(case_id),
  speed_rpm           REAL NOT NULL,     -- the run's key, as in transient_runs
  contact             INTEGER NOT NULL,  -- 1 = model.contacts[0]
  precession_hz       REAL,              -- signed; NULL: no contact in the window
  regime              TEXT NOT NULL,
  contact_fraction    REAL NOT NULL,
  mean_normal_force_n REAL NOT NULL,
  peak_normal_force_n REAL NOT NULL,
  slip_ratio          REAL,              -- NULL: no contact in the window
  mean_eccentricity   REAL NOT NULL,     -- mean |e_k| / C_r,k
  PRIMARY KEY (case_id, speed_rpm, contact)
) WITHOUT ROWID;
CREATE VIEW IF NOT EXISTS all_transient_contacts AS
  SELECT case_id, speed_rpm, contact, precession_hz, regime, contact_fraction, mean_normal_force_n, peak_normal_force_n,
         slip_ratio, mean_eccentricity
  FROM transient_contact_runs;
CREATE VIEW IF NOT EXISTS transient_contacts AS
  SELECT v.* FROM all_transient_contacts v WHERE EXISTS (SELECT 1 FROM current_cases k WHERE k.case_id = v.case_id);
-- (end transient with several contacts)
-- (analytic, several contacts: the rolling families) --------------------------
-- A case with several contacts gets, beside its `analytic` row (contact 1's
-- single-contact analysis), the families of Childs & Kumar (ASME
-- GT2011-45081): in_phase and anti_phase, every contact rolling at once
-- (they exist only when every contact has the same r/C_r; contact_rolling
-- says whether, and why not), and each later contact's own single-contact
-- analysis, single_2, single_3, ... Contact 1's, single_1, is read from the
-- case's analytic rows (whirl_bands, case_results), so that every analytic
-- case, of one contact or several, has its single_1 rows. Self-contained:
-- new tables and views only.
CREATE TABLE IF NOT EXISTS contact_family_rows (
  case_id          INTEGER NOT NULL REFERENCES study_cases(case_id),
  family           TEXT NOT NULL,      -- in_phase, anti_phase, single_2, single_3, ...
  max_frequency_hz REAL NOT NULL,      -- the sweep's end
  band_count       INTEGER NOT NULL,
  whip_hz          REAL,               -- NULL: no whip in (0, max_frequency_hz]
  onset_rpm        REAL,
  sign_change_hz   REAL,               -- the first +inf -> -inf jump of any contact's mu*
  PRIMARY KEY (case_id, family)
) WITHOUT ROWID;
CREATE TABLE IF NOT EXISTS contact_band_rows (
  case_id  INTEGER NOT NULL REFERENCES study_cases(case_id),
  family   TEXT NOT NULL,
  k        INTEGER NOT NULL,           -- 1 = the family's lowest band
  low_hz   REAL NOT NULL,
  high_hz  REAL NOT NULL,
  low_rpm  REAL NOT NULL,
  high_rpm REAL NOT NULL,
  clipped  INTEGER NOT NULL,           -- 1: the band continues above max_frequency_hz
  PRIMARY KEY (case_id, family, k)
) WITHOUT ROWID;
CREATE TABLE IF NOT EXISTS contact_rolling_rows (
  case_id      INTEGER PRIMARY KEY REFERENCES study_cases(case_id),
  contacts     INTEGER NOT NULL,
  simultaneous INTEGER NOT NULL,       -- 1: every contact has the same r/C_r (within 1e-9)
  reason       TEXT,                   -- simultaneous = 0: unequal_radius_to_clearance
  ratio_spread REAL NOT NULL           -- max |(r/C_r)_k / (r/C_r)_1 - 1|
);
CREATE VIEW IF NOT EXISTS all_contact_bands AS
  SELECT case_id, family, k, low_hz, high_hz, low_rpm, high_rpm, clipped FROM contact_band_rows
  UNION ALL
  SELECT case_id, 'single_1', k, low_hz, high_hz, low_rpm, high_rpm, clipped FROM whirl_bands;
CREATE VIEW IF NOT EXISTS contact_bands AS
  SELECT v.* FROM all_contact_bands v WHERE EXISTS (SELECT 1 FROM current_cases k WHERE k.case_id = v.case_id);
CREATE VIEW IF NOT EXISTS all_contact_whip AS
  SELECT case_id, family, whip_hz, onset_rpm, sign_change_hz FROM contact_family_rows WHERE whip_hz IS NOT NULL
  UNION ALL
  SELECT case_id, 'single_1', whip_hz, onset_rpm, sign_change_hz FROM case_results WHERE whip_hz IS NOT NULL;
CREATE VIEW IF NOT EXISTS contact_whip AS
  SELECT v.* FROM all_contact_whip v WHERE EXISTS (SELECT 1 FROM current_cases k WHERE k.case_id = v.case_id);
CREATE VIEW IF NOT EXISTS all_contact_families AS
  SELECT case_id, family, band_count, whip_hz, onset_rpm, sign_change_hz, max_frequency_hz FROM contact_family_rows
  UNION ALL
  SELECT case_id, 'single_1', band_count, whip_hz, onset_rpm, sign_change_hz, max_frequency_hz FROM case_results
  WHERE band_count IS NOT NULL;
CREATE VIEW IF NOT EXISTS contact_families AS
  SELECT v.* FROM all_contact_families v WHERE EXISTS (SELECT 1 FROM current_cases k WHERE k.case_id = v.case_id);
CREATE VIEW IF NOT EXISTS all_contact_rolling AS
  SELECT case_id, contacts, simultaneous, reason, ratio_spread FROM contact_rolling_rows;
CREATE VIEW IF NOT EXISTS contact_rolling AS
  SELECT v.* FROM all_contact_rolling v WHERE EXISTS (SELECT 1 FROM current_cases k WHERE k.case_id = v.case_id);
-- With analyses.analytic.curve_points: the receptance matrix between the
-- contacts (k <= l: it is symmetric; at contact 1's rolling spin) and each
-- contact's mu*(Omega) in each family (in_phase, anti_phase: its effective
-- receptance S_k^eff = e_k / F_k; single_k: its own S; single_1 is the
-- case's friction_curve).
CREATE TABLE IF NOT EXISTS contact_receptance_points (
  case_id      INTEGER NOT NULL REFERENCES study_cases(case_id),
  i            INTEGER NOT NULL,
  frequency_hz REAL NOT NULL,          -- backward precession |Omega|
  k            INTEGER NOT NULL,       -- contacts count from 1; k <= l
  l            INTEGER NOT NULL,
  re_m_per_n   REAL NOT NULL,
  im_m_per_n   REAL NOT NULL,
  PRIMARY KEY (case_id, i, k, l)
) WITHOUT ROWID;
CREATE TABLE IF NOT EXISTS contact_curve_points (
  case_id      INTEGER NOT NULL REFERENCES study_cases(case_id),
  family       TEXT NOT NULL,
  contact      INTEGER NOT NULL,       -- 1 = the first listed
  i            INTEGER NOT NULL,
  frequency_hz REAL NOT NULL,
  mu_required  REAL,                   -- -Im S_k^eff / Re S_k^eff (NULL where Re = 0)
  re_s_m_per_n REAL NOT NULL,
  im_s_m_per_n REAL NOT NULL,
  PRIMARY KEY (case_id, family, contact, i)
) WITHOUT ROWID;
CREATE VIEW IF NOT EXISTS all_contact_receptance AS
  SELECT case_id, i, frequency_hz, k, l, re_m_per_n, im_m_per_n FROM contact_receptance_points;
CREATE VIEW IF NOT EXISTS contact_receptance AS
  SELECT v.* FROM all_contact_receptance v WHERE EXISTS (SELECT 1 FROM current_cases k WHERE k.case_id = v.case_id);
CREATE VIEW IF NOT EXISTS all_contact_friction_curve AS
  SELECT case_id, family, contact, i, frequency_hz, mu_required, re_s_m_per_n, im_s_m_per_n FROM contact_curve_points
  UNION ALL
  SELECT case_id, 'single_1', 1, i, frequency_hz, mu_required, re_s_m_per_n, im_s_m_per_n FROM friction_curve_points;
CREATE VIEW IF NOT EXISTS contact_friction_curve AS
  SELECT v.* FROM all_contact_friction_curve v WHERE EXISTS (SELECT 1 FROM current_cases k WHERE k.case_id = v.case_id);
-- (end analytic, several contacts) --------------------------------------------

-- (anisotropic supports: issue 22, analytic on anisotropic supports) --------
-- On anisotropic or cross-coupled bearings and seals Black's circular orbit
-- is an approximation (the backward directional receptance a_b + beta); each
-- analytic result stores how far to trust it: the largest ellipticity
-- |a_fb| / |a_b + beta| of the contact gap's orbit over the whirl bands (the
-- whole sweep when there is none), NULL for isotropic supports and for rows
-- written before this step. This part adds the column to all_analytic and
-- analytic, recreated from step 7's definitions (another part extending these
-- two views must join this one).
ALTER TABLE case_results ADD COLUMN anisotropy_coupling REAL;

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
         o.whip_mode_k, o.whip_mode_hz, o.whip_mode_pinned_hz, o.whip_mode_share, o.coincidence, o.coincidence_reason,
         o.anisotropy_coupling
  FROM case_results o WHERE o.band_count IS NOT NULL;
CREATE VIEW analytic AS SELECT v.* FROM all_analytic v WHERE EXISTS (SELECT 1 FROM current_cases k WHERE k.case_id = v.case_id);
