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
